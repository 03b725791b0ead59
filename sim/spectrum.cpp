// The fast kernels' spectrum: omega_max of the scene linearised at q by Lanczos (the driver
// turns it into the stable step bound of an explicit integrator, wb/step_driver.h).
#include "fast_kernels.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace wb::sim {

// ---------------------------------------------------------------------------------------------
// omega_max by Lanczos
// ---------------------------------------------------------------------------------------------

double FastKernels::max_frequency(const Eigen::VectorXd& q) const {
  // Lanczos on W^1/2 (d2V/dq2) W^1/2, W = M^-1 with 0 at the pinned coordinates: its largest
  // eigenvalue is omega_max^2 of the scene linearised at the start state.
  const Eigen::Index N = q.size();
  const Eigen::VectorXd s = w3_.cwiseSqrt();
  const auto apply = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    const Eigen::VectorXd z = s.cwiseProduct(x);
    y.setZero(N);
    for (int j = 0; j < springs_.size(); ++j) {
      double fa[3], H[6];
      spring_force_and_hessian(springs_, j, q.data(), setup_.hessian, fa, H);
      const int a = 3 * springs_.a[static_cast<std::size_t>(j)];
      const int b = 3 * springs_.b[static_cast<std::size_t>(j)];
      for (int r = 0; r < 3; ++r) {
        double Hd = 0;
        for (int c = 0; c < 3; ++c) Hd += H[sym6(r, c)] * (z[b + c] - z[a + c]);
        y[a + r] -= Hd;
        y[b + r] += Hd;
      }
    }
    y = s.cwiseProduct(y);
  };
  const int free = static_cast<int>((w3_.array() > 0).count());
  const int m = std::max(1, std::min(free, 120));
  Eigen::VectorXd x(N), y(N), x_prev = Eigen::VectorXd::Zero(N);
  for (Eigen::Index i = 0; i < N; ++i) x[i] = s[i] > 0 ? std::sin(1.7 * static_cast<double>(i) + 0.3) + 1.1 : 0.0;
  x.normalize();
  Eigen::VectorXd alpha(m), beta = Eigen::VectorXd::Zero(m);
  int k = 0;
  for (; k < m; ++k) {
    apply(x, y);
    alpha[k] = x.dot(y);
    y -= alpha[k] * x + (k > 0 ? beta[k - 1] : 0.0) * x_prev;
    const double bk = y.norm();
    if (k + 1 == m || bk < 1e-12 * std::abs(alpha[k]) || bk == 0) {
      ++k;
      break;
    }
    beta[k] = bk;
    x_prev = x;
    x = y / bk;
  }
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(k, k);
  for (int i = 0; i < k; ++i) {
    T(i, i) = alpha[i];
    if (i + 1 < k) T(i, i + 1) = T(i + 1, i) = beta[i];
  }
  const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(T).eigenvalues().maxCoeff();
  return std::sqrt(std::max(lambda, 0.0));
}

}  // namespace wb::sim
