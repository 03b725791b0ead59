// Chapter 6, assembly: the sparse mass matrix (eq. 6.1), the global force
// f = sum_j E_j^T f_j (eq. 6.4) and the global stiffness K = sum_j E_j^T K_j E_j (eq. 6.5),
// against the literal dense sums with explicit 6 x 3n selection matrices, central finite
// differences, and invariants (symmetry, forces summing to zero, translations in K's null space).
#include "assembly.h"
#include "compare.h"
#include "dense_assembly.h"
#include "finite_difference.h"
#include "graded.h"
#include "same_answer.h"

#include <string>
#include <vector>

using wb::test::bounded;
using wb::test::fmt;
using wb::test::matrices_agree;
using wb::test::matrices_near;
using wb::test::near_rel;
using wb::test::Order;
using wb::test::same_answer_twice;

namespace {

struct Case {
  std::string name;
  wb::Mesh mesh;
  Eigen::VectorXd q;
};

std::vector<Case> cases() {
  const wb::Mesh tri = wb::test::two_triangles(), cloth = wb::test::small_cloth(),
                 chain = wb::test::test_chain(5, 40.0);
  return {{"two triangles (4 vertices, 5 springs), deformed", tri, wb::test::perturbed(tri, 0.15)},
          {"4 x 3 grid cloth with shear and bend springs, deformed", cloth,
           wb::test::perturbed(cloth, 0.05, 11)},
          {"chain of 5, deformed in 3D", chain, wb::test::perturbed(chain, 0.08, 3)}};
}

const char* kStiffnessHint =
    "K_j = -d2V_j/dq_j^2 (minus chapter 5's Hessian); its block (r, c) goes to the block rows "
    "and columns of vertices (a, b)[r] and (a, b)[c], i.e. entry 3 v + d (b need not be a + 1); "
    "the (b, a) block goes in as well as the (a, b) one, and the entries of springs that share a "
    "vertex add up (setFromTriplets sums duplicates, an assignment to coeffRef overwrites)";

}  // namespace

WB_TEST(MassMatrix, IsBlockDiagonalWithMassTimesIdentityPerVertex, 2, "mass_matrix") {
  Eigen::VectorXd m(4);
  m << 0.2, 1.5, 0.35, 3.0;
  const Eigen::SparseMatrix<double> M = wb::mass_matrix(m);
  EXPECT_TRUE(same_answer_twice("M for m = (0.2, 1.5, 0.35, 3), called twice",
                                Eigen::MatrixXd(wb::mass_matrix(m)),
                                Eigen::MatrixXd(wb::mass_matrix(m))));
  const Eigen::Vector4d other(1.1, 0.05, 2.4, 0.6);
  const auto lumped = [](const Eigen::VectorXd& masses) {  // diag(m_i I), written here
    Eigen::VectorXd d(3 * masses.size());
    for (Eigen::Index i = 0; i < masses.size(); ++i) d.segment<3>(3 * i).setConstant(masses[i]);
    return Eigen::MatrixXd(d.asDiagonal());
  };
  wb::test::expect_answers_in_a_row(
      "M", "m = (0.2, 1.5, 0.35, 3)", lumped(m), [&] { return wb::mass_matrix(m); },
      "m = (1.1, 0.05, 2.4, 0.6)", lumped(other), [&] { return wb::mass_matrix(other); }, 1e-15,
      "each vertex owns three coordinates (x, y, z), each with its mass");
  ASSERT_EQ(M.rows(), 12) << "M must be 3n x 3n = 12 x 12 for n = 4 vertices";
  ASSERT_EQ(M.cols(), 12) << "M must be 3n x 3n = 12 x 12 for n = 4 vertices";
  Eigen::VectorXd diagonal(12);
  for (int i = 0; i < 4; ++i) diagonal.segment<3>(3 * i).setConstant(m[i]);
  EXPECT_TRUE(matrices_near("M for masses (0.2, 1.5, 0.35, 3)",
                            Eigen::MatrixXd(diagonal.asDiagonal()), Eigen::MatrixXd(M), 1e-15,
                            "each vertex owns three coordinates (x, y, z), each with its mass"));
}

