#include "wb/sim/multigrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace wb::sim {
namespace {

using Adjacency = std::vector<std::vector<std::pair<int, double>>>;  // (neighbour, strength)

// Each unmatched slot, in order, pairs with its strongest unmatched neighbour (or stays alone).
std::vector<int> pairwise(const Adjacency& adj, int& count) {
  const int n = static_cast<int>(adj.size());
  std::vector<int> match(static_cast<std::size_t>(n), -1);
  count = 0;
  for (int p = 0; p < n; ++p) {
    if (match[static_cast<std::size_t>(p)] >= 0) continue;
    int best = -1;
    double strongest = 0;
    for (const auto& [q, s] : adj[static_cast<std::size_t>(p)])
      if (q != p && match[static_cast<std::size_t>(q)] < 0 && s > strongest) best = q, strongest = s;
    match[static_cast<std::size_t>(p)] = count;
    if (best >= 0) match[static_cast<std::size_t>(best)] = count;
    ++count;
  }
  return match;
}

// The adjacency of the slots grouped by `group` (count groups): strengths summed.
Adjacency coarsen(const Adjacency& adj, const std::vector<int>& group, int count) {
  Adjacency out(static_cast<std::size_t>(count));
  for (std::size_t p = 0; p < adj.size(); ++p)
    for (const auto& [q, s] : adj[p]) {
      const int I = group[p], J = group[static_cast<std::size_t>(q)];
      if (I != J) out[static_cast<std::size_t>(I)].emplace_back(J, s);
    }
  for (auto& row : out) {
    std::sort(row.begin(), row.end());
    std::size_t w = 0;
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (w > 0 && row[w - 1].first == row[i].first) row[w - 1].second += row[i].second;
      else row[w++] = row[i];
    }
    row.resize(w);
  }
  return out;
}

double frobenius(const double* B) {
  double s = 0;
  for (int i = 0; i < 9; ++i) s += B[i] * B[i];
  return std::sqrt(s);
}

}  // namespace

int AggregationMultigrid::slots(int level) const {
  return levels_[static_cast<std::size_t>(level)].A->slots();
}

void AggregationMultigrid::setup(const BlockCsr& A, int coarsest_slots) {
  levels_.clear();
  levels_.emplace_back();
  levels_[0].A = &A;
  while (true) {
    Level& fine = levels_.back();
    const BlockCsr& M = *fine.A;
    const int n = M.slots();
    if (n <= coarsest_slots || levels_.size() >= 12) break;
    // the strengths of coupling: the Frobenius norms of the off-diagonal blocks
    Adjacency adj(static_cast<std::size_t>(n));
    for (int p = 0; p < n; ++p)
      for (int e = M.row_start[static_cast<std::size_t>(p)] + 1; e < M.row_start[static_cast<std::size_t>(p) + 1]; ++e) {
        const int q = M.col[static_cast<std::size_t>(e)];
        const double s = frobenius(M.val.data() + 9 * e);
        adj[static_cast<std::size_t>(p)].emplace_back(q, s);
        adj[static_cast<std::size_t>(q)].emplace_back(p, s);
      }
    int n1 = 0, n2 = 0;
    const std::vector<int> m1 = pairwise(adj, n1);
    const std::vector<int> m2 = pairwise(coarsen(adj, m1, n1), n2);
    if (n2 > 0.8 * n) break;  // hardly coarser: stop here
    fine.agg.resize(static_cast<std::size_t>(n));
    for (int p = 0; p < n; ++p) fine.agg[static_cast<std::size_t>(p)] = m2[static_cast<std::size_t>(m1[static_cast<std::size_t>(p)])];
    // the coarse pattern: a block (I, J) wherever some fine block couples I and J
    std::vector<std::vector<int>> upper(static_cast<std::size_t>(n2));
    for (int p = 0; p < n; ++p)
      for (int e = M.row_start[static_cast<std::size_t>(p)]; e < M.row_start[static_cast<std::size_t>(p) + 1]; ++e) {
        const int I = fine.agg[static_cast<std::size_t>(p)], J = fine.agg[static_cast<std::size_t>(M.col[static_cast<std::size_t>(e)])];
        if (I != J) upper[static_cast<std::size_t>(std::min(I, J))].push_back(std::max(I, J));
      }
    Level coarse;
    BlockCsr& C = coarse.own;
    C.row_start.assign(static_cast<std::size_t>(n2) + 1, 0);
    for (int I = 0; I < n2; ++I) {
      auto& row = upper[static_cast<std::size_t>(I)];
      std::sort(row.begin(), row.end());
      row.erase(std::unique(row.begin(), row.end()), row.end());
      C.row_start[static_cast<std::size_t>(I)] = static_cast<int>(C.col.size());
      C.col.push_back(I);
      C.col.insert(C.col.end(), row.begin(), row.end());
    }
    C.row_start[static_cast<std::size_t>(n2)] = static_cast<int>(C.col.size());
    C.val.assign(9 * C.col.size(), 0.0);
    // where each fine block goes
    fine.target.resize(M.col.size());
    fine.mode.resize(M.col.size());
    for (int p = 0; p < n; ++p)
      for (int e = M.row_start[static_cast<std::size_t>(p)]; e < M.row_start[static_cast<std::size_t>(p) + 1]; ++e) {
        const int q = M.col[static_cast<std::size_t>(e)];
        const int I = fine.agg[static_cast<std::size_t>(p)], J = fine.agg[static_cast<std::size_t>(q)];
        int c;
        char mode;
        if (I == J) {
          c = C.row_start[static_cast<std::size_t>(I)];
          mode = p == q ? 0 : 2;  // both A_pq and A_qp = A_pq^T land in the diagonal block
        } else {
          const int lo = std::min(I, J), hi = std::max(I, J);
          const auto begin = C.col.begin() + C.row_start[static_cast<std::size_t>(lo)] + 1;
          const auto end = C.col.begin() + C.row_start[static_cast<std::size_t>(lo) + 1];
          c = static_cast<int>(std::lower_bound(begin, end, hi) - C.col.begin());
          mode = I < J ? 0 : 1;
        }
        fine.target[static_cast<std::size_t>(e)] = c;
        fine.mode[static_cast<std::size_t>(e)] = mode;
      }
    levels_.push_back(std::move(coarse));
    // levels_ may have reallocated: point every owned matrix at itself again
    for (std::size_t l = 1; l < levels_.size(); ++l) levels_[l].A = &levels_[l].own;
    levels_[0].A = &A;
    galerkin(levels_.size() - 2);  // its values: the next level's strengths of coupling
  }
  for (Level& L : levels_) {
    const int n = L.A->slots();
    L.dinv.assign(static_cast<std::size_t>(6 * n), 0.0);
    L.x = L.b = L.acc = L.tmp = L.keep = Eigen::VectorXd::Zero(3 * n);
  }
  const int nc = 3 * levels_.back().A->slots();
  dense_ = Eigen::MatrixXd::Zero(nc, nc);
  coarse_ = Eigen::LLT<Eigen::MatrixXd>(nc);
}

