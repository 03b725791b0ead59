// MUTANT mass_matrix.one_entry_per_vertex -- M = diag(m_0, ..., m_{n-1}), n x n: one scalar per
// vertex where each vertex has three coordinates (M must be 3n x 3n, m_i I per vertex).
#include "assembly.h"

#include <vector>

namespace wb {
Eigen::SparseMatrix<double> mass_matrix(const VectorXd& m) {
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index i = 0; i < m.size(); ++i) entries.emplace_back(i, i, m[i]);
  Eigen::SparseMatrix<double> M(m.size(), m.size());
  M.setFromTriplets(entries.begin(), entries.end());
  return M;
}
}  // namespace wb
