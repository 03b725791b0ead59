// MUTANT stiffness.static_initialised_once -- K = -k kept in a static initialised on the first
// call: every later spring gets the first spring's stiffness, whatever its own k.
#include "spring_1d.h"

namespace wb {
double stiffness(const Spring1D& s, double /*q*/) {
  static const double K = -s.k;
  return K;
}
}  // namespace wb
