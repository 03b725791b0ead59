// Chapter 4 contract: explicit Runge-Kutta steps (Heun, RK4, and any explicit RK given by its
// Butcher tableau). Equation numbers refer to chapters/04_runge_kutta/README.md.
//
// The steps have chapter 3's shape wb::Step (see integrator.h): they advance y in place, take
// slopes with the given wb::slope (kappa_i = A^-1 f(...), eq. 3.2) and keep them in the
// workspace (w.kappa[0] is the article's kappa_1), so that they need allocate nothing (advice
// for speed, see euler.h; the tests do not check it). The driver wb::integrate runs them and
// chapters 5-7 reuse them on meshes:
//   wb::integrate({"RK4", wb::rk4_step}, dynamics, y0, dt, steps);
#pragma once

#include "integrator.h"

#include <string>

namespace wb {

/// One step of Heun's method (RK2: a = 0, b = 1, alpha = beta = 1/2)               (eq. 4.2)
///   kappa_1 = A^-1 f(y),  kappa_2 = A^-1 f(y + dt kappa_1),  y+ = y + dt/2 (kappa_1 + kappa_2)
/// @param[in]     d   the system M qddot = f(q, v), n degrees of freedom
/// @param[in]     dt  time step, > 0
/// @param[in,out] y   the state (q, v) at t on entry, at t + dt on return (n each)
/// @param[in,out] w   scratch sized n with at least 2 slopes (garbage on entry)
void heun_step(const Dynamics& d, double dt, State& y, Workspace& w);

/// One step of the classical fourth-order Runge-Kutta method                       (eq. 4.3)
///   kappa_1 = A^-1 f(y),                    kappa_2 = A^-1 f(y + dt/2 kappa_1),
///   kappa_3 = A^-1 f(y + dt/2 kappa_2),     kappa_4 = A^-1 f(y + dt kappa_3),
///   y+ = y + dt/6 (kappa_1 + 2 kappa_2 + 2 kappa_3 + kappa_4)
/// @param[in]     d   the system
/// @param[in]     dt  time step, > 0
/// @param[in,out] y   the state at t on entry, at t + dt on return
/// @param[in,out] w   scratch sized n with at least 4 slopes (garbage on entry)
void rk4_step(const Dynamics& d, double dt, State& y, Workspace& w);

/// The Butcher tableau of an explicit Runge-Kutta method with s stages (given):   (eq. 4.4)
///   c | a        kappa_i = A^-1 f(y + dt sum_{j<i} a_ij kappa_j),  y+ = y + dt sum_i b_i kappa_i
///   --+---       (c_i = sum_j a_ij is the time of stage i; the forces of this workbook do not
///     | b^T       depend on time, so a step needs only a and b)
struct ButcherTableau {
  std::string name;  ///< e.g. "RK4"
  MatrixXd a;        ///< s x s, strictly lower triangular (explicit)
  VectorXd b;        ///< s weights, summing to 1
  VectorXd c;        ///< s nodes, c_i = sum_j a_ij

  /// Checks the shapes, that every entry is finite, that a is strictly lower triangular, that
  /// the weights sum to 1 and that c_i = sum_j a_ij (to 1e-12); std::invalid_argument if not.
  ButcherTableau(std::string name_, MatrixXd a_, VectorXd b_, VectorXd c_);
  int stages() const { return static_cast<int>(b.size()); }

  static ButcherTableau forward_euler();  ///< 1 stage, order 1
  static ButcherTableau midpoint();       ///< 2 stages, order 2 (a21 = 1/2, b = (0, 1))
  static ButcherTableau heun();           ///< 2 stages, order 2 (eq. 4.2)
  static ButcherTableau kutta3();         ///< 3 stages, order 3 (Kutta's third-order rule)
  static ButcherTableau rk4();            ///< 4 stages, order 4 (eq. 4.3)
  static ButcherTableau three_eighths();  ///< 4 stages, order 4 (Kutta's 3/8 rule)
};

/// One step of the explicit Runge-Kutta method of a tableau (optional exercise)    (eq. 4.4)
/// @param[in]     tab  the tableau, s = tab.stages() stages
/// @param[in]     d    the system
/// @param[in]     dt   time step, > 0
/// @param[in,out] y    the state at t on entry, at t + dt on return
/// @param[in,out] w    scratch sized n with at least s slopes: Workspace(n, tab.stages())
void explicit_rk_step(const ButcherTableau& tab, const Dynamics& d, double dt, State& y,
                      Workspace& w);

/// The method "explicit RK (<tab.name>)" for the driver: explicit_rk_step with tab, and a
/// workspace of tab.stages() slopes (given).
Method explicit_rk_method(const ButcherTableau& tab);

}  // namespace wb
