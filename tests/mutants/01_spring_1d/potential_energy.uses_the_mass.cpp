// MUTANT potential_energy.uses_the_mass -- V = 1/2 m q^2: the mass where the stiffness belongs
// (T and V written from the same template).
#include "spring_1d.h"

namespace wb {
double potential_energy(const Spring1D& s, double q) { return 0.5 * s.m * q * q; }
}  // namespace wb
