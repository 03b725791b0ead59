// The sparse system of an implicit step, A = (1 + dt alpha) M - dt^2 K over the free vertices,
// with its pattern built ONCE. A spring mesh's pattern never changes: A has a 3x3 block at
// (a, a), (b, b), (a, b) and (b, a) for every spring (a, b) with both ends free, and nothing
// else. So the matrix is allocated once, and every step writes its values through indices
// found once (no triplets, no sorting, no allocation). Same entries as chapter 7's
// P (M - dt^2 K) P^T: a pinned vertex's rows and columns are simply never created.
//
// Two storages of the same matrix, one per solver:
//   UpperCsc        the upper triangle, scalar compressed columns: what Eigen's sparse LDL^T
//                   reads, in a fill-reducing order of the vertices;
//   BlockCsr        3x3 blocks, upper block triangle, block rows: for CG, whose cost is the
//                   product A p (one index per 9 numbers, each block used for both triangles).
#pragma once

#include "wb/sim/springs.h"

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <memory>
#include <vector>

namespace wb::sim {

/// The unknowns of the reduced system: the free vertices, each owning 3 consecutive unknowns
/// 3p, 3p+1, 3p+2 at its slot p. The order of the slots is chosen once (natural, or a fill-
/// reducing ordering for a sparse factorisation).
struct Unknowns {
  std::vector<int> slot_of_vertex;  ///< vertex -> slot p, or -1 for a pinned vertex
  std::vector<int> vertex_of_slot;  ///< slot p -> vertex
  int slots() const { return static_cast<int>(vertex_of_slot.size()); }
  int size() const { return 3 * slots(); }
  /// True when no vertex is pinned and slot p is vertex p: unknowns and coordinates coincide.
  bool identity() const;
};

/// The free vertices in increasing order (chapter 7's P).
Unknowns natural_unknowns(int vertices, const Eigen::VectorXi& pinned);
/// The free vertices in an approximate-minimum-degree order of the vertex graph (Eigen's AMD
/// on the #free x #free graph, each vertex then expanded to its 3 unknowns): the ordering a
/// sparse LDL^T needs for little fill, computed once instead of at every factorisation.
Unknowns amd_unknowns(int vertices, const Eigen::VectorXi& pinned, const SpringSet& springs);

/// Index of a symmetric 3x3 entry (r, c) in the 6-number layout xx xy xz yy yz zz.
constexpr int sym6(int r, int c) {
  return r <= c ? (r == 0 ? c : (r == 1 ? 2 + c : 5)) : (c == 0 ? r : (c == 1 ? 2 + r : 5));
}

/// The inverse of a symmetric 3x3 block d (row-major, 9 numbers) by its adjugate, written as
/// 6 numbers o (xx xy xz yy yz zz).
inline void invert_sym3(const double* d, double* o) {
  const double a = d[0], b = d[1], c = d[2], e = d[4], f = d[5], i = d[8];
  const double A00 = e * i - f * f, A01 = c * f - b * i, A02 = b * f - c * e;
  const double s = 1 / (a * A00 + b * A01 + c * A02);
  o[0] = A00 * s, o[1] = A01 * s, o[2] = A02 * s;
  o[3] = (a * i - c * c) * s, o[4] = (b * c - a * f) * s, o[5] = (a * e - b * b) * s;
}

/// x = O s for a symmetric 3x3 O given as 6 numbers (xx xy xz yy yz zz).
inline void apply_sym3(const double* o, double s0, double s1, double s2, double* x) {
  x[0] = o[0] * s0 + o[1] * s1 + o[2] * s2;
  x[1] = o[1] * s0 + o[3] * s1 + o[4] * s2;
  x[2] = o[2] * s0 + o[4] * s1 + o[5] * s2;
}

/// The upper triangle of A (column-major, scalar) with the indices of its values.
struct UpperCsc {
  Eigen::SparseMatrix<double> A;
  /// Per spring, 9 indices into A.valuePtr(): entry 3r+c of its off-diagonal block holds
  /// -dt^2 H(r, c) (H is symmetric, so the block is the same seen from either end); -1 when
  /// one end is pinned.
  std::vector<int> offdiag;
  /// Per slot p, the 6 indices of its diagonal block's upper entries (xx xy xz yy yz zz).
  std::vector<int> diag;

  UpperCsc() = default;
  UpperCsc(const SpringSet& springs, const Unknowns& u);
};

/// A symmetric matrix of 3x3 blocks stored by block rows, upper block triangle only: the first
/// block of row p is its diagonal block (p, p), then the blocks (p, q), q > p, by q.
struct BlockCsr {
  std::vector<int> row_start;     ///< slots + 1 offsets into col
  std::vector<int> col;           ///< block column of each block
  std::vector<double> val;        ///< 9 numbers per block, row-major
  std::vector<int> spring_block;  ///< per spring, its block (p, q), or -1 when an end is pinned

  BlockCsr() = default;
  BlockCsr(const SpringSet& springs, const Unknowns& u);
  int slots() const { return static_cast<int>(row_start.size()) - 1; }
  /// y = A x; returns x^T A x (the dot product CG needs, in the same pass).
  double multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// The whole matrix, both triangles, as an Eigen sparse matrix (for tests).
  Eigen::SparseMatrix<double> to_sparse() const;
};

class AggregationMultigrid;

/// Preconditioned conjugate gradients on a BlockCsr (symmetric positive definite), with a
/// block-Jacobi preconditioner (each vertex's 3x3 diagonal block inverted), a Jacobi one, or
/// an aggregation multigrid V-cycle (multigrid.h). All vectors are allocated once; with
/// (block-)Jacobi an iteration is three passes over the unknowns (the product with its dot,
/// the update of x and r with the preconditioner and both dots, p).
class PreconditionedCG {
 public:
  enum class Preconditioner { jacobi, block_jacobi, multigrid };
  PreconditionedCG();
  PreconditionedCG(int slots, Preconditioner kind);
  ~PreconditionedCG();
  PreconditionedCG(PreconditionedCG&&) noexcept;
  PreconditionedCG& operator=(PreconditionedCG&&) noexcept;

  /// Inverts the diagonal blocks of A (multigrid: builds the hierarchy at the first call, then
  /// refreshes its levels from A's values).
  void set_preconditioner(const BlockCsr& A);
  /// Builds, once, what depends on A's values at the time but is kept after: the multigrid
  /// hierarchy (its aggregates follow A's coupling strengths). Nothing for the Jacobi kinds;
  /// without this call, set_preconditioner builds it on first use. Never throws for A's values.
  void prepare(const BlockCsr& A);
  /// Solves A x = b from the initial guess in x (warm start) until |b - A x| <= tol |b| (the
  /// recurrence residual). Returns the iterations done, or -1 when CG met a direction p with
  /// p^T A p <= 0 (A is not positive definite), did not converge in max_iterations, or was
  /// given a b that is not finite (then relative_residual() is NaN).
  int solve(const BlockCsr& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double tol,
            int max_iterations);
  double relative_residual() const { return relative_residual_; }

 private:
  Preconditioner kind_ = Preconditioner::block_jacobi;
  std::vector<double> inv_;  // 6 numbers per slot: the inverse of each diagonal block
  Eigen::VectorXd r_, z_, p_, Ap_;
  double relative_residual_ = 0;
  std::unique_ptr<AggregationMultigrid> mg_;
};

}  // namespace wb::sim
