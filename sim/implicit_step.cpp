// The fast kernels' linearly-implicit step (chapters 6-7), as the driver's three stages
// (wb/step_driver.h): assemble, factorise, solve, each timed and forwarded to the scene's
// solver path (solver_paths.h), which owns the system and the solver; gravity, the energy
// safeguard and the step's number in CG's refusal are added here.
#include "fast_kernels.h"
#include "energy_safeguard.h"
#include "solver_paths.h"

#include <chrono>
#include <stdexcept>
#include <string>

namespace wb::sim {

void FastKernels::phase(double& total) {
  if (!setup_.time_phases) return;
  const Clock::time_point now = Clock::now();
  total += std::chrono::duration<double>(now - phase_start_).count();
  phase_start_ = now;
}

// Stage 1: f (springs, anchors, gravity) and the values of A.
void FastKernels::assemble(long step, const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v) {
  steps_ = step - 1;
  if (setup_.time_phases) phase_start_ = Clock::now();
  if (safeguard_) safeguard_->start(q, v);
  f_.setZero();
  path_->assemble(anchors, q, f_);
  if (gravity_term_) f_ += mg3_;  // 0 at the pinned coordinates, which the solve never reads
  phase(times_.assembly);
}

// Stage 2: LDL^T's numeric factorisation (its pivots for the driver's check), or CG's
// preconditioner.
std::optional<StepMatrixPivots> FastKernels::factorise() {
  std::optional<StepMatrixPivots> pivots = path_->factorise();
  phase(times_.factorisation);
  return pivots;
}

// Stage 3: the solve (false: the driver takes the step again), then the energy safeguard.
bool FastKernels::solve(Eigen::VectorXd& q, Eigen::VectorXd& v) {
  try {
    if (!path_->solve(f_, q, v)) return false;
  } catch (const detail::CgFailed& e) {
    throw std::runtime_error("linearly-implicit step " + std::to_string(steps_ + 1) + ": " + e.what());
  }
  times_.iterations += path_->iterations();
  phase(times_.solve);
  if (safeguard_) times_.newton += safeguard_->apply(q, v);
  return true;
}

}  // namespace wb::sim
