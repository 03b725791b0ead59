// MUTANT spring_hessian.geometric_term_l0_over_l_squared -- H = k (u u^T + (1 - l0/l^2)(I - u
// u^T)): the derivative of the unit direction taken with 1/l^2 where 1/l belongs.
#include "springs_3d.h"

namespace wb {
Matrix6d spring_hessian(const Vector3d& x0, const Vector3d& x1, double l0, double k) {
  const Vector3d dx = x1 - x0;
  const double l = dx.norm();
  const Vector3d u = dx / l;
  const Matrix3d uuT = u * u.transpose();
  const Matrix3d H = k * (uuT + (1 - l0 / (l * l)) * (Matrix3d::Identity() - uuT));
  Matrix6d hessian;
  hessian << H, -H, -H, H;
  return hessian;
}
}  // namespace wb
