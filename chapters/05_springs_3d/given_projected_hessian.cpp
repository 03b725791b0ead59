// Given code (not an exercise): the projected spring Hessian of springs_3d.h, built from the
// student's own spring_length and spring_hessian.
#include "springs_3d.h"

#include <algorithm>

namespace wb {

// l0' = min(l0, l): at l0' = l the transverse factor 1 - l0'/l of H is 0
double projected_rest_length(const Vector3d& x0, const Vector3d& x1, double l0) {
  return std::min(l0, spring_length(x0, x1));
}

// (eq. 5.6) with 1 - l0/l clamped at 0: the Hessian of the rest length min(l0, l)  (eq. 5.10)
Matrix6d projected_spring_hessian(const Vector3d& x0, const Vector3d& x1, double l0, double k) {
  return spring_hessian(x0, x1, projected_rest_length(x0, x1, l0), k);
}

}  // namespace wb