WB_TEST(MassMatrix, GivesTheKineticEnergyHalfVTransposeMV, 1, "mass_matrix") {
  const wb::Mesh cloth = wb::test::small_cloth();
  const Eigen::VectorXd v = wb::test::perturbed(cloth, 1.0, 5) - wb::flatten(cloth.X);
  const Eigen::SparseMatrix<double> M = wb::mass_matrix(cloth.m);
  ASSERT_EQ(M.rows(), v.size());
  EXPECT_TRUE(near_rel("T = 1/2 v^T M v on a 4 x 3 cloth", wb::test::kinetic_energy(v, cloth),
                       0.5 * v.dot(M * v), 1e-13, 1e-12,
                       "vertex i's mass sits at the diagonal entries 3i, 3i + 1, 3i + 2"));
  EXPECT_LE(M.nonZeros(), v.size()) << "a lumped mass matrix stores one entry per coordinate";
}

WB_TEST(AssembleForces, EqualsTheDenseSumOfSelectionTransposeTimesSpringForce, 3,
        "assemble_forces") {
  {
    const Case c = cases()[0];
    const Eigen::VectorXd first = wb::assemble_forces(c.q, c.mesh.E, c.mesh.l0, c.mesh.k);
    const Eigen::VectorXd second = wb::assemble_forces(c.q, c.mesh.E, c.mesh.l0, c.mesh.k);
    EXPECT_TRUE(same_answer_twice("f on the " + c.name + ", assembled twice", first, second));
  }
  for (const auto& c : cases())
    EXPECT_TRUE(matrices_near("f = sum_j E_j^T f_j on the " + c.name,
                              wb::test::dense_forces(c.q, c.mesh),
                              wb::assemble_forces(c.q, c.mesh.E, c.mesh.l0, c.mesh.k), 1e-12,
                              "f_j = -dV_j/dq_j (minus chapter 5's gradient); its x_a half "
                              "adds to entries 3a..3a+2, its x_b half to 3b..3b+2, both ADDED "
                              "as they are (f_j's two halves already point opposite ways)"));
}

WB_TEST(AssembleForces, IsMinusTheGradientOfTheTotalSpringEnergy, 2, "assemble_forces") {
  for (const auto& c : cases()) {
    const Eigen::VectorXd fd = wb::test::central_gradient(
        [&](const Eigen::VectorXd& y) { return wb::test::spring_energy(y, c.mesh); }, c.q);
    EXPECT_TRUE(matrices_near("f against -dV/dq by central differences on the " + c.name, -fd,
                              wb::assemble_forces(c.q, c.mesh.E, c.mesh.l0, c.mesh.k), 1e-6,
                              "the force is MINUS the gradient of V = sum_j k_j/2 (l_j - l0_j)^2"));
  }
}

WB_TEST(AssembleForces, SumToZeroAndVanishAtRest, 1, "assemble_forces") {
  for (const auto& c : cases()) {
    const Eigen::VectorXd f = wb::assemble_forces(c.q, c.mesh.E, c.mesh.l0, c.mesh.k);
    ASSERT_EQ(f.size(), c.q.size());
    EXPECT_TRUE(matrices_near("sum of the forces on all vertices, " + c.name,
                              Eigen::Vector3d::Zero(),
                              f.reshaped(3, f.size() / 3).rowwise().sum(), 1e-11,
                              "internal forces cancel: each spring pushes its ends equally"));
    const Eigen::VectorXd rest = wb::flatten(c.mesh.X);
    EXPECT_TRUE(matrices_near("f at the rest positions, " + c.name,
                              Eigen::VectorXd::Zero(rest.size()),
                              wb::assemble_forces(rest, c.mesh.E, c.mesh.l0, c.mesh.k), 1e-11,
                              "every spring is at its rest length there"));
  }
}

