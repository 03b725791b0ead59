// The given simulation of a mass-spring scene (wb/scene.h), built from the exercises of
// chapters 3-7: the workbook's one step driver (wb/step_driver.h) with the chapters' functions
// as its kernels. With the scene's linearly-implicit integrator, each step assembles the
// spring force plus gravity (and the scene's damping) and the stiffness (with chapter 5's
// exact or projected spring Hessian, as the scene says) with the anchors (outside springs to
// points, e.g. a mouse) set between steps; the driver checks that the step's matrix is
// positive definite (wb/step_check.h); then the linearly-implicit step is taken, reduced to the
// free coordinates when something is pinned (the plain chapter 6 step when nothing is). With
// another integrator (forward, symplectic or backward Euler, Heun, RK4) it is chapter 3's or
// 4's step on the scene as a wb::Dynamics (mesh_dynamics). Given code, not an exercise.
#pragma once

#include "assembly.h"
#include "integrator.h"
#include "pins.h"
#include "wb/scene.h"
#include "wb/step_check.h"
#include "wb/step_driver.h"

#include <memory>
#include <vector>

namespace wb {

/// Gravity's force on every vertex, the 3n-vector (m_0 g, ..., m_{n-1} g) = -dV_g/dq.
VectorXd gravity_forces(const VectorXd& q, const VectorXd& m, const Vector3d& g);

/// The scene's springs (eq. 6.4) and gravity at q: the 3n-vector of forces, without the
/// damping and the anchors (chapter 6's assemble_forces plus gravity_forces).
VectorXd scene_forces(const Scene& scene, const VectorXd& q);

/// The springs' stiffness K = df/dq at q (eq. 6.5) with the scene's Hessian: chapter 6's
/// assemble_stiffness, or assemble_projected_stiffness when scene.hessian is projected.
Eigen::SparseMatrix<double> scene_stiffness(const Scene& scene, const VectorXd& q);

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

/// The chapters' functions as the kernels of the workbook's one step driver (wb/step_driver.h):
/// assemble is chapter 5's and 6's forces and stiffness (with the scene's Hessian, gravity, the
/// damping and the anchors), factorise the check of the step's matrix (an LDL^T, its pattern
/// analysed once, when the exact Hessian meets a compressed spring: else the matrix is positive
/// definite by construction), solve chapter 7's reduced_step (chapter 6's
/// linearly_implicit_step when nothing is pinned) on M_step = (1 + dt alpha) M; another
/// integrator's step (an explicit one, or chapter 3's dense backward Euler) is chapter 3's or
/// 4's on mesh_dynamics(scene, anchors). Validates the scene.
std::unique_ptr<StepKernels> textbook_kernels(const Scene& scene);

/// A scene's simulation on the chapters' functions: the workbook's step driver
/// (wb/step_driver.h: the anchors, the check of the step's matrix, divergence, the stable
/// bound) with textbook_kernels(scene). The fast engine (sim/) is the same driver with other
/// kernels.
class Simulation : public StepDriver {
 public:
  explicit Simulation(const Scene& scene);

  /// One step from s (see StepDriver::step for what it throws).
  MeshState step(const MeshState& s);
  using StepDriver::step;

  /// `steps` steps from `start`: the states at steps 0, every, 2 every, ... (start included).
  std::vector<MeshState> run(const MeshState& start, int steps, int every = 1);

  /// The free-coordinate part of the total force at q, P f: zero at a static equilibrium.
  VectorXd free_force(const VectorXd& q) const;
};

}  // namespace wb