void AggregationMultigrid::galerkin(std::size_t l) {
  // the next level's blocks: the sums P^T A P of this level's through the maps found at setup
  const Level& fine = levels_[l];
  const BlockCsr& M = *fine.A;
  BlockCsr& C = levels_[l + 1].own;
  std::fill(C.val.begin(), C.val.end(), 0.0);
  for (std::size_t e = 0; e < M.col.size(); ++e) {
    const double* B = M.val.data() + 9 * e;
    double* T = C.val.data() + 9 * static_cast<std::size_t>(fine.target[e]);
    switch (fine.mode[e]) {
      case 0:
        for (int i = 0; i < 9; ++i) T[i] += B[i];
        break;
      case 1:
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) T[3 * r + c] += B[3 * c + r];
        break;
      default:
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) T[3 * r + c] += B[3 * r + c] + B[3 * c + r];
    }
  }
}

void AggregationMultigrid::update(const BlockCsr& A) {
  levels_[0].A = &A;
  for (std::size_t l = 0; l + 1 < levels_.size(); ++l) galerkin(l);
  for (Level& L : levels_) {
    const BlockCsr& M = *L.A;
    for (int p = 0; p < M.slots(); ++p)
      invert_sym3(M.val.data() + 9 * M.row_start[static_cast<std::size_t>(p)], L.dinv.data() + 6 * p);
  }
  const BlockCsr& C = *levels_.back().A;
  for (int p = 0; p < C.slots(); ++p)
    for (int e = C.row_start[static_cast<std::size_t>(p)]; e < C.row_start[static_cast<std::size_t>(p) + 1]; ++e) {
      const int q = C.col[static_cast<std::size_t>(e)];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const double x = C.val[9 * static_cast<std::size_t>(e) + 3 * static_cast<std::size_t>(r) + static_cast<std::size_t>(c)];
          dense_(3 * p + r, 3 * q + c) = x;
          dense_(3 * q + c, 3 * p + r) = x;
        }
    }
  coarse_.compute(dense_);
  if (coarse_.info() != Eigen::Success)
    throw std::runtime_error("multigrid: the coarsest matrix is not positive definite");
}

void AggregationMultigrid::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
  levels_[0].b = r;
  cycle(0);
  z = levels_[0].x;
}

