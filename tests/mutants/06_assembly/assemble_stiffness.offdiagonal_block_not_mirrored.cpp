// MUTANT assemble_stiffness.offdiagonal_block_not_mirrored -- the coupling block K_ab added at
// (a, b) and again at (a, b) instead of its transpose at (b, a): E_j^T K_j E_j written without
// its symmetric half, so K is not symmetric.
#include "assembly.h"
#include "springs_3d.h"

#include <vector>

namespace wb {
Eigen::SparseMatrix<double> assemble_stiffness(const VectorXd& q, const Eigen::MatrixXi& E,
                                               const VectorXd& l0, const VectorXd& k) {
  std::vector<Eigen::Triplet<double>> entries;
  const auto add = [&](int row, int col, const Matrix3d& block) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) entries.emplace_back(3 * row + r, 3 * col + c, block(r, c));
  };
  for (Eigen::Index j = 0; j < E.rows(); ++j) {
    const int a = E(j, 0), b = E(j, 1);
    const Matrix6d Kj = -spring_hessian(q.segment<3>(3 * a), q.segment<3>(3 * b), l0[j], k[j]);
    add(a, a, Kj.topLeftCorner<3, 3>());
    add(b, b, Kj.bottomRightCorner<3, 3>());
    add(a, b, Kj.topRightCorner<3, 3>());
    add(a, b, Kj.bottomLeftCorner<3, 3>());
  }
  Eigen::SparseMatrix<double> K(q.size(), q.size());
  K.setFromTriplets(entries.begin(), entries.end());
  return K;
}
}  // namespace wb
