// A student's exact_solution with one slip of their own (not a catalogued mutant): the sine
// term of q(t) carries a minus. The repair search must point at line 12 and say "sign".
#include "spring_1d.h"

#include <cmath>

namespace wb {

State1D exact_solution(const Spring1D& s, const State1D& y0, double t) {
  const double omega = std::sqrt(s.k / s.m);
  const double phase = omega * t;
  const double q = y0.q * std::cos(phase) - y0.v / omega * std::sin(phase);
  const double v = y0.v * std::cos(phase) - y0.q * omega * std::sin(phase);
  return {q, v};
}

}  // namespace wb
