// The check of an implicit step's matrix, shared by every driver of the workbook (chapter 7's
// wb::Simulation on the chapters' functions, the fast engine in sim/): what the diagonal D of
// an LDL^T factorisation says about the matrix, and the error a driver throws before it takes
// a step on a matrix that is not positive definite. Given code.
#pragma once

#include "wb/core.h"

#include <Eigen/Core>

#include <string>

namespace wb {

/// What the diagonal D of an LDL^T factorisation says about the matrix (Sylvester's law of
/// inertia: as many negative pivots as negative eigenvalues).
struct StepMatrixPivots {
  /// below this times the largest pivot, the smallest counts as zero (singular)
  static constexpr double kSingularRatio = 1e-13;
  bool factorised = false;   ///< the factorisation finished (false: a zero pivot stopped it)
  double smallest = 0, largest = 0;
  long negative = 0;         ///< the number of negative pivots
  bool positive_definite() const;
  /// "SYSTEM is indefinite: 3 negative pivots ..., the smallest -12.5. ... Cures: ..."
  std::string describe(const std::string& system) const;
};

/// The pivots D of a factorisation that finished (`factorised`), or stopped at a zero pivot.
StepMatrixPivots step_matrix_pivots(const Eigen::Ref<const VectorXd>& D, bool factorised);

/// Thrown by a driver, before the step, when the step's matrix, M - dt^2 K or
/// P (M - dt^2 K) P^T (with (1 + dt alpha) M under damping), is not positive definite: the step
/// it would take gains energy. The message names the step, the smallest pivot of D and the
/// cures (a smaller dt, or the projected spring Hessian).
class IndefiniteStep : public Diverged {
 public:
  IndefiniteStep(long step, double dt, const StepMatrixPivots& pivots, const std::string& system);
  const StepMatrixPivots& pivots() const { return pivots_; }

 private:
  StepMatrixPivots pivots_;
};

}  // namespace wb
