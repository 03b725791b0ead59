// MUTANT force.static_accumulator -- the force summed into a static variable that is never reset
// ("f += -k q"): the first call is right, every later call adds to the previous answers.
#include "spring_1d.h"

namespace wb {
double force(const Spring1D& s, double q) {
  static double f = 0;
  f += -s.k * q;
  return f;
}
}  // namespace wb
