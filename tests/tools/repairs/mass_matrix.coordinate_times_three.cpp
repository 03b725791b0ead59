// A student's mass_matrix with an index slip of their own: the row of coordinate c of vertex i
// written i + 3 c instead of 3 i + c. The repair search must point at line 14 and say "index".
#include "assembly.h"

#include <vector>

namespace wb {

Eigen::SparseMatrix<double> mass_matrix(const VectorXd& m) {
  std::vector<Eigen::Triplet<double>> diagonal;
  const Eigen::Index dofs = 3 * m.size();
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const Eigen::Index row = i + 3 * c;
      diagonal.emplace_back(row, row, m(i));
    }
  }
  Eigen::SparseMatrix<double> M(dofs, dofs);
  M.setFromTriplets(diagonal.begin(), diagonal.end());
  return M;
}

}  // namespace wb
