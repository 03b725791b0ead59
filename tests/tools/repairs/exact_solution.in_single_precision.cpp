// A student's exact_solution computed in float: right to about 7 digits and no better. The
// diagnosis must say "float precision?".
#include "spring_1d.h"

#include <cmath>

namespace wb {

State1D exact_solution(const Spring1D& s, const State1D& y0, double t) {
  const float w = std::sqrt(static_cast<float>(s.k / s.m));
  const float c = std::cos(w * static_cast<float>(t)), sn = std::sin(w * static_cast<float>(t));
  return {y0.q * c + y0.v / w * sn, -y0.q * w * sn + y0.v * c};
}

}  // namespace wb
