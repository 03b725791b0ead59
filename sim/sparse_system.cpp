#include "wb/sim/sparse_system.h"

#include "wb/sim/multigrid.h"

#include <Eigen/OrderingMethods>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace wb::sim {

bool Unknowns::identity() const {
  for (std::size_t v = 0; v < slot_of_vertex.size(); ++v)
    if (slot_of_vertex[v] != static_cast<int>(v)) return false;
  return true;
}

Unknowns natural_unknowns(int vertices, const Eigen::VectorXi& pinned) {
  Unknowns u;
  u.slot_of_vertex.assign(static_cast<std::size_t>(vertices), 0);
  for (Eigen::Index i = 0; i < pinned.size(); ++i) {
    if (pinned[i] < 0 || pinned[i] >= vertices)
      throw std::invalid_argument("pinned vertex " + std::to_string(pinned[i]) +
                                  " is not a vertex (there are " + std::to_string(vertices) + ")");
    u.slot_of_vertex[static_cast<std::size_t>(pinned[i])] = -1;
  }
  for (int v = 0; v < vertices; ++v)
    if (u.slot_of_vertex[static_cast<std::size_t>(v)] == 0) {
      u.slot_of_vertex[static_cast<std::size_t>(v)] = u.slots();
      u.vertex_of_slot.push_back(v);
    }
  return u;
}

namespace {

// The slots (pa, pb) of spring j, -1 for a pinned end.
std::pair<int, int> slots_of(const SpringSet& s, const Unknowns& u, int j) {
  return {u.slot_of_vertex[static_cast<std::size_t>(s.a[static_cast<std::size_t>(j)])],
          u.slot_of_vertex[static_cast<std::size_t>(s.b[static_cast<std::size_t>(j)])]};
}

}  // namespace

Unknowns amd_unknowns(int vertices, const Eigen::VectorXi& pinned, const SpringSet& springs) {
  const Unknowns nat = natural_unknowns(vertices, pinned);
  const int n = nat.slots();
  std::vector<Eigen::Triplet<double>> graph;
  graph.reserve(static_cast<std::size_t>(n + 2 * springs.size()));
  for (int p = 0; p < n; ++p) graph.emplace_back(p, p, 1.0);
  for (int j = 0; j < springs.size(); ++j) {
    const auto [pa, pb] = slots_of(springs, nat, j);
    if (pa >= 0 && pb >= 0) graph.emplace_back(pa, pb, 1.0), graph.emplace_back(pb, pa, 1.0);
  }
  Eigen::SparseMatrix<double> G(n, n);
  G.setFromTriplets(graph.begin(), graph.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
  Eigen::AMDOrdering<int>()(G, perm);  // perm.indices()[new] = old (Eigen's "inverse" order)
  Unknowns u;
  u.slot_of_vertex.assign(static_cast<std::size_t>(vertices), -1);
  u.vertex_of_slot.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const int v = nat.vertex_of_slot[static_cast<std::size_t>(perm.indices()[k])];
    u.vertex_of_slot[static_cast<std::size_t>(k)] = v;
    u.slot_of_vertex[static_cast<std::size_t>(v)] = k;
  }
  return u;
}

namespace {

int value_index(const Eigen::SparseMatrix<double>& A, int row, int col) {
  const int* begin = A.innerIndexPtr() + A.outerIndexPtr()[col];
  const int* end = A.innerIndexPtr() + A.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  if (it == end || *it != row) throw std::logic_error("UpperCsc: entry missing from the pattern");
  return static_cast<int>(it - A.innerIndexPtr());
}

}  // namespace

UpperCsc::UpperCsc(const SpringSet& springs, const Unknowns& u) {
  std::vector<Eigen::Triplet<double>> pattern;
  pattern.reserve(static_cast<std::size_t>(6 * u.slots() + 9 * springs.size()));
  for (int p = 0; p < u.slots(); ++p)
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) pattern.emplace_back(3 * p + r, 3 * p + c, 0.0);
  for (int j = 0; j < springs.size(); ++j) {
    const auto [pa, pb] = slots_of(springs, u, j);
    if (pa < 0 || pb < 0) continue;
    const int lo = std::min(pa, pb), hi = std::max(pa, pb);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) pattern.emplace_back(3 * lo + r, 3 * hi + c, 0.0);
  }
  A.resize(u.size(), u.size());
  A.setFromTriplets(pattern.begin(), pattern.end());
  A.makeCompressed();
  diag.resize(static_cast<std::size_t>(6 * u.slots()));
  for (int p = 0; p < u.slots(); ++p)
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c)
        diag[static_cast<std::size_t>(6 * p + sym6(r, c))] = value_index(A, 3 * p + r, 3 * p + c);
  offdiag.assign(static_cast<std::size_t>(9 * springs.size()), -1);
  for (int j = 0; j < springs.size(); ++j) {
    const auto [pa, pb] = slots_of(springs, u, j);
    if (pa < 0 || pb < 0) continue;
    const int lo = std::min(pa, pb), hi = std::max(pa, pb);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        offdiag[static_cast<std::size_t>(9 * j + 3 * r + c)] = value_index(A, 3 * lo + r, 3 * hi + c);
  }
}

