// Given code (not an exercise): the projected stiffness, and the pivots of a step matrix's
// LDL^T factorisation (wb/step_check.h), declared in assembly.h.
#include "assembly.h"
#include "springs_3d.h"


namespace wb {

// K with chapter 5's projected Hessian (eq. 5.10): the exercise assemble_stiffness (eq. 6.5)
// on the rest lengths min(l0_j, l_j). Only K changes: the forces keep the true l0.
Eigen::SparseMatrix<double> assemble_projected_stiffness(const VectorXd& q,
                                                         const Eigen::MatrixXi& E,
                                                         const VectorXd& l0, const VectorXd& k) {
  VectorXd l0_projected(l0.size());
  for (Eigen::Index j = 0; j < E.rows(); ++j)
    l0_projected[j] = projected_rest_length(q.segment<3>(3 * E(j, 0)), q.segment<3>(3 * E(j, 1)), l0[j]);
  return assemble_stiffness(q, E, l0_projected, k);
}

StepMatrixPivots step_matrix_pivots(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& ldlt) {
  const bool factorised = ldlt.info() == Eigen::Success;
  return factorised ? step_matrix_pivots(ldlt.vectorD(), true) : step_matrix_pivots(VectorXd(), false);
}

}  // namespace wb
