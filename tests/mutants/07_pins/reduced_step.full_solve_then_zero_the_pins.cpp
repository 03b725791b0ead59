// MUTANT reduced_step.full_solve_then_zero_the_pins -- solves the full (M - dt^2 K) v+ = M v +
// dt f and then sets the pinned velocities to zero: the pins are not in the solve, so the free
// vertices move as if their neighbours were free.
#include "pins.h"

#include <Eigen/SparseCholesky>

#include <stdexcept>

namespace wb {
MeshState reduced_step(const VectorXd& q, const VectorXd& v, const Eigen::SparseMatrix<double>& M,
                       const Eigen::SparseMatrix<double>& K, const VectorXd& f,
                       const Eigen::SparseMatrix<double>& P, double dt) {
  const Eigen::SparseMatrix<double> A = M - dt * dt * K;
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("reduced_step: M - dt^2 K could not be factorised");
  const VectorXd v_full = solver.solve(M * v + dt * f);
  const VectorXd v_next = P.transpose() * (P * v_full);  // zero at the pinned coordinates
  return {q + dt * v_next, v_next};
}
}  // namespace wb
