// MUTANT symplectic_euler_step.moves_only_the_first_coordinate -- the kick and the drift written
// for one degree of freedom, v[0] and q[0]: on n > 1 every other coordinate keeps its old q and
// v, so the other springs neither kick nor drift.
#include "euler.h"

namespace wb {
void symplectic_euler_step(const Dynamics& d, double dt, State& y, Workspace& w) {
  d.f(y.q, y.v, w.f);
  y.v[0] += dt * w.f[0] / d.m[0];
  y.q[0] += dt * y.v[0];
}
}  // namespace wb