WB_TEST(AssembleStiffness, EqualsTheDenseSumOfSelectionMatrixProducts, 3, "assemble_stiffness") {
  {
    const Case c = cases()[0];
    const Eigen::MatrixXd first(wb::assemble_stiffness(c.q, c.mesh.E, c.mesh.l0, c.mesh.k));
    const Eigen::MatrixXd second(wb::assemble_stiffness(c.q, c.mesh.E, c.mesh.l0, c.mesh.k));
    EXPECT_TRUE(same_answer_twice("K on the " + c.name + ", assembled twice", first, second));
  }
  for (const auto& c : cases()) {
    const Eigen::SparseMatrix<double> K =
        wb::assemble_stiffness(c.q, c.mesh.E, c.mesh.l0, c.mesh.k);
    EXPECT_TRUE(matrices_near("K = sum_j E_j^T K_j E_j on the " + c.name,
                              wb::test::dense_stiffness(c.q, c.mesh), Eigen::MatrixXd(K), 1e-12,
                              kStiffnessHint));
  }
}

WB_TEST(AssembleStiffness, IsSymmetricAndTheJacobianOfTheForce, 2, "assemble_stiffness") {
  for (const auto& c : cases()) {
    const Eigen::MatrixXd K =
        Eigen::MatrixXd(wb::assemble_stiffness(c.q, c.mesh.E, c.mesh.l0, c.mesh.k));
    EXPECT_TRUE(matrices_agree("K^T against K, " + c.name, K, K.transpose(), 1e-12,
                              "K is minus a Hessian, so it is symmetric: did every block land "
                              "where its mirror image did?"));
    const Eigen::MatrixXd J = wb::test::central_jacobian(
        [&](const Eigen::VectorXd& y) { return wb::test::dense_forces(y, c.mesh); }, c.q);
    EXPECT_TRUE(matrices_near("K against df/dq by central differences, " + c.name, J, K, 1e-6,
                              "K = df/dq = -d2V/dq2: the sign of chapter 5's Hessian flips"));
  }
}

WB_TEST(AssembleStiffness, HasTranslationsInItsNullSpace, 1, "assemble_stiffness") {
  for (const auto& c : cases()) {
    const Eigen::SparseMatrix<double> K =
        wb::assemble_stiffness(c.q, c.mesh.E, c.mesh.l0, c.mesh.k);
    ASSERT_EQ(K.rows(), c.q.size());
    const Eigen::VectorXd t =
        Eigen::Vector3d(0.3, -1.0, 0.6).replicate(c.mesh.vertices(), 1);  // every vertex by d
    EXPECT_TRUE(matrices_near("K times a translation of the whole " + c.name,
                              Eigen::VectorXd::Zero(t.size()), K * t, 1e-10,
                              "moving every vertex by the same vector changes no force: the "
                              "off-diagonal blocks must cancel the diagonal ones"));
  }
}

WB_TEST(AssembleStiffness, StoresOnlyTheBlocksOfConnectedVertices, 1, "assemble_stiffness") {
  const wb::Mesh cloth = wb::grid_cloth(6, 5, 1.0, 0.8, {50.0, 10.0, 2.0}, 0.3);
  const Eigen::VectorXd q = wb::test::perturbed(cloth, 0.03);
  Eigen::SparseMatrix<double> K = wb::assemble_stiffness(q, cloth.E, cloth.l0, cloth.k);
  K.makeCompressed();
  const long bound = 9 * (cloth.vertices() + 2 * cloth.springs());
  const auto stored = static_cast<double>(K.nonZeros());
  EXPECT_TRUE(bounded("entries K of a 6 x 5 cloth (" + std::to_string(cloth.springs()) +
                          " springs) stores: the diagonal blocks and two blocks per spring need "
                          "at most 9 (n + 2 springs)",
                      stored, Order::at_most, static_cast<double>(bound), 0.0,
                      "build K from triplets (Eigen::Triplet, setFromTriplets) rather than "
                      "densely"));
  EXPECT_TRUE(bounded("entries K of a 6 x 5 cloth stores", stored, Order::above, 0.0, 0.0,
                      "K is empty"));
}
