// An aggregation multigrid preconditioner for CG on M - dt^2 K (BlockCsr, 3x3 blocks).
//
// Why: with a (block-)Jacobi preconditioner CG needs iterations in proportion to the cloth's
// resolution N (k dt^2 / m grows like N^2, so sqrt(condition) like N), which makes a step cost
// ~ n^1.5. A multigrid V-cycle removes the smooth error that Jacobi leaves behind.
//
// How, keeping "the pattern once": the hierarchy is built once, at the first step, from the
// matrix's pattern and values (aggregates of up to 4 vertices by two pairwise matchings of the
// strongest couplings, level after level, down to a few dozen vertices). Each step then only
//   * sums every level's 3x3 blocks into the next level's (the Galerkin product P^T A P of the
//     piecewise-constant prolongation P) through block-to-block maps found once,
//   * inverts every level's diagonal blocks (for the block Gauss-Seidel smoother),
//   * factorises the coarsest level densely (a few hundred unknowns at most).
// The cycle: forward block Gauss-Seidel from zero, restriction of the residual (sums over
// aggregates), the coarse correction (the coarser levels W-cycled), backward block
// Gauss-Seidel: a symmetric positive definite preconditioner, as CG needs. No allocation
// after the first step.
#pragma once

#include "wb/sim/sparse_system.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

namespace wb::sim {

class AggregationMultigrid {
 public:
  /// Builds the hierarchy below A (its pattern, and its values as strengths of coupling).
  void setup(const BlockCsr& A, int coarsest_slots = 40);
  bool ready() const { return !levels_.empty(); }
  /// Refreshes every level from A's current values (same pattern as at setup).
  void update(const BlockCsr& A);
  /// z = B r, one cycle (a W-cycle below the finest level).
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z);
  /// Number of levels, the finest included; slots of level l.
  int levels() const { return static_cast<int>(levels_.size()); }
  int slots(int level) const;

 private:
  struct Level {
    const BlockCsr* A = nullptr;  // level 0: the caller's matrix; others: `own`
    BlockCsr own;
    std::vector<int> agg;         // slot -> slot of the next level (empty on the coarsest)
    std::vector<int> target;      // per block: the next level's block it adds into
    std::vector<char> mode;       // 0: add B, 1: add B^T, 2: add B + B^T
    std::vector<double> dinv;     // 6 per slot: the inverse of the diagonal block
    Eigen::VectorXd x, b, acc;    // the cycle's vectors at this level
    Eigen::VectorXd tmp, keep;    // the second visit of a W-cycle
  };
  std::vector<Level> levels_;
  Eigen::MatrixXd dense_;               // the coarsest matrix
  Eigen::LLT<Eigen::MatrixXd> coarse_;  // and its Cholesky factor

  void cycle(int l);
  void galerkin(std::size_t l);
};

}  // namespace wb::sim
