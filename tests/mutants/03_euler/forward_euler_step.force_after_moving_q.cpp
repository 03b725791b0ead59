// MUTANT forward_euler_step.force_after_moving_q -- q+ = q + dt v first, then v+ = v + dt M^-1
// f(q+): the force is taken at the moved position instead of at q^t (a drift-kick symplectic
// Euler, not forward Euler).
#include "euler.h"

namespace wb {
void forward_euler_step(const Dynamics& d, double dt, State& y, Workspace& w) {
  y.q += dt * y.v;
  d.f(y.q, y.v, w.f);
  y.v += dt * w.f.cwiseQuotient(d.m);
}
}  // namespace wb
