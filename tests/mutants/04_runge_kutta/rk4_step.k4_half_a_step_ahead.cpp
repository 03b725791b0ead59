// MUTANT rk4_step.k4_half_a_step_ahead -- kappa_4 = A^-1 f(y + dt/2 kappa_3): the last slope
// taken half a step ahead like the middle two, instead of at the end of the step.
#include "runge_kutta.h"

namespace wb {
void rk4_step(const Dynamics& d, double dt, State& y, Workspace& w) {
  State& k1 = w.kappa[0];
  State& k2 = w.kappa[1];
  State& k3 = w.kappa[2];
  State& k4 = w.kappa[3];
  slope(d, y, k1);
  add_scaled(y, dt / 2, k1, w.ytilde);
  slope(d, w.ytilde, k2);
  add_scaled(y, dt / 2, k2, w.ytilde);
  slope(d, w.ytilde, k3);
  add_scaled(y, dt / 2, k3, w.ytilde);
  slope(d, w.ytilde, k4);
  y.q += dt / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
  y.v += dt / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
}
}  // namespace wb
