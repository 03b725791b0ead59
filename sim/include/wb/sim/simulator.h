// The workbook's fast mass-spring simulator (library code, not an exercise). It computes the
// same steps as chapters 3-7 and is tested against them (tests/sim/): same states to 1e-10.
//
// "Skip what a scene doesn't need": a Simulator builds, at construction, only the stages its
// scene needs, and each skip can be switched off (Skips) so that the benchmarks measure it:
//   * an explicit integrator never assembles the stiffness K (it needs only forces);
//   * nothing pinned: the unknowns are the coordinates, no gather/scatter (the CG path; the
//     LDL^T path folds the reduction into the fill-reducing permutation, so it costs nothing);
//     pinned vertices of an explicit integrator get inverse mass 0, so there is no reduction;
//   * damping alpha = 0: no -alpha M v term, and Heun/RK4 drop their velocity stages (a force
//     that does not depend on v: the Runge-Kutta-Nystrom form of the same method);
//     gravity g = 0: no gravity term;
//   * the sparsity pattern and the symbolic factorisation (ordering, elimination tree) are
//     built once; each step writes the values through indices found once, and factorises
//     numerically only; no allocation inside the step loop;
//   * a linear scene (every rest length 0: K is constant) factorises M - dt^2 K once;
//   * the solver of the implicit step can be chosen by measurement (Solver::automatic).
//
// Outside forces: anchors (wb/scene.h: zero-rest-length springs from a vertex to a point, e.g.
// the demo's mouse) set between steps with set_anchors(); every integrator adds their forces,
// and the implicit step takes their stiffness into its matrix, so a stiff pull stays stable.
//
// Damping is mass-proportional (f_d = -alpha M v, "air drag"); the implicit step treats it
// implicitly, ((1 + dt alpha) M - dt^2 K) v+ = M v + dt f, which is chapter 6's step (eq. 6.7)
// when alpha = 0.
#pragma once

