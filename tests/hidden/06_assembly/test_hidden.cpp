// Chapter 6, hidden tests: graded like the public ones, shown to students only after the due
// date, never part of the handout. Other angles on the same contract: M gives the total
// momentum, the spring forces carry no net torque and turn with a rigid rotation, a spring
// listed twice counts twice in K, and the step keeps the total momentum of internal forces.
#include "../../06_assembly/dense_assembly.h"
#include "assembly.h"
#include "compare.h"
#include "graded.h"

#include <Eigen/Geometry>

using wb::test::fmt;
using wb::test::matrices_agree;
using wb::test::matrices_near;
using wb::test::near_rel;

namespace {
Eigen::Vector3d momentum(const Eigen::VectorXd& p) { return p.reshaped(3, p.size() / 3).rowwise().sum(); }
}  // namespace

WB_TEST(MassMatrix, GivesTheTotalMomentumOfAUniformVelocity, 1, "mass_matrix") {
  Eigen::VectorXd m(5);
  m << 0.4, 2.2, 0.05, 1.3, 0.9;
  const Eigen::Vector3d u(1.5, -0.7, 2.0);
  const Eigen::SparseMatrix<double> M = wb::mass_matrix(m);
  ASSERT_EQ(M.rows(), 15) << "M is 3n x 3n = 15 x 15 for n = 5 vertices";
  EXPECT_TRUE(matrices_near("sum of M v for every vertex moving at u = (1.5, -0.7, 2)",
                            m.sum() * u, momentum(M * Eigen::VectorXd(u.replicate(5, 1))), 1e-13,
                            "M v stacks m_i v_i: every coordinate of vertex i gets m_i"));
}

WB_TEST(AssembleForces, CarryNoNetTorqueAndTurnWithARotation, 2, "assemble_forces") {
  const wb::Mesh cloth = wb::test::small_cloth();
  const Eigen::VectorXd q = wb::test::perturbed(cloth, 0.07, 31);
  const Eigen::VectorXd f = wb::assemble_forces(q, cloth.E, cloth.l0, cloth.k);
  ASSERT_EQ(f.size(), q.size());
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < cloth.vertices(); ++i)
    torque += q.segment<3>(3 * i).cross(f.segment<3>(3 * i));
  EXPECT_TRUE(matrices_near("net torque sum_i x_i x f_i of the spring forces (4 x 3 cloth)",
                            Eigen::Vector3d::Zero(), torque, 1e-11,
                            "each spring pulls its two ends along the line between them, with "
                            "opposite forces: f_j's halves go to vertices a and b as they are"));
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, 1.0, -0.6).normalized()).toRotationMatrix();
  Eigen::VectorXd Rq(q.size()), Rf(q.size());
  for (Eigen::Index i = 0; i < cloth.vertices(); ++i) {
    Rq.segment<3>(3 * i) = R * q.segment<3>(3 * i);
    Rf.segment<3>(3 * i) = R * f.segment<3>(3 * i);
  }
  EXPECT_TRUE(matrices_agree("forces of the rotated cloth against the rotated forces", Rf,
                            wb::assemble_forces(Rq, cloth.E, cloth.l0, cloth.k), 1e-11,
                            "spring forces depend on the relative positions only"));
}

WB_TEST(AssembleStiffness, CountsASpringListedTwiceTwice, 2, "assemble_stiffness") {
  const wb::Mesh tri = wb::test::two_triangles();
  const Eigen::VectorXd q = wb::test::perturbed(tri, 0.12, 17);
  Eigen::MatrixXi E2(tri.springs() + 1, 2);
  E2 << tri.E, tri.E.row(4);  // the diagonal 0-2 once more
  Eigen::VectorXd l02(E2.rows()), k2(E2.rows());
  l02 << tri.l0, tri.l0[4];
  k2 << tri.k, tri.k[4];
  wb::Mesh doubled = tri;
  doubled.k[4] *= 2;
  EXPECT_TRUE(matrices_near("K with the spring 0-2 listed twice against K with its k doubled",
                            wb::test::dense_stiffness(q, doubled),
                            Eigen::MatrixXd(wb::assemble_stiffness(q, E2, l02, k2)), 1e-12,
                            "K = sum_j E_j^T K_j E_j: every spring adds, entries at the same "
                            "place sum up"));
}

WB_TEST(LinearlyImplicitStep, KeepsTheTotalMomentumOfInternalForces, 1, "linearly_implicit_step") {
  const wb::Mesh chain = wb::test::test_chain(5, 60.0);
  const Eigen::VectorXd q = wb::test::perturbed(chain, 0.05, 41);
  const Eigen::VectorXd v = wb::test::perturbed(chain, 0.4, 43) - wb::flatten(chain.X);
  Eigen::VectorXd d(3 * chain.vertices());
  for (Eigen::Index i = 0; i < chain.vertices(); ++i) d.segment<3>(3 * i).setConstant(chain.m[i]);
  const Eigen::SparseMatrix<double> M = Eigen::MatrixXd(d.asDiagonal()).sparseView();
  const Eigen::SparseMatrix<double> K = wb::test::dense_stiffness(q, chain).sparseView();
  const double dt = 0.03;
  const wb::MeshState next =
      wb::linearly_implicit_step(q, v, M, K, wb::test::dense_forces(q, chain), dt);
  ASSERT_EQ(next.v.size(), v.size());
  EXPECT_TRUE(matrices_near("total momentum sum_i m_i v_i after one step (chain of 5, dt = 0.03)",
                            momentum(M * v), momentum(M * next.v), 1e-11,
                            "the spring forces sum to zero and K's columns too, so (M - dt^2 K) "
                            "v+ = M v + dt f keeps the momentum: M multiplies v on the right"));
  EXPECT_TRUE(matrices_agree("q+ - q against dt v+", dt * next.v, next.q - q, 1e-12,
                            "q+ = q + dt v+"));
}
