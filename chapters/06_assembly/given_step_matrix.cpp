// Given code (not an exercise): the projected stiffness and the check of a step matrix's
// LDL^T factorisation, declared in assembly.h.
#include "assembly.h"
#include "springs_3d.h"

#include <sstream>
#include <string>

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
  StepMatrixPivots p;
  p.factorised = ldlt.info() == Eigen::Success;
  if (!p.factorised || ldlt.vectorD().size() == 0) return p;
  const VectorXd& D = ldlt.vectorD();
  p.smallest = D.minCoeff();
  p.largest = D.maxCoeff();
  p.negative = (D.array() < 0).count();
  return p;
}

bool StepMatrixPivots::positive_definite() const {
  return factorised && negative == 0 && smallest > kSingularRatio * largest;
}

std::string StepMatrixPivots::describe(const std::string& system) const {
  std::ostringstream out;
  out.precision(4);
  if (!factorised)
    out << system << " is singular: its LDL^T factorisation met a zero pivot";
  else if (negative > 0)
    out << system << " is indefinite: " << negative << " negative pivot" << (negative > 1 ? "s" : "")
        << " in D of its LDL^T factorisation, the smallest " << smallest;
  else
    out << system << " is singular to working precision: its smallest pivot " << smallest
        << " is below " << kSingularRatio << " times its largest " << largest;
  out << ". The linearly-implicit step on it would gain energy or have no unique solution. Cures: a smaller dt (the system is "
         "M - dt^2 K: compressed springs make K indefinite, and dt^2 scales that part), or the "
         "projected spring Hessian, 1 - l0/l clamped at 0 (chapter 5's "
         "projected_spring_hessian, Scene::hessian = wb::Hessian::projected), which keeps it "
         "positive definite for any dt";
  return out.str();
}

}  // namespace wb
