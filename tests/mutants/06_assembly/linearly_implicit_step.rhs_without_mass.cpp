// MUTANT linearly_implicit_step.rhs_without_mass -- (M - dt^2 K) v+ = v + dt f: the momentum
// M v on the right-hand side written as the velocity v.
#include "assembly.h"

#include <Eigen/SparseCholesky>

#include <stdexcept>

namespace wb {
MeshState linearly_implicit_step(const VectorXd& q, const VectorXd& v,
                                 const Eigen::SparseMatrix<double>& M,
                                 const Eigen::SparseMatrix<double>& K, const VectorXd& f,
                                 double dt) {
  const Eigen::SparseMatrix<double> A = M - dt * dt * K;
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("linearly_implicit_step: M - dt^2 K could not be factorised");
  const VectorXd v_next = solver.solve(v + dt * f);
  return {q + dt * v_next, v_next};
}
}  // namespace wb
