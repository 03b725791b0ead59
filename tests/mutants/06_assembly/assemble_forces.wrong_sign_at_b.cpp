// MUTANT assemble_forces.wrong_sign_at_b -- f_j's second half subtracted at vertex b ("the
// force on b is opposite"), though f_j already holds the opposite force: b is pushed the
// wrong way and the forces no longer sum to zero.
#include "assembly.h"
#include "springs_3d.h"

namespace wb {
VectorXd assemble_forces(const VectorXd& q, const Eigen::MatrixXi& E, const VectorXd& l0,
                         const VectorXd& k) {
  VectorXd f = VectorXd::Zero(q.size());
  for (Eigen::Index j = 0; j < E.rows(); ++j) {
    const int a = E(j, 0), b = E(j, 1);
    const Vector6d fj = -spring_gradient(q.segment<3>(3 * a), q.segment<3>(3 * b), l0[j], k[j]);
    f.segment<3>(3 * a) += fj.head<3>();
    f.segment<3>(3 * b) -= fj.tail<3>();
  }
  return f;
}
}  // namespace wb
