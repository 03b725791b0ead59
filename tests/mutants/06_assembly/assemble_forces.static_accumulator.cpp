// MUTANT assemble_forces.static_accumulator -- the global force kept in a static vector that is
// zeroed only when its size changes: the first call is right, the next call with the same mesh
// adds its forces to the previous answer.
#include "assembly.h"
#include "springs_3d.h"

namespace wb {
VectorXd assemble_forces(const VectorXd& q, const Eigen::MatrixXi& E, const VectorXd& l0,
                         const VectorXd& k) {
  static VectorXd f;
  if (f.size() != q.size()) f = VectorXd::Zero(q.size());
  for (Eigen::Index j = 0; j < E.rows(); ++j) {
    const int a = E(j, 0), b = E(j, 1);
    const Vector6d fj = -spring_gradient(q.segment<3>(3 * a), q.segment<3>(3 * b), l0[j], k[j]);
    f.segment<3>(3 * a) += fj.head<3>();
    f.segment<3>(3 * b) += fj.tail<3>();
  }
  return f;
}
}  // namespace wb
