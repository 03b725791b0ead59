// Random spring meshes for the equivalence programs of chapters 6 and 7 (see equivalence.h):
// 2 to 6 vertices, 1 to 8 springs between distinct vertices in either order (b < a too), rest
// lengths (0 too) and stiffnesses of their own, positions anywhere.
#pragma once

#include "assembly.h"
#include "equivalence.h"

#include <algorithm>
#include <utility>

namespace wb::equivalence {

struct Mesh {
  Eigen::Index n;
  VectorXd q, m, l0, k;
  Eigen::MatrixXi E;
  std::string text;
};

inline Mesh mesh(Draw& d) {
  Mesh h;
  h.n = d.integer(2, 6);
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < h.n; ++a)
    for (int b = a + 1; b < h.n; ++b) pairs.push_back(d.coin() ? std::make_pair(a, b) : std::make_pair(b, a));
  d.shuffle(pairs);
  const int s = std::min<int>(static_cast<int>(pairs.size()), d.integer(1, 8));
  h.E.resize(s, 2);
  for (int j = 0; j < s; ++j) h.E.row(j) << pairs[static_cast<std::size_t>(j)].first, pairs[static_cast<std::size_t>(j)].second;
  h.q = d.vector(3 * h.n, -2, 2);
  h.m = d.vector(h.n, 0.1, 3);
  h.l0 = d.vector(s, 0.1, 2);
  if (d.integer(0, 3) == 0) h.l0[0] = 0.0;
  h.k = d.vector(s, 1, 50);
  h.text = "n = " + std::to_string(h.n) + ", E = " + text(Eigen::VectorXi(h.E.reshaped<Eigen::RowMajor>())) +
           ", q = " + text(h.q) + ", l0 = " + text(h.l0) + ", k = " + text(h.k);
  return h;
}

}  // namespace wb::equivalence
