// MUTANT level_set_point.semi_axes_swapped -- q = sqrt(2E/m) cos(theta), v = -sqrt(2E/k)
// sin(theta): the mass under the displacement and the stiffness under the velocity.
#include "phase_space.h"

#include <cmath>

namespace wb {
Vector2d level_set_point(const Spring1D& s, double E, double theta) {
  return Vector2d(-std::sqrt(2 * E / s.k) * std::sin(theta), std::sqrt(2 * E / s.m) * std::cos(theta));
}
}  // namespace wb
