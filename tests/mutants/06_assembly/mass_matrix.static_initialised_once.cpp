// MUTANT mass_matrix.static_initialised_once -- M = diag(m_i I) kept in a static and built again
// only when the number of vertices changes: a later mesh of the same size gets the first mesh's
// masses.
#include "assembly.h"

namespace wb {
Eigen::SparseMatrix<double> mass_matrix(const VectorXd& m) {
  static Eigen::SparseMatrix<double> M;
  if (M.rows() != 3 * m.size()) {
    VectorXd diagonal(3 * m.size());
    for (Eigen::Index i = 0; i < m.size(); ++i) diagonal.segment<3>(3 * i).setConstant(m[i]);
    M = MatrixXd(diagonal.asDiagonal()).sparseView();
  }
  return M;
}
}  // namespace wb
