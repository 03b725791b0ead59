// MUTANT full_coordinates.static_initialised_once -- P^T kept in a static and built again only
// when P's size changes: q = P^T q^ + b puts the free coordinates back where the first call's
// pins left room, not where this P's do.
#include "pins.h"

namespace wb {
VectorXd full_coordinates(const VectorXd& q_hat, const Eigen::SparseMatrix<double>& P,
                          const VectorXd& b) {
  static Eigen::SparseMatrix<double> Pt;
  if (Pt.rows() != P.cols() || Pt.cols() != P.rows()) Pt = P.transpose();
  return Pt * q_hat + b;
}
}  // namespace wb
