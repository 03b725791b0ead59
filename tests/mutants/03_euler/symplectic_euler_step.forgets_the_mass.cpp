// MUTANT symplectic_euler_step.forgets_the_mass -- the kick v+ = v + dt f: the force is used as
// an acceleration, M^-1 is missing (invisible with m = 1), as in forward Euler's same slip.
#include "euler.h"

namespace wb {
void symplectic_euler_step(const Dynamics& d, double dt, State& y, Workspace& w) {
  d.f(y.q, y.v, w.f);
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    y.v[i] += dt * w.f[i];  // kick, without dividing by d.m[i]
    y.q[i] += dt * y.v[i];  // drift with the new velocity
  }
}
}  // namespace wb