BlockCsr::BlockCsr(const SpringSet& springs, const Unknowns& u) {
  const int n = u.slots();
  std::vector<std::vector<std::pair<int, int>>> rows(static_cast<std::size_t>(n));  // (q, spring)
  for (int j = 0; j < springs.size(); ++j) {
    const auto [pa, pb] = slots_of(springs, u, j);
    if (pa < 0 || pb < 0) continue;
    rows[static_cast<std::size_t>(std::min(pa, pb))].emplace_back(std::max(pa, pb), j);
  }
  row_start.assign(static_cast<std::size_t>(n) + 1, 0);
  spring_block.assign(static_cast<std::size_t>(springs.size()), -1);
  col.clear();
  for (int p = 0; p < n; ++p) {
    auto& r = rows[static_cast<std::size_t>(p)];
    std::sort(r.begin(), r.end());
    row_start[static_cast<std::size_t>(p)] = static_cast<int>(col.size());
    col.push_back(p);  // the diagonal block first
    for (const auto& [q, j] : r) {
      spring_block[static_cast<std::size_t>(j)] = static_cast<int>(col.size());
      col.push_back(q);  // a spring mesh lists each pair (a, b) once: one block per spring
    }
  }
  row_start[static_cast<std::size_t>(n)] = static_cast<int>(col.size());
  val.assign(9 * col.size(), 0.0);
}

double BlockCsr::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  const int n = slots();
  const double* xp = x.data();
  double* yp = y.data();
  std::fill(yp, yp + 3 * n, 0.0);
  double xAx = 0;
  for (int p = 0; p < n; ++p) {
    const double x0 = xp[3 * p], x1 = xp[3 * p + 1], x2 = xp[3 * p + 2];
    const int begin = row_start[static_cast<std::size_t>(p)];
    const int end = row_start[static_cast<std::size_t>(p) + 1];
    const double* d = val.data() + 9 * begin;  // diagonal block
    double y0 = yp[3 * p] + d[0] * x0 + d[1] * x1 + d[2] * x2;
    double y1 = yp[3 * p + 1] + d[3] * x0 + d[4] * x1 + d[5] * x2;
    double y2 = yp[3 * p + 2] + d[6] * x0 + d[7] * x1 + d[8] * x2;
    for (int e = begin + 1; e < end; ++e) {
      const double* B = val.data() + 9 * e;
      const int q = 3 * col[static_cast<std::size_t>(e)];
      const double u0 = xp[q], u1 = xp[q + 1], u2 = xp[q + 2];
      y0 += B[0] * u0 + B[1] * u1 + B[2] * u2;  // y_p += B x_q
      y1 += B[3] * u0 + B[4] * u1 + B[5] * u2;
      y2 += B[6] * u0 + B[7] * u1 + B[8] * u2;
      yp[q] += B[0] * x0 + B[3] * x1 + B[6] * x2;  // y_q += B^T x_p
      yp[q + 1] += B[1] * x0 + B[4] * x1 + B[7] * x2;
      yp[q + 2] += B[2] * x0 + B[5] * x1 + B[8] * x2;
    }
    yp[3 * p] = y0, yp[3 * p + 1] = y1, yp[3 * p + 2] = y2;  // row p is complete here
    xAx += x0 * y0 + x1 * y1 + x2 * y2;
  }
  return xAx;
}

Eigen::SparseMatrix<double> BlockCsr::to_sparse() const {
  std::vector<Eigen::Triplet<double>> t;
  for (int p = 0; p < slots(); ++p)
    for (int e = row_start[static_cast<std::size_t>(p)]; e < row_start[static_cast<std::size_t>(p) + 1]; ++e) {
      const int q = col[static_cast<std::size_t>(e)];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const double x = val[9 * static_cast<std::size_t>(e) + 3 * static_cast<std::size_t>(r) + static_cast<std::size_t>(c)];
          t.emplace_back(3 * p + r, 3 * q + c, x);
          if (q != p) t.emplace_back(3 * q + c, 3 * p + r, x);
        }
    }
  Eigen::SparseMatrix<double> A(3 * slots(), 3 * slots());
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

PreconditionedCG::PreconditionedCG() = default;
PreconditionedCG::~PreconditionedCG() = default;
PreconditionedCG::PreconditionedCG(PreconditionedCG&&) noexcept = default;
PreconditionedCG& PreconditionedCG::operator=(PreconditionedCG&&) noexcept = default;

