// Chapter 6 contract: a whole mass-spring mesh. The n vertex positions stack into
// q = (x_0, x_1, ..., x_{n-1}) in R^{3n} (vertex i owns entries 3i, 3i+1, 3i+2); spring j joins
// the vertices E(j, 0) = a and E(j, 1) = b. The mesh arrays come from wb/mesh.h.
// Equation numbers refer to chapters/06_assembly/README.md.
#pragma once

#include "wb/core.h"
#include "wb/mesh.h"
#include "wb/step_check.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <string>

namespace wb {

/// A state of a mesh: positions q and velocities v = qdot, both 3n-vectors.
struct MeshState {
  VectorXd q;
  VectorXd v;
};

/// The mesh's mass matrix, block diagonal with one m_i I (3x3) per vertex        (eq. 6.1)
/// @param[in] m  n-vector of vertex masses, each > 0
/// @return       3n x 3n sparse diagonal matrix M
Eigen::SparseMatrix<double> mass_matrix(const VectorXd& m);

/// The global spring force f = sum_j E_j^T f_j, f_j = -dV_j/dq_j                 (eq. 6.4)
/// @param[in] q   3n-vector of vertex positions
/// @param[in] E   #E by 2 spring end points (vertex indices a, b), a != b
/// @param[in] l0  #E rest lengths, >= 0 (0: a linear spring)
/// @param[in] k   #E stiffnesses, > 0
/// @return        3n-vector f (springs only: no gravity)
VectorXd assemble_forces(const VectorXd& q, const Eigen::MatrixXi& E, const VectorXd& l0,
                         const VectorXd& k);

/// The global stiffness K = df/dq = sum_j E_j^T K_j E_j, K_j = -d2V_j/dq_j^2       (eq. 6.5)
/// built from triplets (entries of the same place add up)
/// @param[in] q, E, l0, k  as for assemble_forces
/// @return                 3n x 3n sparse symmetric matrix K
Eigen::SparseMatrix<double> assemble_stiffness(const VectorXd& q, const Eigen::MatrixXi& E,
                                               const VectorXd& l0, const VectorXd& k);

/// One linearly-implicit (first-order backward) Euler step                  (eq. 6.7, 6.8)
///   (M - dt^2 K) v+ = M v + dt f,   q+ = q + dt v+
/// @param[in] q, v  3n-vectors: positions and velocities at time t
/// @param[in] M     3n x 3n mass matrix
/// @param[in] K     3n x 3n stiffness df/dq at q
/// @param[in] f     3n-vector: the total force at q (springs, gravity, ...)
/// @param[in] dt    time step, > 0
/// @return          the state (q+, v+) at time t + dt
MeshState linearly_implicit_step(const VectorXd& q, const VectorXd& v,
                                 const Eigen::SparseMatrix<double>& M,
                                 const Eigen::SparseMatrix<double>& K, const VectorXd& f,
                                 double dt);

// Given (not exercises, chapters/06_assembly/given_step_matrix.cpp): the stiffness with the
// projected spring Hessian, and what an LDL^T factorisation of a step matrix says about it
// (chapter 7's driver checks every step's matrix with it: linearly_implicit_step itself just
// solves the system it is given, definite or not).

/// K = sum_j E_j^T K_j E_j with chapter 5's projected Hessian (eq. 5.10, 6.5): -K is positive
/// semi-definite, so M - dt^2 K is positive definite for every dt.
/// @param[in] q, E, l0, k  as for assemble_stiffness
/// @return                 3n x 3n sparse symmetric matrix K
Eigen::SparseMatrix<double> assemble_projected_stiffness(const VectorXd& q,
                                                         const Eigen::MatrixXi& E,
                                                         const VectorXd& l0, const VectorXd& k);

/// The pivots of `ldlt`'s D (wb/step_check.h: StepMatrixPivots, and the drivers' IndefiniteStep).
StepMatrixPivots step_matrix_pivots(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& ldlt);


}  // namespace wb
