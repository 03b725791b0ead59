// MUTANT exact_solution.atan_loses_the_quadrant -- the amplitude-phase form A cos(w t - phi) with
// phi = atan(v0 / (w q0)) instead of atan2: the quadrant of (q0, v0 / w) is lost, and for q0 < 0
// the whole motion comes out negated (right energy, right period, wrong sign).
#include "spring_1d.h"

#include <cmath>

namespace wb {
State1D exact_solution(const Spring1D& s, const State1D& y0, double t) {
  const double w = std::sqrt(s.k / s.m);
  const double A = std::sqrt(y0.q * y0.q + (y0.v / w) * (y0.v / w));
  const double phi = std::atan(y0.v / (w * y0.q));
  return {A * std::cos(w * t - phi), -A * w * std::sin(w * t - phi)};
}
}  // namespace wb
