#include "wb/sim/adaptive.h"

#include "wb/core.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

namespace wb::sim {

namespace {

// A strictly lower triangular s x s matrix from its rows 2..s (row 1 is zero).
Eigen::MatrixXd lower(int s, std::initializer_list<std::initializer_list<double>> rows) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(s, s);
  int i = 1;
  for (const auto& row : rows) {
    int j = 0;
    for (double x : row) A(i, j++) = x;
    ++i;
  }
  return A;
}

Eigen::VectorXd vec(std::initializer_list<double> x) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (double y : x) v[i++] = y;
  return v;
}

}  // namespace

EmbeddedPair dormand_prince_54() {
  EmbeddedPair P;
  P.name = "DP5(4)";
  P.order = 5, P.order_hat = 4, P.fsal = true;
  P.A = lower(7, {{1.0 / 5},
                  {3.0 / 40, 9.0 / 40},
                  {44.0 / 45, -56.0 / 15, 32.0 / 9},
                  {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
                  {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
                  {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}});
  P.b = vec({35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0});
  P.bhat = vec({5179.0 / 57600, 0, 7571.0 / 16695, 393.0 / 640, -92097.0 / 339200, 187.0 / 2100,
                1.0 / 40});
  return P;
}

EmbeddedPair prince_dormand_87() {
  EmbeddedPair P;
  P.name = "RK8(7)";
  P.order = 8, P.order_hat = 7, P.fsal = false;
  // The paper's coefficients as rational approximations (as GSL's rk8pd.c has them).
  P.A = lower(13, {
      {1.0 / 18},
      {1.0 / 48, 1.0 / 16},
      {1.0 / 32, 0, 3.0 / 32},
      {5.0 / 16, 0, -75.0 / 64, 75.0 / 64},
      {3.0 / 80, 0, 0, 3.0 / 16, 3.0 / 20},
      {29443841.0 / 614563906, 0, 0, 77736538.0 / 692538347, -28693883.0 / 1125000000,
       23124283.0 / 1800000000},
      {16016141.0 / 946692911, 0, 0, 61564180.0 / 158732637, 22789713.0 / 633445777,
       545815736.0 / 2771057229, -180193667.0 / 1043307555},
      {39632708.0 / 573591083, 0, 0, -433636366.0 / 683701615, -421739975.0 / 2616292301,
       100302831.0 / 723423059, 790204164.0 / 839813087, 800635310.0 / 3783071287},
      {246121993.0 / 1340847787, 0, 0, -37695042795.0 / 15268766246, -309121744.0 / 1061227803,
       -12992083.0 / 490766935, 6005943493.0 / 2108947869, 393006217.0 / 1396673457,
       123872331.0 / 1001029789},
      {-1028468189.0 / 846180014, 0, 0, 8478235783.0 / 508512852, 1311729495.0 / 1432422823,
       -10304129995.0 / 1701304382, -48777925059.0 / 3047939560, 15336726248.0 / 1032824649,
       -45442868181.0 / 3398467696, 3065993473.0 / 597172653},
      {185892177.0 / 718116043, 0, 0, -3185094517.0 / 667107341, -477755414.0 / 1098053517,
       -703635378.0 / 230739211, 5731566787.0 / 1027545527, 5232866602.0 / 850066563,
       -4093664535.0 / 808688257, 3962137247.0 / 1805957418, 65686358.0 / 487910083},
      {403863854.0 / 491063109, 0, 0, -5068492393.0 / 434740067, -411421997.0 / 543043805,
       652783627.0 / 914296604, 11173962825.0 / 925320556, -13158990841.0 / 6184727034,
       3936647629.0 / 1978049680, -160528059.0 / 685178525, 248638103.0 / 1413531060, 0}});
  P.b = vec({14005451.0 / 335480064, 0, 0, 0, 0, -59238493.0 / 1068277825, 181606767.0 / 758867731,
             561292985.0 / 797845732, -1041891430.0 / 1371343529, 760417239.0 / 1151165299,
             118820643.0 / 751138087, -528747749.0 / 2220607170, 1.0 / 4});
  P.bhat = vec({13451932.0 / 455176623, 0, 0, 0, 0, -808719846.0 / 976000145,
                1757004468.0 / 5645159321, 656045339.0 / 265891186, -3867574721.0 / 1518517206,
                465885868.0 / 322736535, 53011238.0 / 667516719, 2.0 / 45, 0});
  return P;
}

AdaptiveNystrom::AdaptiveNystrom(const Scene& scene, EmbeddedPair pair, double tolerance)
    : scene_(scene), springs_(scene.mesh), pair_(std::move(pair)), tol_(tolerance) {
  if (!(tolerance > 0)) throw std::invalid_argument("adaptive: the tolerance must be > 0");
  if (scene.damping != 0)
    throw std::invalid_argument("adaptive (" + pair_.name + "): the Runge-Kutta-Nystrom form needs a "
                                "force that does not depend on v, but the scene has damping " +
                                std::to_string(scene.damping));
  const int s = pair_.stages();
  if (s < 2 || pair_.A.rows() != s || pair_.A.cols() != s || pair_.bhat.size() != s ||
      !pair_.A.triangularView<Eigen::Upper>().toDenseMatrix().isZero(0))
    throw std::invalid_argument("adaptive: " + pair_.name + " is not an explicit pair (s x s strictly "
                                "lower A, b and bhat of size s)");
  const Eigen::MatrixXd& A = pair_.A;
  c_ = A.rowwise().sum();
  A2t_ = (A * A).transpose();
  b_ = pair_.b;
  e_ = pair_.b - pair_.bhat;
  bA_ = A.transpose() * b_;
  eA_ = A.transpose() * e_;
  e_sum_ = e_.sum();
  // FSAL: the last stage IS q+, so compute it with q+'s weights (bitwise the same point).
  if (pair_.fsal) A2t_.col(s - 1) = bA_;

  CoordinateMasses per{Setup(scene)};  // validates the scene
  w3_ = std::move(per.w), g3_ = std::move(per.g);
  linear_ = springs_.linear();
  const Eigen::Index n = scene.mesh.vertices();
  a_.setZero(3 * n, s);
  qt_.setZero(3 * n), q_new_.setZero(3 * n), v_new_.setZero(3 * n), eq_.setZero(3 * n), ev_.setZero(3 * n);
  const Eigen::VectorXd q0 = flatten(scene.mesh.X);
  set_state(q0, Eigen::VectorXd::Zero(3 * n));
}

void AdaptiveNystrom::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  require_size("state q", q.size(), w3_.size());
  require_size("state v", v.size(), w3_.size());
  require_finite("state q", q);
  require_finite("state v", v);
  q_ = q;
  v_ = v;
  for (Eigen::Index p = 0; p < scene_.pinned.size(); ++p) v_.segment<3>(3 * scene_.pinned[p]).setZero();
  t_ = 0, h_ = 0;
  a1_valid_ = false;
  stats_ = AdaptiveStats{};
}

// a = M^-1 f_springs(q) + g, 0 at the pinned coordinates.
void AdaptiveNystrom::accel(const Eigen::VectorXd& q, Eigen::Ref<Eigen::VectorXd> a) {
  a.setZero();
  if (linear_)
    add_linear_spring_forces(springs_, q.data(), a.data());
  else
    add_spring_forces(springs_, q.data(), a.data());
  a = a.cwiseProduct(w3_) + g3_;
  ++stats_.evaluations;
}

double AdaptiveNystrom::attempt(double h) {
  const int s = pair_.stages();
  const double h2 = h * h;
  if (!a1_valid_) accel(q_, a_.col(0)), a1_valid_ = true;
  for (int i = 1; i < s; ++i) {  // Q_i = q + c_i h v + h^2 sum_j (A^2)_ij a_j: one matrix-vector product
    qt_ = q_ + (c_[i] * h) * v_;
    qt_.noalias() += h2 * (a_.leftCols(i) * A2t_.col(i).head(i));
    accel(qt_, a_.col(i));
  }
  q_new_ = q_ + h * v_;
  q_new_.noalias() += h2 * (a_ * bA_);
  v_new_ = v_;
  v_new_.noalias() += h * (a_ * b_);
  // the error estimate y - yhat, scaled coordinate by coordinate: RMS over the 6n of them
  eq_ = (h * e_sum_) * v_;
  eq_.noalias() += h2 * (a_ * eA_);
  ev_.noalias() = h * (a_ * e_);
  const double sum =
      (eq_.array() / (tol_ * (1 + q_.array().abs().max(q_new_.array().abs())))).square().sum() +
      (ev_.array() / (tol_ * (1 + v_.array().abs().max(v_new_.array().abs())))).square().sum();
  const double err = std::sqrt(sum / static_cast<double>(2 * q_.size()));
  return std::isfinite(err) ? err : std::numeric_limits<double>::infinity();
}

void AdaptiveNystrom::accept() {
  q_.swap(q_new_);
  v_.swap(v_new_);
  const int s = pair_.stages();
  if (pair_.fsal)
    a_.col(0) = a_.col(s - 1);  // a(q+), already evaluated as the last stage
  else
    a1_valid_ = false;          // evaluated at the next attempt
  ++stats_.accepted;
}

void AdaptiveNystrom::step_fixed(double h) {
  if (!(h > 0)) throw std::invalid_argument("adaptive: step_fixed needs h > 0");
  attempt(h);
  accept();
  t_ += h;
}

double AdaptiveNystrom::initial_step(double T) {
  // Hairer, Norsett, Wanner, Solving ODEs I, II.4: from the sizes of y, y' and y'' (the last
  // from one explicit Euler trial), h such that the leading error term is about tol.
  if (!a1_valid_) accel(q_, a_.col(0)), a1_valid_ = true;
  const Eigen::Index N = q_.size();
  // RMS over the 6n coordinates of (x, y) scaled by tol (1 + |q|), tol (1 + |v|)
  const auto rms = [&](const auto& x, const auto& y) {
    double sum = 0;
    for (Eigen::Index r = 0; r < N; ++r) {
      const double xq = x(r) / (tol_ * (1 + std::abs(q_[r]))), yv = y(r) / (tol_ * (1 + std::abs(v_[r])));
      sum += xq * xq + yv * yv;
    }
    return std::sqrt(sum / static_cast<double>(2 * N));
  };
  const auto a0 = a_.col(0);
  const double d0 = rms([&](Eigen::Index r) { return q_[r]; }, [&](Eigen::Index r) { return v_[r]; });
  const double d1 = rms([&](Eigen::Index r) { return v_[r]; }, [&](Eigen::Index r) { return a0[r]; });
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min(h0, T);
  qt_ = q_ + h0 * v_;
  accel(qt_, a_.col(1));  // y' at y + h0 y' (its velocity part is v + h0 a0)
  const auto a1 = a_.col(1);
  const double d2 = rms([&](Eigen::Index r) { return h0 * a0[r]; },
                        [&](Eigen::Index r) { return a1[r] - a0[r]; }) / h0;
  const double d = std::max(d1, d2);
  const double h1 = d <= 1e-15 ? std::max(1e-6, h0 * 1e-3)
                               : std::pow(0.01 / d, 1.0 / (pair_.order + 1));
  return std::min({100 * h0, h1, T});
}

void AdaptiveNystrom::advance(double T, long max_steps) {
  if (!(T > 0)) throw std::invalid_argument("adaptive: advance needs T > 0");
  const double t_end = t_ + T;
  if (h_ <= 0) h_ = initial_step(T);
  const double exponent = 1.0 / (pair_.order_hat + 1);
  bool rejected = false;
  long steps = 0;
  while (t_ < t_end) {
    const bool last = t_ + h_ >= t_end * (1 - 1e-15) - 1e-300;
    const double h = last ? t_end - t_ : h_;
    if (!(h > 1e-14 * std::max(std::abs(t_end), T)) || ++steps > max_steps) {
      std::ostringstream msg;
      msg << "adaptive " << pair_.name << ": " << (steps > max_steps ? "more than max_steps steps"
                                                                      : "the step size underflowed")
          << " at t = " << t_ << " (h = " << h << ", tolerance " << tol_
          << "): the scene is diverging or too stiff for an explicit method";
      throw std::runtime_error(msg.str());
    }
    const double err = attempt(h);
    if (err <= 1) {
      accept();
      t_ = last ? t_end : t_ + h;
      double factor = err == 0 ? 5 : std::clamp(0.9 * std::pow(err, -exponent), 0.2, 5.0);
      if (rejected) factor = std::min(factor, 1.0);
      if (!last || factor < 1) h_ = h * factor;  // keep the controller's h past a short last step
      rejected = false;
    } else {
      // a non-finite stage gives err = inf: the largest cut, until h underflows (above)
      h_ = h * std::clamp(0.9 * std::pow(err, -exponent), 0.2, 1.0);
      ++stats_.rejected;
      rejected = true;
    }
  }
}

}  // namespace wb::sim
