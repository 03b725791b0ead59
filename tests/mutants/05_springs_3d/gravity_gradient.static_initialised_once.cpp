// MUTANT gravity_gradient.static_initialised_once -- dV_g/dx = -m g kept in a static initialised
// on the first call ("gravity is the same everywhere"): every later particle gets the first
// one's mass and g.
#include "springs_3d.h"

namespace wb {
Vector3d gravity_gradient(const Vector3d& /*x*/, double m, const Vector3d& g) {
  static const Vector3d gradient = -m * g;
  return gradient;
}
}  // namespace wb
