// Private to sim/: the fast kernels of the workbook's step driver (wb/step_driver.h), the stages
// wb::sim::Simulator's scene needs and no more (simulator.h lists the skips). The driver owns
// the state, the anchors, the step count, the check of the step's matrix and divergence; these
// kernels own the engine's layouts and scratch. Their stages are spread by concern:
// simulator.cpp (construction, descriptions), explicit_step.cpp and rk4_nystrom.cpp,
// implicit_step.cpp (assemble, factorise, solve: timed and forwarded to the scene's solver
// path, solver_paths.h), newton_safeguard.cpp (energy_safeguard.h), spectrum.cpp (Lanczos).
#pragma once

#include "wb/sim/simulator.h"
#include "wb/step_driver.h"

#include <Eigen/Core>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wb::sim {
namespace detail {
class SolverPath;       // solver_paths.h
class EnergySafeguard;  // energy_safeguard.h
struct CgSystem;        // implicit_systems.h
}  // namespace detail

class FastKernels final : public StepKernels {
 public:
  /// Validates the setup (std::invalid_argument) and builds the stages its scene needs.
  explicit FastKernels(Setup setup);
  ~FastKernels() override;
  // never copied or moved: the solver path refers to the scene and arrays held here
  FastKernels(const FastKernels&) = delete;
  FastKernels& operator=(const FastKernels&) = delete;

  const Scene& scene() const override { return setup_; }
  const Setup& setup() const { return setup_; }

  void whole_step(const std::vector<Anchor>& anchors, Eigen::VectorXd& q,
                  Eigen::VectorXd& v) override;
  void assemble(long step, const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                const Eigen::VectorXd& v) override;
  std::optional<StepMatrixPivots> factorise() override;
  bool solve(Eigen::VectorXd& q, Eigen::VectorXd& v) override;
  double max_frequency(const Eigen::VectorXd& q) const override;
  void accept_anchors(const std::vector<Anchor>& anchors) const override;

  MeshEnergy energy(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const override;
  std::string description() const override;  ///< "fast engine (sim/, CG, multigrid)": the solver in use
  std::string stages() const;
  std::string solver_description() const;
  double last_residual() const;
  Solver solver_in_use() const;
  PhaseTimes& times() { return times_; }
  int vertices() const { return static_cast<int>(setup_.mesh.vertices()); }

 private:
  using Clock = std::chrono::steady_clock;

  Setup setup_;
  SpringSet springs_;  // the mesh's springs as arrays, the kernels' layout
  Eigen::VectorXd m3_, w3_, g3_, mg3_;  // per dof: mass, inverse mass (0 at pinned), g and m g (0 at pinned)
  Eigen::VectorXd a1_, a2_, a3_, a4_, qt_, vt_, f_;
  bool gravity_term_ = true, damping_term_ = true, linear_ = false;
  std::unique_ptr<detail::SolverPath> path_;             // the implicit step's solver
  std::unique_ptr<detail::EnergySafeguard> safeguard_;   // max_newton_iterations > 1
  std::unique_ptr<detail::CgSystem> stiffness_;          // explicit runs, Skips::stiffness off
  PhaseTimes times_;
  long steps_ = 0;  // the implicit step being taken: its number - 1
  Clock::time_point phase_start_{};

  void phase(double& total);   // adds the time since the last phase to total (time_phases)
  void accel(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
             Eigen::VectorXd& a);
  void rk4_nystrom_step(Eigen::VectorXd& q, Eigen::VectorXd& v);  // RK4 without velocity stages, fused
};

}  // namespace wb::sim
