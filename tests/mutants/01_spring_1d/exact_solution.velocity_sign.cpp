// MUTANT exact_solution.velocity_sign -- v(t) = +q0 w sin(w t) + v0 cos(w t): the derivative of
// cos taken as +sin, so v is not the time derivative of q.
#include "spring_1d.h"

#include <cmath>

namespace wb {
State1D exact_solution(const Spring1D& s, const State1D& y0, double t) {
  const double w = std::sqrt(s.k / s.m);
  const double c = std::cos(w * t), sn = std::sin(w * t);
  return {y0.q * c + y0.v / w * sn, y0.q * w * sn + y0.v * c};
}
}  // namespace wb
