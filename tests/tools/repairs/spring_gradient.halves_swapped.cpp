// A wrong solution for tests/tools/test_repair.py (not a catalogued mutant): the two halves of
// the gradient swapped, which is the whole gradient negated.
#include "springs_3d.h"

namespace wb {

Vector6d spring_gradient(const Vector3d& x0, const Vector3d& x1, double l0, double k) {
  const double l = (x1 - x0).norm();
  Vector6d grad;
  grad << k * (l - l0) / l * (x1 - x0), k * (l - l0) / l * (x0 - x1);
  return grad;
}

}  // namespace wb
