// A mass-spring scene (chapters 6-7): a mesh, the vertices pinned in place, gravity, the time
// step, mass-proportional damping, the integrator and the spring Hessian of the implicit step.
// Constructing one checks every parameter. It is the one scene of the workbook: chapter 7's
// driver (the chapters' functions), the fast engine (sim/), the demo, the figures, the
// benchmarks and `./workbook simulate` all take it. Given code.
#pragma once

#include "wb/mesh.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace wb {

/// Throws std::invalid_argument unless every entry of `pinned` is a vertex index in [0, n),
/// none is repeated, and at least one vertex is left free.
void validate_pins(long n, const Eigen::VectorXi& pinned);

/// Which spring Hessian goes into K (chapter 5, eq. 5.6 and 5.10). A Scene's default is the
/// projected one: with the exact one, a compressed spring can make the step's matrix
/// indefinite, and the driver then refuses the step (wb::IndefiniteStep) however small the
/// negative pivot (the article's 15 x 15 cloth at dt = 1/30 meets -1e-5 before step 6).
enum class Hessian {
  exact,      ///< as chapter 5: indefinite when a spring is compressed (l < l0)
  projected,  ///< 1 - l0/l clamped at 0: -K positive semi-definite, M - dt^2 K positive definite
};

/// The time integrators a scene can name, each stepped by the step driver with the scene's dt
/// (chapters 3, 4 and 6): the one list of the workbook's fixed-step integrators. Backward Euler
/// is chapter 3's dense 6n x 6n solve, which only the chapters' kernels (textbook_kernels)
/// take; its sparse linearisation is the linearly-implicit step. The adaptive pairs of sim/
/// (sim/adaptive.h: Dormand-Prince 5(4), Prince-Dormand 8(7)) choose their own steps and are
/// not a scene's integrator.
enum class Integrator { forward_euler, symplectic_euler, heun, rk4, linearly_implicit, backward_euler };
/// "forward Euler", "symplectic Euler", "Heun", "RK4", "linearly-implicit Euler", "backward Euler"
const char* name(Integrator integrator);
/// forward and symplectic Euler, Heun, RK4: stable only below a step bound
bool is_explicit(Integrator integrator);
/// Whether the kernels take the integrator's step whole (StepKernels::whole_step): all but the
/// linearly-implicit step, which the driver takes in three stages.
bool is_whole_step(Integrator integrator);

struct Scene {
  Mesh mesh;                 ///< checked with validate_mesh
  Eigen::VectorXi pinned;    ///< vertex indices held in place (may be empty), checked
  Eigen::Vector3d g;         ///< gravitational acceleration, e.g. (0, 0, -9.81); finite
  double dt;                 ///< time step, > 0
  double damping = 0;        ///< alpha >= 0 of the mass-proportional damping f_d = -alpha M v
  Hessian hessian = Hessian::projected;  ///< the spring Hessian of the implicit step's K
  Integrator integrator = Integrator::linearly_implicit;  ///< how a step is taken

  Scene(Mesh mesh_, Eigen::VectorXi pinned_, const Eigen::Vector3d& g_, double dt_,
        double damping_ = 0, Hessian hessian_ = Hessian::projected);
  /// The same scene, undamped, stepped by `integrator_`.
  Scene(Mesh mesh_, Eigen::VectorXi pinned_, const Eigen::Vector3d& g_, double dt_,
        Integrator integrator_);
};

/// Throws std::invalid_argument naming the first problem of a scene (its fields are public, so
/// a driver checks again what it is given): validate_mesh, validate_pins, g finite, dt > 0,
/// damping >= 0.
void validate_scene(const Scene& scene);

/// `scene`, stepped by `integrator`.
Scene with_integrator(Scene scene, Integrator integrator);

/// The energies of a scene's state: kinetic T = 1/2 v^T M v, the springs' and gravity's.
struct MeshEnergy {
  double T = 0, V_springs = 0, V_gravity = 0;
  double total() const { return T + V_springs + V_gravity; }
};

/// A zero-rest-length spring from vertex i to a point x* fixed in space, of stiffness k: a hand
/// (the demo's mouse) or a hook pulling the mesh. Its force on i is k (x* - x_i), its block of
/// K = df/dq is -k I at (i, i), so an implicit step that takes it into its matrix stays stable
/// at any k dt^2 / m. Not part of a scene's energy (it is an outside force); on a pinned vertex
/// it does nothing.
struct Anchor {
  int vertex = -1;                                     ///< i, in [0, #V)
  Eigen::Vector3d target = Eigen::Vector3d::Zero();    ///< x*, finite
  double k = 0;                                        ///< > 0, N/m
};

/// Throws std::invalid_argument unless every anchor's vertex is in [0, n), its target finite
/// and its stiffness > 0.
void validate_anchors(long n, const std::vector<Anchor>& anchors);

/// f += k (x* - x_i) on each anchored vertex i (eq. 6.4 for a spring whose other end never
/// moves). q and f are 3n-vectors; allocates nothing.
void add_anchor_forces(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                       Eigen::VectorXd& f);
/// K's block (i, i) -= k I for each anchor (eq. 6.5 for the same spring). K is 3n x 3n.
void add_anchor_stiffness(const std::vector<Anchor>& anchors, Eigen::SparseMatrix<double>& K);

/// The vertex indices of the grid_cloth(nx, ny, ...) corners (i, j) = (0, ny-1) and
/// (nx-1, ny-1): the two corners of the edge y = height, where a hanging cloth is pinned.
Eigen::VectorXi top_corners(int nx, int ny);

}  // namespace wb
