// A student's assemble_forces whose loop stops one spring early. The repair search must point
// at line 12 and say "this loop's bound".
#include "assembly.h"
#include "springs_3d.h"

namespace wb {

VectorXd assemble_forces(const VectorXd& q, const Eigen::MatrixXi& E, const VectorXd& l0,
                         const VectorXd& k) {
  VectorXd total(q.size());
  total.setZero();
  for (int s = 0; s < E.rows() - 1; s++) {
    const Vector3d xa = q.segment<3>(3 * E(s, 0)), xb = q.segment<3>(3 * E(s, 1));
    const Vector6d g = spring_gradient(xa, xb, l0(s), k(s));
    total.segment<3>(3 * E(s, 0)) -= g.head<3>();
    total.segment<3>(3 * E(s, 1)) -= g.tail<3>();
  }
  return total;
}

}  // namespace wb
