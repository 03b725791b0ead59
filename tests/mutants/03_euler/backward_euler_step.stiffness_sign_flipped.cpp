// MUTANT backward_euler_step.stiffness_sign_flipped -- the top-right block of I - dt A^-1 B
// written as +dt M^-1 K: K taken as the Hessian d2V/dq2 instead of df/dq = -d2V/dq2.
#include "euler.h"

#include <Eigen/LU>

namespace wb {
void backward_euler_step(const Dynamics& d, double dt, State& y, Workspace& w) {
  const Eigen::Index n = y.size();
  MatrixXd K(n, n);
  d.K(y.q, K);
  d.f(y.q, y.v, w.f);
  const VectorXd Minv = d.m.cwiseInverse();
  MatrixXd S = MatrixXd::Identity(2 * n, 2 * n);
  S.topRightCorner(n, n) = dt * (Minv.asDiagonal() * K);
  S.bottomLeftCorner(n, n) = -dt * MatrixXd::Identity(n, n);
  VectorXd rhs(2 * n);
  rhs << y.v + dt * Minv.cwiseProduct(w.f - K * y.q), y.q;
  const VectorXd yp = S.partialPivLu().solve(rhs);
  y.v = yp.head(n);
  y.q = yp.tail(n);
}
}  // namespace wb
