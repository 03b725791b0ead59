// MUTANT gravity_potential_energy.magnitude_of_g_dot_x -- V_g = m |g . x|: right wherever
// g . x < 0 (above the origin's level), but V_g = -m g^T x is linear in x and negative below it,
// where this one grows again and gravity's force -dV_g/dx = m g would point up.
#include "springs_3d.h"

#include <cmath>

namespace wb {
double gravity_potential_energy(const Vector3d& x, double m, const Vector3d& g) {
  return m * std::abs(g.dot(x));
}
}  // namespace wb
