// The one step driver of the workbook (docs/ARCHITECTURE.md, "The step driver and its two
// kernel sets"). What a step of a scene (wb/scene.h) means is decided here, once: the anchors
// it includes, the step count, the check of the implicit step's matrix before the step
// (wb/step_check.h), the test for divergence after it, and the stable step bound a diverged
// run names. How each stage is computed is a StepKernels object chosen at construction:
//   * the chapters' functions (chapter 7's wb::Simulation: the reference's, or the student's
//     in the student's build): chapter 6's assembly, chapter 7's reduction, chapters 3 and 4's
//     explicit steps;
//   * sim/'s fast kernels (wb::sim::Simulator): patterns built once, LDL^T or multigrid CG,
//     fused SIMD passes; tests/sim proves both give the same states to 1e-10.
// Given code, not an exercise.
#pragma once

#include "wb/core.h"
#include "wb/scene.h"
#include "wb/step_check.h"

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wb {

/// The stages of one step of a scene. The linearly-implicit step (eq. 6.7, 7.4, 7.5) is three:
///   assemble   f and K at (q, v), the anchors included, into the step's system
///              P ((1 + dt alpha) M - dt^2 K) P^T v^+ = P (M v + dt f);
///   factorise  its matrix, and say what the factorisation showed (the driver refuses a matrix
///              that is not positive definite before the step is taken);
///   solve      v^+, then q^+ = q + dt P^T v^+ (pinned coordinates unchanged).
/// An explicit integrator's step (eq. 3.4, 3.11, 4.2, 4.3), and chapter 3's dense backward
/// Euler (eq. 3.8), is one stage.
class StepKernels {
 public:
  virtual ~StepKernels() = default;

  /// The scene the kernels were built for (validated by their constructor).
  virtual const Scene& scene() const = 0;

  /// One whole step of the scene's integrator when it is not the linearly-implicit one
  /// (is_whole_step: the explicit ones, backward Euler): (q, v) -> (q+, v+), in place. Kernels
  /// that do not have the scene's integrator refuse the scene at construction.
  virtual void whole_step(const std::vector<Anchor>& anchors, VectorXd& q, VectorXd& v) = 0;

  /// The implicit step, stage 1: f and K at (q, v) with the anchors, into the step's system.
  /// `step` is the number of the step being taken (1 for the first), for the kernels' own
  /// messages and choices (the fast kernels' solver trial).
  virtual void assemble(long step, const std::vector<Anchor>& anchors, const VectorXd& q,
                        const VectorXd& v) = 0;
  /// Stage 2: factorise the system's matrix. The pivots D of its LDL^T factorisation, or
  /// nothing when the matrix is positive definite by construction (the projected Hessian, no
  /// compressed spring) or the solver cannot tell (CG, which fails on its own instead).
  virtual std::optional<StepMatrixPivots> factorise() = 0;
  /// Stage 3: solve the system and move (q, v) to (q+, v+), in place. Returns false, (q, v)
  /// unchanged, when the kernels switched solvers and the step must be assembled again.
  virtual bool solve(VectorXd& q, VectorXd& v) = 0;

  /// omega_max of the scene linearised at q: the square root of the largest eigenvalue of
  /// W^1/2 (-K) W^1/2 (W = M^-1, 0 at the pinned coordinates); 0 when it is not known.
  virtual double max_frequency(const VectorXd& q) const = 0;

  /// The energies of the state (kinetic, the springs', gravity's), by the kernels' own functions.
  virtual MeshEnergy energy(const VectorXd& q, const VectorXd& v) const = 0;
  /// What computes the stages, for a reader: "the chapters' functions", "fast engine (sim/, LDLT)".
  virtual std::string description() const = 0;

  /// Throws std::invalid_argument when the kernels cannot include these anchors (they are
  /// validated already).
  virtual void accept_anchors(const std::vector<Anchor>& anchors) const { (void)anchors; }
};

/// A scene stepped by its kernels.
class StepDriver {
 public:
  /// `kernels` built for the scene (not null).
  explicit StepDriver(std::unique_ptr<StepKernels> kernels);

  /// One step of the scene's integrator, (q, v) in place (3n-vectors). Throws
  ///   std::invalid_argument  for a state of the wrong size;
  ///   wb::IndefiniteStep     before the step, (q, v) unchanged, when the implicit step's matrix
  ///                          is not positive definite (its LDL^T factorisation says so);
  ///   wb::Diverged           after it, by the divergence rule (wb/core.h: DivergenceRule): the
  ///                          new state not finite (or of the wrong size), or its kinetic
  ///                          energy above kinetic_limit(); with the step and stable_dt_bound().
  /// The first step measures the kinetic limit from (q, v) unless set_start was called.
  void step(VectorXd& q, VectorXd& v);

  /// The anchors (wb/scene.h) the next steps include, replacing the previous ones ({} removes
  /// them). Throws std::invalid_argument for an anchor out of range or one the kernels refuse.
  void set_anchors(const std::vector<Anchor>& anchors);
  const std::vector<Anchor>& anchors() const { return anchors_; }

  /// Throws std::invalid_argument unless (q, v) is a state of the scene to start from: 3n each,
  /// finite.
  void validate_state(const VectorXd& q, const VectorXd& v) const;
  /// Sets v's pinned coordinates to 0 (a pinned vertex never moves).
  void zero_pinned_velocities(VectorXd& v) const;

  /// The divergence rule (its growth DivergenceRule::kDefaultGrowth until set). Throws
  /// std::invalid_argument unless rule.growth is > 0 and finite.
  void set_divergence(const DivergenceRule& rule);
  /// The state the run starts from (validate_state): the kinetic limit is
  /// rule.growth * max(|E_0|, 1 J) with E_0 its total energy (its kinetic energy while the
  /// kernels' energy is not implemented, a student's chapter 5 unwritten).
  void set_start(const VectorXd& q, const VectorXd& v);
  /// T_max of the divergence rule; infinity before the start is known.
  double kinetic_limit() const { return T_max_; }

  /// Where the stable step bound linearises the scene (the rest state until set).
  void set_linearisation(const VectorXd& q);
  /// omega_max of the scene linearised there (the kernels' estimate, computed once).
  double max_frequency() const;
  /// The largest stable dt of the scene's explicit integrator on the mode omega_max with the
  /// scene's damping (wb/mode_stability.h): 2 / omega for symplectic Euler and 2 sqrt 2 / omega
  /// for RK4 undamped, 0 for forward Euler and Heun undamped (they gain energy at every dt);
  /// infinity for the implicit steps (linearly-implicit, backward Euler) and for a scene
  /// without stiffness.
  double stable_dt_bound() const;

  /// The energies of (q, v) (the kernels' energy stage).
  MeshEnergy energy(const VectorXd& q, const VectorXd& v) const { return kernels_->energy(q, v); }
  /// Which kernels compute the stages (StepKernels::description).
  std::string kernels_description() const { return kernels_->description(); }

  long steps_taken() const { return steps_; }
  const Scene& scene() const { return kernels_->scene(); }

 protected:
  StepKernels& kernels() { return *kernels_; }
  const StepKernels& kernels() const { return *kernels_; }

 private:
  void implicit_step(VectorXd& q, VectorXd& v);
  void check_state(const VectorXd& q, const VectorXd& v);
  double kinetic_energy(const VectorXd& v) const { return 0.5 * m3_.dot(v.cwiseAbs2()); }

  std::unique_ptr<StepKernels> kernels_;
  VectorXd m3_;  ///< the mass of each coordinate, for the kinetic energy
  std::vector<Anchor> anchors_;
  long steps_ = 0;
  DivergenceRule divergence_;
  std::optional<double> E_0_;  ///< the start state's energy: set_start's, or the first step's
  double T_max_ = std::numeric_limits<double>::infinity();  ///< divergence_.kinetic_limit(E_0)
  VectorXd q_linearised_;
  mutable double omega_ = -1;  ///< max_frequency(), once computed
};

}  // namespace wb
