// Chapter 3 contract, part 1 (given code, nothing here is an exercise): the state of a
// mechanical system with n degrees of freedom, its equations of motion M qddot = f(q, v), the
// scratch space a time step works in, and the driver that runs a step N times.
// The integrators of chapters 3 and 4 and the mesh simulations of chapters 5-7 share these
// types: a 1D spring has n = 1, a mesh of N vertices in 3D has n = 3N.
// Equation numbers refer to chapters/03_euler/README.md.
//
// Design choices (read this before writing a step or a force):
//  * A step is an ordinary function `void step(const Dynamics&, double dt, State& y,
//    Workspace& w)` that advances y in place. Exercises are compiled from .cpp files (a student
//    edits one file, the grader swaps files), so a step cannot be a template over the force
//    type; the force is type-erased instead, in a std::function stored ONCE in the Dynamics.
//    Calling it costs one indirect call (about a nanosecond), nothing beside a force worth
//    simulating. (Passing a lambda to a `const std::function&` parameter instead would build
//    a std::function on every call.)
//  * No allocation per step needed (advice for speed, which the tests do not check): a step
//    can write into y and into the Workspace's vectors, which the driver sizes once per run;
//    Eigen assigns an expression to a vector of the same size in place. A Force writes into
//    the vector it is given (already of size n). Only backward Euler (chapter 3, a dense
//    2n x 2n solve) has to allocate; chapter 6 does the implicit step sparsely.
//  * M is diagonal (lumped masses, as in every mass-spring system of the workbook): Dynamics
//    holds its diagonal m, one mass per degree of freedom, so M^-1 f is an element-wise division.
#pragma once

#include "wb/core.h"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace wb {

/// The state of a system with n degrees of freedom: generalised coordinates q and velocities
/// v = qdot, two n-vectors. (Chapter 2 stacks them as y = (v, q); here they are kept apart.)
struct State {
  VectorXd q;  ///< n generalised coordinates
  VectorXd v;  ///< n generalised velocities

  State() = default;
  /// The state of n degrees of freedom at rest at q = 0.
  explicit State(Eigen::Index n);
  /// Checks that q and v have the same size.
  State(VectorXd q_, VectorXd v_);

  Eigen::Index size() const { return q.size(); }
};

/// A generalised force f(q, v): writes n entries into f, which the caller has already sized n.
/// It must not resize f; written without temporaries (f = -k * q), it allocates nothing.
using Force = std::function<void(const VectorXd& q, const VectorXd& v, VectorXd& f)>;
/// The stiffness K = df/dq at q: writes the n x n matrix into K (already sized n x n). Note the
/// article's sign: K is minus the Hessian of the potential (for a 1D spring, K = -k).
using Stiffness = std::function<void(const VectorXd& q, MatrixXd& K)>;
/// A potential energy V(q).
using Potential = std::function<double(const VectorXd& q)>;

/// The equations of motion M qddot = f(q, v) with M = diag(m)                       (eq. 3.1)
struct Dynamics {
  VectorXd m;   ///< the diagonal of M: one mass per degree of freedom, n entries > 0
  Force f;      ///< the generalised force f(q, v)
  Stiffness K;  ///< K = df/dq; optional, only backward Euler needs it
  Potential V;  ///< optional: the potential of f, for energies (T + V)

  /// Checks that every mass is finite and > 0 and that f is given. Without K, calling K
  /// throws std::invalid_argument saying that backward Euler needs it.
  Dynamics(VectorXd m_, Force f_, Stiffness K_ = {}, Potential V_ = {});

  Eigen::Index size() const { return m.size(); }
  /// Kinetic energy T = 1/2 v^T M v, plus V(q) when V is given.
  double energy(const State& y) const;
};

/// Scratch space for a step, sized once for n degrees of freedom so that no step allocates.
/// Every entry starts as NaN: a step must write a vector before it reads it.
struct Workspace {
  /// `stages` slopes: 4 is enough for every method of chapters 3 and 4.
  explicit Workspace(Eigen::Index n, int stages = 4);

  VectorXd f;                ///< a force, n entries
  State ytilde;              ///< a trial state y~ (an intermediate stage)
  std::vector<State> kappa;  ///< slopes: kappa[0] is the article's kappa_1, kappa[1] kappa_2, ...
};

/// The slope of the trajectory, dy/dt = A^-1 f(y):                                  (eq. 3.2)
///   dydt.q = v,  dydt.v = M^-1 f(q, v).
/// dydt must already have size n and must not be y itself. Allocates nothing.
void slope(const Dynamics& d, const State& y, State& dydt);

/// out = y + h kappa, entry by entry in q and v (out may be y itself). Allocates nothing.
void add_scaled(const State& y, double h, const State& kappa, State& out);

/// One time step of a method: advances y from time t to t + dt in place, using w as scratch.
using Step = std::function<void(const Dynamics& d, double dt, State& y, Workspace& w)>;

/// A time integrator as the driver sees it.
struct Method {
  std::string name;  ///< names the method in messages, e.g. "forward Euler"
  Step step;         ///< one step, y^t -> y^{t+1} in place
  int stages = 4;    ///< how many slopes kappa the step uses from the workspace
};

struct IntegrateOptions {
  /// The method's largest stable step on this problem, when known (for instance 2 / w for
  /// symplectic Euler on a spring of frequency w): Diverged reports it. Leave it infinite for
  /// a method that is stable at every step.
  double stable_dt_bound = std::numeric_limits<double>::infinity();
  /// The divergence rule's growth (wb/core.h, DivergenceRule, as wb::StepDriver's): the run
  /// has diverged after a step whose kinetic energy 1/2 v^T M v exceeds
  /// energy_growth * max(|E(y0)|, 1), E = Dynamics::energy.
  double energy_growth = DivergenceRule::kDefaultGrowth;
  /// Called with (step, t, y) for the initial state (step 0, t = 0) and after every step.
  std::function<void(long step, double t, const State& y)> observe;
};

/// The given driver: runs `steps` steps of `method` from y0 with time step dt and returns the
/// final state. One Workspace serves the whole run; the loop itself allocates nothing.
/// Throws std::invalid_argument (naming the argument) when dt is not finite and > 0, steps < 0,
/// y0 does not have d.size() finite entries in q and in v, or the method has no step;
/// throws wb::Diverged(method.name, step, dt, options.stable_dt_bound) as soon as the
/// divergence rule (wb/core.h) says so: a state no longer finite, or a kinetic energy past the
/// bound above.
State integrate(const Method& method, const Dynamics& d, const State& y0, double dt, long steps,
                const IntegrateOptions& options = {});

}  // namespace wb
