// MUTANT assemble_stiffness.duplicates_overwritten -- K.coeffRef(r, c) = K_j(r, c): each
// spring's entry replaces what the springs before it put there, where duplicates must add up
// (the diagonal block of a vertex shared by several springs keeps only the last one).
#include "assembly.h"
#include "springs_3d.h"

namespace wb {
Eigen::SparseMatrix<double> assemble_stiffness(const VectorXd& q, const Eigen::MatrixXi& E,
                                               const VectorXd& l0, const VectorXd& k) {
  Eigen::SparseMatrix<double> K(q.size(), q.size());
  for (Eigen::Index j = 0; j < E.rows(); ++j) {
    const int v[2] = {E(j, 0), E(j, 1)};
    const Matrix6d Kj = -spring_hessian(q.segment<3>(3 * v[0]), q.segment<3>(3 * v[1]), l0[j], k[j]);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) K.coeffRef(3 * v[r / 3] + r % 3, 3 * v[c / 3] + c % 3) = Kj(r, c);
  }
  K.makeCompressed();
  return K;
}
}  // namespace wb
