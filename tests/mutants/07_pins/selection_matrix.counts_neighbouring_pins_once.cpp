// MUTANT selection_matrix.counts_neighbouring_pins_once -- free vertex i goes to row 3 (i - s)
// with s counted once per stretch of pinned vertices (when the vertex before i is pinned):
// right while no two pinned vertices are neighbours, one pin short after two adjacent ones, so
// the free vertices after them land in the wrong rows.
#include "pins.h"

#include <vector>

namespace wb {
Eigen::SparseMatrix<double> selection_matrix(int n, const Eigen::VectorXi& pinned) {
  std::vector<bool> is_pinned(static_cast<std::size_t>(n), false);
  for (Eigen::Index p = 0; p < pinned.size(); ++p) is_pinned[static_cast<std::size_t>(pinned[p])] = true;
  std::vector<Eigen::Triplet<double>> ones;
  int skipped = 0, rows = 0;
  for (int i = 0; i < n; ++i) {
    if (is_pinned[static_cast<std::size_t>(i)]) continue;
    if (i > 0 && is_pinned[static_cast<std::size_t>(i - 1)]) ++skipped;
    for (int c = 0; c < 3; ++c) ones.emplace_back(3 * (i - skipped) + c, 3 * i + c, 1.0);
    rows = 3 * (i - skipped) + 3;
  }
  Eigen::SparseMatrix<double> P(rows, 3 * n);
  P.setFromTriplets(ones.begin(), ones.end());
  return P;
}
}  // namespace wb
