// MUTANT symplectic_euler_step.static_force_accumulator -- the force added into a static vector
// ("f += the force of each source") that is zeroed only when its size changes: the first step
// is right, every later step kicks with the sum of all the forces so far.
#include "euler.h"

namespace wb {
void symplectic_euler_step(const Dynamics& d, double dt, State& y, Workspace& w) {
  static VectorXd f;
  if (f.size() != y.size()) f = VectorXd::Zero(y.size());
  d.f(y.q, y.v, w.f);
  f += w.f;
  y.v += dt * f.cwiseQuotient(d.m);
  y.q += dt * y.v;
}
}  // namespace wb
