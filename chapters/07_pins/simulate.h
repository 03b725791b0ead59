// The given driver of a mass-spring scene (wb/scene.h), built from the exercises of chapters
// 3-7. With the scene's linearly-implicit integrator, each step assembles the spring force
// plus gravity (and the scene's damping) and the stiffness (with chapter 5's exact or projected
// spring Hessian, as the scene says) with the anchors (outside springs to points, e.g. a mouse)
// set between steps, checks that the step's matrix is positive definite (wb/step_check.h),
// then takes the linearly-implicit step, reduced to the free coordinates when something is
// pinned (and the plain chapter 6 step when nothing is). With an explicit integrator (forward
// or symplectic Euler, Heun, RK4) it takes chapter 3's or 4's step on the scene as a
// wb::Dynamics (mesh_dynamics). Given code, not an exercise.
#pragma once

#include "assembly.h"
#include "integrator.h"
#include "pins.h"
#include "wb/scene.h"
#include "wb/step_check.h"

#include <Eigen/SparseCholesky>

#include <memory>
#include <vector>

namespace wb {

/// Gravity's force on every vertex, the 3n-vector (m_0 g, ..., m_{n-1} g) = -dV_g/dq.
VectorXd gravity_forces(const VectorXd& q, const VectorXd& m, const Vector3d& g);

/// The energies of a scene's state (wb/scene.h): kinetic, springs, gravity (chapter 5's functions).
MeshEnergy mesh_energy(const Scene& scene, const MeshState& s);

/// The potential energy of the springs and gravity at q (chapter 5's functions).
double mesh_potential_energy(const Scene& scene, const VectorXd& q);

/// The scene as chapter 3's equations of motion M qddot = f(q, v) (wb::Dynamics), so that the
/// steps of chapters 3 and 4 run on a mesh through wb::integrate (with dt = scene.dt, or any):
/// m one mass per coordinate; f the springs (eq. 6.4), gravity and the damping -alpha M v;
/// K = df/dq (dense, with the scene's Hessian: backward Euler's); V the potential energy.
/// Pinned coordinates get no force and no stiffness: started at rest, they never move.
/// `anchors` (validated) add their k (x* - x_i) to f and -k I to K.
Dynamics mesh_dynamics(const Scene& scene, const std::vector<Anchor>& anchors = {});

/// The scene at rest: q = flatten(mesh.X), v = 0.
MeshState rest_state(const Scene& scene);

/// A scene's simulation with the scene's integrator. The linearly-implicit step: M,
/// (1 + dt alpha) M and P are made once (b is q's pinned part: the step keeps it, pinned
/// velocities being 0); every step assembles f and K. An explicit integrator: the scene as a
/// wb::Dynamics, made once (again when the anchors change), and chapter 3's or 4's step.
class Simulation {
 public:
  explicit Simulation(const Scene& scene);

  /// One step from s. Throws wb::IndefiniteStep, before taking it, when the implicit step's
  /// matrix is not positive definite (checked with the exact Hessian when a spring is
  /// compressed: else, and always with the projected Hessian, it is positive definite by
  /// construction), and wb::Diverged (with stable_dt_bound()) when the new state is not finite.
  MeshState step(const MeshState& s);
  /// The largest stable dt of the scene's explicit integrator on the undamped scene linearised
  /// at rest, from omega_max of chapter 6's K (power iteration): 2 / omega_max for symplectic
  /// Euler, 2 sqrt 2 / omega_max for RK4, 0 for forward Euler and Heun (they gain energy at every
  /// dt); infinity for the implicit step, and when the scene is damped (no bound is known).
  /// The anchors (wb/scene.h) the next steps include, replacing the previous ones ({} removes
  /// them): each adds k (x* - x_i) to f and -k I to K at (i, i) (eq. 6.4, 6.5 for a spring
  /// whose other end never moves). Throws std::invalid_argument for an anchor out of range.
  void set_anchors(const std::vector<Anchor>& anchors);

  /// `steps` steps from `start`: the states at steps 0, every, 2 every, ... (start included).
  std::vector<MeshState> run(const MeshState& start, int steps, int every = 1);

  /// The free-coordinate part of the total force at q, P f: zero at a static equilibrium.
  VectorXd free_force(const VectorXd& q) const;

  double stable_dt_bound() const;

  const Scene& scene() const { return scene_; }

 private:
  Eigen::SparseMatrix<double> stiffness(const VectorXd& q) const;
  bool any_spring_compressed(const VectorXd& q) const;
  void check_step_matrix(const VectorXd& q, const Eigen::SparseMatrix<double>& K, long step);
  MeshState explicit_step(const MeshState& s);

  Scene scene_;
  Eigen::SparseMatrix<double> M_, M_step_, P_;  ///< M, (1 + dt alpha) M, P
  /// the check's factorisation, its pattern analysed once (shared by copies: scratch only)
  std::shared_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> ldlt_;
  Eigen::Index analysed_nonzeros_ = -1;
  long steps_taken_ = 0;
  std::vector<Anchor> anchors_;
  // an explicit integrator's: the scene as equations of motion, the method, its scratch
  std::shared_ptr<const Dynamics> dynamics_;
  Method method_;
  std::shared_ptr<Workspace> workspace_;  ///< scratch only (shared by copies, as ldlt_)
};

}  // namespace wb
