// MUTANT pinned_positions.static_initialised_once -- b = q - P^T P q kept in a static ("the pins
// do not move") and computed again only when the size of q changes: a later q or P of the same
// size gets the first call's pinned positions.
#include "pins.h"

namespace wb {
VectorXd pinned_positions(const VectorXd& q, const Eigen::SparseMatrix<double>& P) {
  static VectorXd b;
  if (b.size() != q.size()) b = q - P.transpose() * (P * q);
  return b;
}
}  // namespace wb
