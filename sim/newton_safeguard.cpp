// The fast simulator's energy safeguard: Newton iterations of backward Euler with a line
// search after a linearly-implicit step that raised the energy (Setup::max_newton_iterations).
#include "energy_safeguard.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wb::sim::detail {

EnergySafeguard::EnergySafeguard(const PathScene& scene, const Eigen::VectorXd& mg3)
    : s_(scene), mg3_(mg3) {
  const int n = s_.vertices();
  ldl_.init(s_.springs, amd_unknowns(n, s_.setup.pinned, s_.springs), s_.setup.mesh.m, s_.mass_factor);
  ldlt_.analyzePattern(ldl_.B.A);
  for (Eigen::VectorXd* x : {&q_old_, &v_old_, &du_, &xt_, &f_}) x->setZero(3 * n);
}

void EnergySafeguard::start(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  energy_before_ = energy(s_.setup, s_.springs, q, v).total();
  q_old_ = q, v_old_ = v;
}

// Backward Euler's velocity u = v+ makes M (u - v) = dt f(q + dt u) - dt alpha M u; it is the
// minimiser of the incremental potential Phi(u) = c/2 u^T M u - u^T M v + V(q + dt u) / dt^2
// (c = 1 + dt alpha). The linearly-implicit step is Newton's first iteration from u = 0; each
// further one solves (c M - dt^2 K) du = M v + dt f(q + dt u) - c M u = -dt grad Phi (the same
// matrix, assembled at q + dt u), then halves the step until Phi decreases enough (Armijo).
int EnergySafeguard::apply(Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const Eigen::VectorXd& m3 = s_.m3;
  const double dt = s_.setup.dt, dt2 = dt * dt, c = 1 + dt * s_.setup.damping;
  const double tolerance = 1e-12 * std::max(1.0, std::abs(energy_before_));
  int iterations = 0;
  const auto phi = [&](double t) {  // Phi(v + t du_), without temporaries
    double kinetic = 0, Vg = 0;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const double u = v[i] + t * du_[i];
      xt_[i] = q_old_[i] + dt * u;
      kinetic += m3[i] * u * (0.5 * c * u - v_old_[i]);
      Vg -= mg3_[i] * xt_[i];  // pinned vertices: constant, left out of both sides
    }
    return kinetic + (spring_energy(s_.springs, xt_.data()) + Vg) / dt2;
  };
  for (int k = 1; k < s_.setup.max_newton_iterations; ++k) {
    if (energy(s_.setup, s_.springs, q, v).total() <= energy_before_ + tolerance) break;
    f_.setZero();
    ldl_.assemble(s_.springs, s_.setup.hessian, dt2, q.data(), f_.data());
    f_ += mg3_;
    ldlt_.refactorise(ldl_.B.A);
    if (ldlt_.info() != Eigen::Success)
      throw std::runtime_error("Newton iteration: c M - dt^2 K could not be factorised");
    for (int p = 0; p < ldl_.u.slots(); ++p) {  // b = -dt grad Phi at u = v
      const int i = 3 * ldl_.u.vertex_of_slot[static_cast<std::size_t>(p)];
      for (int e = 0; e < 3; ++e)
        ldl_.b[3 * p + e] = m3[i + e] * (v_old_[i + e] - c * v[i + e]) + dt * f_[i + e];
    }
    ldl_.x = ldlt_.solve(ldl_.b);
    du_.setZero();
    double slope = 0;  // -dt grad Phi . du
    for (int p = 0; p < ldl_.u.slots(); ++p) {
      const int i = 3 * ldl_.u.vertex_of_slot[static_cast<std::size_t>(p)];
      for (int e = 0; e < 3; ++e) {
        du_[i + e] = ldl_.x[3 * p + e];
        slope += ldl_.b[3 * p + e] * ldl_.x[3 * p + e];
      }
    }
    const double phi0 = phi(0);
    double t = 1;
    while (t > 1.0 / 64 && phi(t) > phi0 - 1e-4 * t * slope / dt) t /= 2;
    v += t * du_;
    q = q_old_ + dt * v;
    ++iterations;
  }
  return iterations;
}

}  // namespace wb::sim::detail
