// MUTANT spring_length.ignores_z -- l = sqrt(dx^2 + dy^2): the length of a 2D spring, the z
// component of x1 - x0 left out (code carried over from a planar cloth).
#include "springs_3d.h"

#include <cmath>

namespace wb {
double spring_length(const Vector3d& x0, const Vector3d& x1) {
  const Vector3d dx = x1 - x0;
  return std::sqrt(dx[0] * dx[0] + dx[1] * dx[1]);
}
}  // namespace wb
