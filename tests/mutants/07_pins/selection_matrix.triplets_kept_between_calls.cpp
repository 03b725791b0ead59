// MUTANT selection_matrix.triplets_kept_between_calls -- the triplet list is a static vector
// (to save allocations) that is never cleared: the first P is right, a second call sums the
// old ones into the new matrix (entries 2 instead of 1).
#include "pins.h"

#include <vector>

namespace wb {
Eigen::SparseMatrix<double> selection_matrix(int n, const Eigen::VectorXi& pinned) {
  std::vector<bool> is_pinned(static_cast<std::size_t>(n), false);
  for (Eigen::Index p = 0; p < pinned.size(); ++p) is_pinned[static_cast<std::size_t>(pinned[p])] = true;
  static std::vector<Eigen::Triplet<double>> ones;
  int row = 0;
  for (int i = 0; i < n; ++i)
    if (!is_pinned[static_cast<std::size_t>(i)])
      for (int c = 0; c < 3; ++c) ones.emplace_back(row++, 3 * i + c, 1.0);
  Eigen::SparseMatrix<double> P(row, 3 * n);
  std::vector<Eigen::Triplet<double>> fitting;  // those of earlier calls that fit this shape
  for (const auto& t : ones)
    if (t.row() < row && t.col() < 3 * n) fitting.push_back(t);
  P.setFromTriplets(fitting.begin(), fitting.end());
  return P;
}
}  // namespace wb
