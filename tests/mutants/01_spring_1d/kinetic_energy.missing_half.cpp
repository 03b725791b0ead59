// MUTANT kinetic_energy.missing_half -- T = m qdot^2: the factor 1/2 is lost (momentum times
// velocity, not half of it).
#include "spring_1d.h"

namespace wb {
double kinetic_energy(const Spring1D& s, double qdot) { return s.m * qdot * qdot; }
}  // namespace wb
