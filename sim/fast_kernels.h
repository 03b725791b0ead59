// Private to sim/: the fast kernels of the workbook's step driver (wb/step_driver.h), the stages
// wb::sim::Simulator's scene needs and no more (simulator.h lists the skips). The driver owns
// the state, the anchors, the step count, the check of the step's matrix and divergence; these
// kernels own the engine's layouts and scratch. Their stages are spread by concern:
// simulator.cpp (construction, descriptions), explicit_step.cpp and rk4_nystrom.cpp,
// implicit_step.cpp (assemble, factorise, solve; the solver trial and CG's fall-back),
// newton_safeguard.cpp, spectrum.cpp (Lanczos).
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

class FastKernels final : public StepKernels {
 public:
  /// Validates the setup (std::invalid_argument) and builds the stages its scene needs.
  explicit FastKernels(Setup setup);
  ~FastKernels() override;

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
  Solver solver_in_use() const { return solver_; }
  PhaseTimes& times() { return times_; }
  int vertices() const { return static_cast<int>(setup_.mesh.vertices()); }

 private:
  struct Implicit;
  using Clock = std::chrono::steady_clock;

  Setup setup_;
  SpringSet springs_;  // the mesh's springs as arrays, the kernels' layout
  Eigen::VectorXd m3_, w3_, g3_, mg3_;  // per dof: mass, inverse mass (0 at pinned), g and m g (0 at pinned)
  Eigen::VectorXd a1_, a2_, a3_, a4_, qt_, vt_, f_;
  bool gravity_term_ = true, damping_term_ = true, linear_ = false;
  Solver solver_ = Solver::ldlt;
  std::unique_ptr<Implicit> imp_;
  PhaseTimes times_;
  // the implicit step being taken: its number - 1, its solver's choices
  long steps_ = 0;
  bool constant_ = false;     // this step reuses the linear scene's factorised A
  Clock::time_point phase_start_{};
  double energy_before_ = 0;  // the energy safeguard's: the total energy before the step
  Eigen::VectorXd q_old_, v_old_, du_, xt_;  // the energy safeguard's vectors

  void phase(double& total);   // adds the time since the last phase to total (time_phases)
  void accel(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
             Eigen::VectorXd& a);
  void rk4_nystrom_step(Eigen::VectorXd& q, Eigen::VectorXd& v);  // RK4 without velocity stages, fused
  void choose_solver(const Eigen::VectorXd& q);  // Solver::automatic's trial, before a step
  void follow_trial();  // solver_ = the trial's candidate
  bool solve_cg(Eigen::VectorXd& q, Eigen::VectorXd& v);
  void finish_step(Eigen::VectorXd& q, Eigen::VectorXd& v);  // the safeguard, the trial's time
  void newton_safeguard(Eigen::VectorXd& q, Eigen::VectorXd& v);
};

}  // namespace wb::sim