PreconditionedCG::PreconditionedCG(int slots, Preconditioner kind)
    : kind_(kind), inv_(static_cast<std::size_t>(6 * slots)), r_(3 * slots), z_(3 * slots),
      p_(3 * slots), Ap_(3 * slots) {
  if (kind == Preconditioner::multigrid) mg_ = std::make_unique<AggregationMultigrid>();
}

void PreconditionedCG::prepare(const BlockCsr& A) {
  if (kind_ == Preconditioner::multigrid && !mg_->ready()) mg_->setup(A);
}

void PreconditionedCG::set_preconditioner(const BlockCsr& A) {
  if (kind_ == Preconditioner::multigrid) {
    if (!mg_->ready()) mg_->setup(A);
    mg_->update(A);
    return;
  }
  const int slots = A.slots();
  for (int p = 0; p < slots; ++p) {
    const double* d = A.val.data() + 9 * A.row_start[static_cast<std::size_t>(p)];
    double* o = inv_.data() + 6 * p;
    if (kind_ == Preconditioner::jacobi) {
      o[0] = 1 / d[0], o[3] = 1 / d[4], o[5] = 1 / d[8];
      o[1] = o[2] = o[4] = 0;
      continue;
    }
    invert_sym3(d, o);
  }
}

int PreconditionedCG::solve(const BlockCsr& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         double tol, int max_iterations) {
  const int slots = A.slots();
  const double b2 = b.squaredNorm();
  if (!std::isfinite(b2)) {  // a right-hand side that is not finite has no solution to seek
    relative_residual_ = std::numeric_limits<double>::quiet_NaN();
    return -1;
  }
  if (b2 == 0) {
    x.setZero();
    relative_residual_ = 0;
    return 0;
  }
  const double threshold = tol * tol * b2;
  const double* o = inv_.data();
  double* r = r_.data();
  double* z = z_.data();
  // r = b - A x, z = P^-1 r, p = z
  A.multiply(x, Ap_);
  double r2 = 0, rz = 0;
  const bool mg = kind_ == Preconditioner::multigrid;
  for (int s = 0; s < slots; ++s) {
    const double* w = o + 6 * s;
    const int i = 3 * s;
    const double r0 = b[i] - Ap_[i], r1 = b[i + 1] - Ap_[i + 1], r2_ = b[i + 2] - Ap_[i + 2];
    r[i] = r0, r[i + 1] = r1, r[i + 2] = r2_;
    r2 += r0 * r0 + r1 * r1 + r2_ * r2_;
    if (mg) continue;
    apply_sym3(w, r0, r1, r2_, z + i);
    rz += r0 * z[i] + r1 * z[i + 1] + r2_ * z[i + 2];
  }
  if (mg && r2 > threshold) {
    mg_->apply(r_, z_);
    rz = r_.dot(z_);
  }
  p_ = z_;
  int it = 0;
  double* xp = x.data();
  double* pp = p_.data();
  const double* Ap = Ap_.data();
  while (r2 > threshold && it < max_iterations) {
    const double pAp = A.multiply(p_, Ap_);
    if (!(pAp > 0)) {  // negative curvature: A is not positive definite, CG does not apply
      relative_residual_ = std::sqrt(r2 / b2);
      return -1;
    }
    const double alpha = rz / pAp;
    // x += alpha p, r -= alpha A p, (block-)Jacobi: z = P^-1 r; and the dots, in one pass
    double rz_next = 0;
    r2 = 0;
    for (int s = 0; s < slots; ++s) {
      const double* w = o + 6 * s;
      const int i = 3 * s;
      xp[i] += alpha * pp[i], xp[i + 1] += alpha * pp[i + 1], xp[i + 2] += alpha * pp[i + 2];
      const double r0 = r[i] - alpha * Ap[i], r1 = r[i + 1] - alpha * Ap[i + 1],
                   r2_ = r[i + 2] - alpha * Ap[i + 2];
      r[i] = r0, r[i + 1] = r1, r[i + 2] = r2_;
      r2 += r0 * r0 + r1 * r1 + r2_ * r2_;
      if (mg) continue;
      apply_sym3(w, r0, r1, r2_, z + i);
      rz_next += r0 * z[i] + r1 * z[i + 1] + r2_ * z[i + 2];
    }
    ++it;
    if (r2 <= threshold) break;
    if (mg) {  // z = one multigrid cycle on r
      mg_->apply(r_, z_);
      rz_next = r_.dot(z_);
    }
    const double beta = rz_next / rz;
    rz = rz_next;
    for (int i = 0; i < 3 * slots; ++i) pp[i] = z[i] + beta * pp[i];
  }
  relative_residual_ = std::sqrt(r2 / b2);
  return r2 <= threshold ? it : -1;
}

}  // namespace wb::sim
