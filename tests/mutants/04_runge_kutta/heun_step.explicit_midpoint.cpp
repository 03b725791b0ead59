// MUTANT heun_step.explicit_midpoint -- the explicit midpoint rule instead of Heun: the second
// slope at half a step and only it, y+ = y + dt F(y + dt/2 F(y)). Second order too, with
// the same energy factor on a linear spring: only a nonlinear force tells the two apart.
#include "runge_kutta.h"
namespace wb {
void heun_step(const Dynamics& d, double dt, State& y, Workspace& w) {
  slope(d, y, w.kappa[0]);
  add_scaled(y, dt / 2, w.kappa[0], w.ytilde);
  slope(d, w.ytilde, w.kappa[1]);
  y.q += dt * w.kappa[1].q;
  y.v += dt * w.kappa[1].v;
}
}  // namespace wb