#include "wb/mesh.h"
#include "wb/scene.h"
#include "wb/sim/sparse_system.h"
#include "wb/sim/springs.h"
#include "wb/step_check.h"
#include "wb/step_driver.h"

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace wb::sim {

/// The scene (wb/scene.h) names the integrator: wb::Integrator, the workbook's one list of the
/// fixed-step integrators (the fast kernels take all but backward Euler; the adaptive pairs of
/// adaptive.h choose their own steps and are not in it).
using wb::Integrator;
using wb::is_explicit;
using wb::name;

/// The linear solver of the implicit step. automatic: the first 9 steps time LDL^T, CG with
/// the scene's preconditioner and CG with the other one (block-Jacobi or multigrid), 3 steps
/// each, on the scene itself, and keep the fastest (LDL^T if CG meets an indefinite matrix).
enum class Solver { ldlt, cg, automatic };
const char* name(Solver solver);

/// Every skip, on by default. Switching one off runs the stage it skips (for the skip table).
struct Skips {
  bool stiffness = true;        ///< explicit integrators do not assemble K
  bool reduction = true;        ///< nothing pinned: no gather/scatter of the unknowns (CG)
  bool zero_damping = true;     ///< alpha = 0: no damping term, no velocity stages in Heun/RK4
  bool zero_gravity = true;     ///< g = 0: no gravity term
  bool pattern = true;          ///< pattern + symbolic analysis once (off: triplets, every step)
  bool constant_matrix = true;  ///< linear scene: factorise once (off: every step)
  static Skips none() { return {false, false, false, false, false, false}; }
};

/// A scene (wb/scene.h: mesh, pins, gravity, damping, dt, integrator, Hessian: the one scene
/// type of the workbook) and how the fast engine runs it: the solver and its settings, the
/// skips, the energy safeguard. The scene's fields are the Scene's; the engine adds only its
/// own (divergence is the driver's rule: StepDriver::set_divergence).
struct Setup : Scene {
  Solver solver = Solver::ldlt;
  double cg_tolerance = 1e-8;  ///< relative residual |b - A x| <= tol |b|
  int cg_max_iterations = 20000;
  /// CG's preconditioner: block-Jacobi, Jacobi, or aggregation multigrid (multigrid.h: its
  /// iterations hardly grow with the mesh, which makes it the fastest on large cloths).
  PreconditionedCG::Preconditioner preconditioner = PreconditionedCG::Preconditioner::block_jacobi;
  Skips skips;
  /// The linearly-implicit step is the first Newton iteration of backward Euler (from
  /// q+ = q). With max_newton_iterations > 1 (LDLT only), a step that raised the total energy
  /// is continued by further Newton iterations, each with a backtracking line search on
  /// backward Euler's incremental potential, until the energy is no higher than before the
  /// step (or the iterations run out): an energy safeguard for stiff springs, whose
  /// linearisation stretches them when they rotate. 1 (the default) is chapter 6's step.
  int max_newton_iterations = 1;
  bool time_phases = false;    ///< accumulate PhaseTimes (costs two clock reads per phase)

  using Scene::Scene;
  /// A scene run with the engine's defaults.
  Setup(const Scene& scene) : Scene(scene) {}  // NOLINT: a Scene is a Setup with defaults
};


/// Seconds spent per phase, summed over steps (when Setup::time_phases).
struct PhaseTimes {
  double assembly = 0;       ///< forces and matrix values (and, without the pattern skip, the pattern)
  double factorisation = 0;  ///< LDL^T numeric factorisation (CG: the block-Jacobi inverses)
  double solve = 0;          ///< triangular solves, or the CG iterations
  long steps = 0;
  long iterations = 0;       ///< CG iterations, summed
  long newton = 0;           ///< extra Newton iterations of the energy safeguard, summed
};

class FastKernels;  // sim/fast_kernels.h (private)

/// The fast kernels on `setup` (validated: std::invalid_argument), for a driver of one's own:
/// wb::StepDriver driver(fast_kernels(setup)); driver.step(q, v). Simulator is that driver
/// holding the state.
std::unique_ptr<StepKernels> fast_kernels(Setup setup);

/// A scene on the fast kernels: the workbook's step driver (wb/step_driver.h, the one chapter
/// 7's wb::Simulation is on the chapters' functions), holding the state.
class Simulator : public StepDriver {
 public:
  /// Starts at rest (the mesh's X, v = 0). Throws std::invalid_argument for a scene
  /// validate_scene refuses and for settings out of range.
  explicit Simulator(Setup setup);
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  /// One step. Throws wb::Diverged(method, step, dt, stable_dt_bound()) by the driver's
  /// divergence rule (the state no longer finite, or the kinetic energy above
  /// kinetic_limit(), measured from the state set last), and
  /// wb::IndefiniteStep (before the step, the state unchanged) when the LDLT solver's step
  /// matrix is not positive definite (the exact Hessian on compressed springs).
  void step();
  void run(long steps);

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }
  /// Sets the state (3n each); the velocities of pinned vertices are set to 0. The stable step
  /// bound linearises the scene there, and the driver's kinetic limit is measured from it.
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  MeshEnergy energy() const;

  // set_anchors (the driver's): each anchor adds k (x* - x_i) to f and, in the implicit step,
  // -k I to K at (i, i), i.e. dt^2 k I to the diagonal block of vertex i in
  // (1 + dt alpha) M - dt^2 K. An anchor on a pinned vertex does nothing. Not in energy() (an
  // outside force). Refused with the energy safeguard (max_newton_iterations > 1), whose line
  // search knows only the scene's own energy.
  //
  // stable_dt_bound (the driver's): the scene linearised at the start state, omega_max by
  // Lanczos on M^-1 K (at most 120 iterations), with damping the bound of the top mode.

  /// Which stages this scene built and which it skips, one per line.
  std::string stages() const;
  const Setup& scene() const;
  const PhaseTimes& times() const;
  void reset_times();
  Solver solver_in_use() const;
  /// "LDLT", "CG, block-Jacobi", "CG, multigrid", "CG, Jacobi" (what the steps now use).
  std::string solver_description() const;
  /// Relative residual |b - A x| / |b| of the last implicit solve.
  double last_residual() const;
  int vertices() const { return static_cast<int>(q_.size() / 3); }

 private:
  FastKernels* fast_;  // the driver's kernels (owned by it)
  Eigen::VectorXd q_, v_;
};

/// A scene's masses and gravity per coordinate (3n each, q's order), as every integrator of the
/// scene uses them: m (mass), w (inverse mass, 0 at a pinned vertex: an infinite mass, so it
/// never moves) and g (gravity, 0 at a pinned vertex). Validates the scene (std::invalid_argument).
struct CoordinateMasses {
  Eigen::VectorXd m, w, g;
  explicit CoordinateMasses(const Setup& setup);
};

/// Energies of a state of a scene: T = 1/2 v^T M v, springs, gravity -sum m_i g.x_i.
MeshEnergy energy(const Scene& scene, const SpringSet& springs, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& v);

}  // namespace wb::sim
