// Private to sim/: Solver::automatic's choice as a policy. The candidates (LDL^T, CG with the
// scene's preconditioner, CG with the other one) are tried in turn on the scene's own first
// steps, kStepsEach steps each, every step timed; the one whose fastest step was the fastest is
// kept. A CG that fails (an indefinite matrix) ends the trial with LDL^T, at any step.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>

namespace wb::sim::detail {

class SolverTrial {
 public:
  /// The candidates, in the order they are tried.
  enum class Candidate { ldlt, cg, cg_other };
  static constexpr int kStepsEach = 3;

  /// A trial of the candidates (Solver::automatic), or none: then candidate() is ldlt.
  explicit SolverTrial(bool tries = false) : step_(tries ? 0 : kSteps) {}

  bool running() const { return step_ < kSteps; }
  bool at_first_step() const { return step_ == 0; }
  /// The candidate this step tries while the trial runs; the one kept after it.
  Candidate candidate() const { return running() ? static_cast<Candidate>(step_ / kStepsEach) : kept_; }

  /// Before a trial step: its clock starts.
  void start_step() { start_ = Clock::now(); }
  /// After a trial step: its time counts for its candidate; after the last, the fastest is kept.
  void finish_step() {
    double& best = best_[static_cast<std::size_t>(step_ / kStepsEach)];
    best = std::min(best, std::chrono::duration<double>(Clock::now() - start_).count());
    if (++step_ == kSteps)
      kept_ = static_cast<Candidate>(std::min_element(best_.begin(), best_.end()) - best_.begin());
  }
  /// CG failed: LDL^T is kept from now on, and the trial (if it ran) is over.
  void cg_failed() { kept_ = Candidate::ldlt, step_ = kSteps; }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr int kSteps = 3 * kStepsEach;
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  int step_;
  std::array<double, 3> best_ = {kNever, kNever, kNever};
  Candidate kept_ = Candidate::ldlt;
  Clock::time_point start_{};
};

}  // namespace wb::sim::detail
