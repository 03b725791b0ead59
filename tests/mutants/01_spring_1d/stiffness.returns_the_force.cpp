// MUTANT stiffness.returns_the_force -- K = -k q: the force itself instead of its derivative
// df/dq (the sign is right, the derivative was never taken).
#include "spring_1d.h"

namespace wb {
double stiffness(const Spring1D& s, double q) { return -s.k * q; }
}  // namespace wb
