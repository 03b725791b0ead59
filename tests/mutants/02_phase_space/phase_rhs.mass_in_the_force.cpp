// MUTANT phase_rhs.mass_in_the_force -- f(y) = (-k q / m, v): the division by the mass, which is
// A's job, done in f as well (so A ydot = f divides by m twice).
#include "phase_space.h"

namespace wb {
Vector2d phase_rhs(const Spring1D& s, const Vector2d& y) {
  return Vector2d(-s.k * y[1] / s.m, y[0]);
}
}  // namespace wb
