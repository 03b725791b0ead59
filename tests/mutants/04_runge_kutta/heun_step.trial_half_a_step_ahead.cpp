// MUTANT heun_step.trial_half_a_step_ahead -- the trial state y~ = y + dt/2 kappa_1 (the
// midpoint rule's) with Heun's average of the two slopes: neither method, first order only.
#include "runge_kutta.h"

namespace wb {
void heun_step(const Dynamics& d, double dt, State& y, Workspace& w) {
  State& k1 = w.kappa[0];
  State& k2 = w.kappa[1];
  slope(d, y, k1);
  add_scaled(y, dt / 2, k1, w.ytilde);
  slope(d, w.ytilde, k2);
  y.q += dt / 2 * (k1.q + k2.q);
  y.v += dt / 2 * (k1.v + k2.v);
}
}  // namespace wb
