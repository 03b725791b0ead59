// MUTANT assemble_stiffness.assumes_b_is_a_plus_one -- K_j's 6 rows and columns written from
// offset 3a onwards, as if vertex b always came right after a: right on a chain, the blocks of
// vertex b land at the wrong offset on any other mesh.
#include "assembly.h"
#include "springs_3d.h"

#include <vector>

namespace wb {
Eigen::SparseMatrix<double> assemble_stiffness(const VectorXd& q, const Eigen::MatrixXi& E,
                                               const VectorXd& l0, const VectorXd& k) {
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index j = 0; j < E.rows(); ++j) {
    const int a = E(j, 0), b = E(j, 1);
    const Matrix6d Kj = -spring_hessian(q.segment<3>(3 * a), q.segment<3>(3 * b), l0[j], k[j]);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        if (3 * a + r < q.size() && 3 * a + c < q.size())
          entries.emplace_back(3 * a + r, 3 * a + c, Kj(r, c));
  }
  Eigen::SparseMatrix<double> K(q.size(), q.size());
  K.setFromTriplets(entries.begin(), entries.end());
  return K;
}
}  // namespace wb
