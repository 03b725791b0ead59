// Chapter 3 contract, part 2: the Euler integrators. Equation numbers refer to
// chapters/03_euler/README.md; the types (State, Dynamics, Workspace) are in integrator.h.
//
// Every step but backward_euler_1d has the shape of wb::Step, so the driver wb::integrate runs
// it and chapters 5-7 reuse it on meshes:
//   wb::integrate({"symplectic Euler", wb::symplectic_euler_step}, dynamics, y0, dt, steps);
// A step advances y in place from time t to t + dt. It may use the workspace's vectors as
// scratch (they hold garbage on entry). Advice for speed: write into y and into w.f, w.ytilde,
// w.kappa[i], whose sizes are already n, rather than into a new VectorXd, so that the step
// allocates nothing (it runs every time step, from chapter 5 on over a whole mesh, and each
// temporary is a heap allocation). The tests do not check it.
#pragma once

#include "integrator.h"
#include "spring_1d.h"

namespace wb {

/// One forward (explicit) Euler step, y+ = y + dt A^-1 f(y):                       (eq. 3.4)
///   v+ = v + dt M^-1 f(q, v),   q+ = q + dt v      (both from the OLD state)
/// @param[in]     d   the system M qddot = f(q, v), n degrees of freedom
/// @param[in]     dt  time step, > 0
/// @param[in,out] y   the state (q, v) at t on entry, at t + dt on return (n each)
/// @param[in,out] w   scratch, sized n (see integrator.h)
void forward_euler_step(const Dynamics& d, double dt, State& y, Workspace& w);

/// One backward Euler step of the 1D spring m qddot = -k q, in the article's closed form
/// (I - dt A^-1 B) y+ = y solved by hand:                                            (eq. 3.8)
///   (1 + dt^2 k/m) v+ = v - dt (k/m) q,   q+ = q + dt v+
/// @param[in] s   the spring (m, k > 0)
/// @param[in] y   the state (q, v) at time t
/// @param[in] dt  time step, > 0
/// @return        the state at time t + dt
State1D backward_euler_1d(const Spring1D& s, const State1D& y, double dt);

/// One backward Euler step in the linear form, for n degrees of freedom:             (eq. 3.10)
///   (I - dt A^-1 B) y+ = y + dt A^-1 c,   y = (v, q),  A = [M 0; 0 I],  B = [0 K; I 0],
///   c = (f(q, v) - K q, 0),   K = df/dq, both at the current state.
/// For a linear force f = K q, c = 0 and this is exact backward Euler (eq. 3.7); otherwise the
/// force is linearised about q^t (one Newton step of backward Euler, still first order).
/// @param[in]     d   the system; needs d.K (n x n)
/// @param[in]     dt  time step, > 0
/// @param[in,out] y   the state at t on entry, at t + dt on return
/// @param[in,out] w   scratch, sized n (this step may also allocate its 2n x 2n matrix)
void backward_euler_step(const Dynamics& d, double dt, State& y, Workspace& w);

/// One symplectic Euler step: an explicit kick, then a drift with the NEW velocity:  (eq. 3.11)
///   v+ = v + dt M^-1 f(q, v),   q+ = q + dt v+
/// @param[in]     d   the system M qddot = f(q, v)
/// @param[in]     dt  time step, > 0
/// @param[in,out] y   the state at t on entry, at t + dt on return
/// @param[in,out] w   scratch, sized n
void symplectic_euler_step(const Dynamics& d, double dt, State& y, Workspace& w);

// ---- given helpers (not exercises) ---------------------------------------------------------

/// The 1D spring of chapter 1 as a Dynamics with n = 1: f = -k q, K = -k, V = k q^2 / 2.
Dynamics spring_dynamics(const Spring1D& s);
/// A chapter-1 state as a State with n = 1, and back.
State to_state(const State1D& y);
State1D to_state1d(const State& y);

}  // namespace wb