void AggregationMultigrid::cycle(int l) {
  Level& L = levels_[static_cast<std::size_t>(l)];
  if (static_cast<std::size_t>(l) + 1 == levels_.size()) {
    L.x = L.b;
    coarse_.solveInPlace(L.x);
    return;
  }
  const BlockCsr& M = *L.A;
  const int n = M.slots();
  const int* start = M.row_start.data();
  const int* col = M.col.data();
  const double* val = M.val.data();
  double* x = L.x.data();
  const double* b = L.b.data();
  double* acc = L.acc.data();
  // 1. forward block Gauss-Seidel from x = 0: x_p = D_p^-1 (b_p - sum_{q<p} A_pq x_q); the
  //    lower blocks are the upper ones transposed, scattered into acc as x_p is found
  L.acc.setZero();
  for (int p = 0; p < n; ++p) {
    const double s[3] = {b[3 * p] - acc[3 * p], b[3 * p + 1] - acc[3 * p + 1], b[3 * p + 2] - acc[3 * p + 2]};
    apply_sym3(L.dinv.data() + 6 * p, s[0], s[1], s[2], x + 3 * p);
    const double x0 = x[3 * p], x1 = x[3 * p + 1], x2 = x[3 * p + 2];
    for (int e = start[p] + 1; e < start[p + 1]; ++e) {
      const double* B = val + 9 * e;
      double* a = acc + 3 * col[e];
      a[0] += B[0] * x0 + B[3] * x1 + B[6] * x2;
      a[1] += B[1] * x0 + B[4] * x1 + B[7] * x2;
      a[2] += B[2] * x0 + B[5] * x1 + B[8] * x2;
    }
  }
  // 2. the residual b - A x is minus the upper part, -sum_{q>p} A_pq x_q (the lower part and
  //    the diagonal cancel b exactly after the sweep); restricted by sums over aggregates
  Level& C = levels_[static_cast<std::size_t>(l) + 1];
  C.b.setZero();
  for (int p = 0; p < n; ++p) {
    double r0 = 0, r1 = 0, r2 = 0;
    for (int e = start[p] + 1; e < start[p + 1]; ++e) {
      const double* B = val + 9 * e;
      const double* u = x + 3 * col[e];
      r0 -= B[0] * u[0] + B[1] * u[1] + B[2] * u[2];
      r1 -= B[3] * u[0] + B[4] * u[1] + B[5] * u[2];
      r2 -= B[6] * u[0] + B[7] * u[1] + B[8] * u[2];
    }
    double* cb = C.b.data() + 3 * L.agg[static_cast<std::size_t>(p)];
    cb[0] += r0, cb[1] += r1, cb[2] += r2;
  }
  // 3. the coarse correction, prolonged (piecewise constant). Below the finest level the
  //    correction is a W-cycle: the coarse level is cycled twice, the second time on what the
  //    first left of its residual (the levels shrink 4x, so this costs about one more fine
  //    sweep and keeps the iteration count of plain aggregation from growing with the levels).
  cycle(l + 1);
  if (l + 2 < static_cast<int>(levels_.size())) {
    C.A->multiply(C.x, C.tmp);  // tmp = A_c x_c
    C.keep = C.x;
    C.b -= C.tmp;               // the coarse residual
    cycle(l + 1);
    C.x += C.keep;
  }
  for (int p = 0; p < n; ++p) {
    const double* e = C.x.data() + 3 * L.agg[static_cast<std::size_t>(p)];
    x[3 * p] += e[0], x[3 * p + 1] += e[1], x[3 * p + 2] += e[2];
  }
  // 4. backward block Gauss-Seidel: the lower part with the current x first, then rows in
  //    reverse, each with the upper part already updated
  L.acc.setZero();
  for (int p = 0; p < n; ++p) {
    const double x0 = x[3 * p], x1 = x[3 * p + 1], x2 = x[3 * p + 2];
    for (int e = start[p] + 1; e < start[p + 1]; ++e) {
      const double* B = val + 9 * e;
      double* a = acc + 3 * col[e];
      a[0] += B[0] * x0 + B[3] * x1 + B[6] * x2;
      a[1] += B[1] * x0 + B[4] * x1 + B[7] * x2;
      a[2] += B[2] * x0 + B[5] * x1 + B[8] * x2;
    }
  }
  for (int p = n - 1; p >= 0; --p) {
    double s[3] = {b[3 * p] - acc[3 * p], b[3 * p + 1] - acc[3 * p + 1], b[3 * p + 2] - acc[3 * p + 2]};
    for (int e = start[p] + 1; e < start[p + 1]; ++e) {
      const double* B = val + 9 * e;
      const double* u = x + 3 * col[e];
      s[0] -= B[0] * u[0] + B[1] * u[1] + B[2] * u[2];
      s[1] -= B[3] * u[0] + B[4] * u[1] + B[5] * u[2];
      s[2] -= B[6] * u[0] + B[7] * u[1] + B[8] * u[2];
    }
    apply_sym3(L.dinv.data() + 6 * p, s[0], s[1], s[2], x + 3 * p);
  }
}

}  // namespace wb::sim
