// MUTANT backward_euler_1d.dt_not_squared -- v+ = (v - dt (k/m) q) / (1 + dt k/m): the factor
// 1 + dt^2 k/m of the eliminated q+ written with dt instead of dt^2.
#include "euler.h"

namespace wb {
State1D backward_euler_1d(const Spring1D& s, const State1D& y, double dt) {
  const double w2 = s.k / s.m;
  const double v = (y.v - dt * w2 * y.q) / (1 + dt * w2);
  return {y.q + dt * v, v};
}
}  // namespace wb
