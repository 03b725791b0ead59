// Tests of the given code around the implicit step (not graded, reference build): chapter 5's
// projected spring Hessian, chapter 6's projected stiffness and factorisation check, and chapter
// 7's driver with mass-proportional damping and its report of an indefinite step.
#include "simulate.h"
#include "springs_3d.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <string>

namespace {

const Eigen::Vector3d g(0.0, 0.0, -9.81);

// H = k (u u^T + max(0, 1 - l0/l) (I - u u^T)), written here as the oracle
wb::Matrix6d projected_oracle(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, double l0, double k) {
  const Eigen::Vector3d d = x1 - x0;
  const double l = d.norm();
  const Eigen::Matrix3d uuT = d * d.transpose() / (l * l);
  const Eigen::Matrix3d H = k * (uuT + std::max(0.0, 1 - l0 / l) * (Eigen::Matrix3d::Identity() - uuT));
  wb::Matrix6d out;
  out << H, -H, -H, H;
  return out;
}

// A chain of 2 particles compressed to half its rest length: 1 - l0/l = -1, so across the
// spring M - dt^2 K has the eigenvalues m - 2 k dt^2 = 0.1 - 2 < 0 (twice).
wb::MeshState compressed(const wb::Scene& scene) {
  wb::MeshState s = wb::rest_state(scene);
  s.q[3] = 0.5;
  return s;
}

}  // namespace

TEST(ProjectedHessian, ClampsTheTransverseFactorOfACompressedSpringAtZero) {
  const Eigen::Vector3d x0(0.1, -0.2, 0.3), x1(0.5, 0.1, 0.0);  // l = 0.5831
  for (double l0 : {0.3, 0.9}) {
    const wb::Matrix6d H = wb::projected_spring_hessian(x0, x1, l0, 70.0);
    EXPECT_LT((H - projected_oracle(x0, x1, l0, 70.0)).norm(), 1e-12) << "l0 = " << l0;
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<wb::Matrix6d>(H).eigenvalues().minCoeff(), -1e-12);
  }
  EXPECT_DOUBLE_EQ(wb::projected_rest_length(x0, x1, 0.3), 0.3);
  EXPECT_DOUBLE_EQ(wb::projected_rest_length(x0, x1, 0.9), (x1 - x0).norm());
}

TEST(ProjectedStiffness, IsTheExactOneWhenStretchedAndNegativeSemidefiniteWhenCompressed) {
  const wb::Mesh cloth = wb::grid_cloth(4, 3, 1.0, 0.7, {200.0, 40.0, 10.0}, 0.5);
  const Eigen::VectorXd q = wb::flatten(cloth.X);
  const Eigen::VectorXd stretched = 1.2 * q, squeezed = 0.6 * q;
  const auto K = [&](const Eigen::VectorXd& x) { return wb::assemble_projected_stiffness(x, cloth.E, cloth.l0, cloth.k); };
  EXPECT_LT(Eigen::MatrixXd(K(stretched) - wb::assemble_stiffness(stretched, cloth.E, cloth.l0, cloth.k)).norm(), 1e-10);
  const Eigen::MatrixXd Ks(K(squeezed));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Eigen::MatrixXd(wb::assemble_stiffness(
                squeezed, cloth.E, cloth.l0, cloth.k))).eigenvalues().maxCoeff(), 1.0)
      << "the exact K of a squeezed cloth should have positive eigenvalues";
  EXPECT_LT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Ks).eigenvalues().maxCoeff(), 1e-9);
}

TEST(Simulation, MassProportionalDampingSlowsAFreeFallByOnePlusDtAlpha) {
  // a free mesh falls as one body (translations are in K's null space): per step
  // v+ = (v + dt g) / (1 + dt alpha), the damping force -alpha M v taken implicitly
  const double dt = 0.02, alpha = 3.0;
  wb::Simulation sim(wb::Scene(wb::grid_cloth(3, 3, 1.0, 1.0, {100.0, 30.0, 0.0}, 0.2),
                               Eigen::VectorXi(0), g, dt, alpha));
  wb::MeshState s = wb::rest_state(sim.scene());
  double vz = 0, z = 0;
  for (int n = 0; n < 25; ++n) {
    s = sim.step(s);
    vz = (vz + dt * g.z()) / (1 + dt * alpha);
    z += dt * vz;
  }
  for (Eigen::Index i = 0; i < 9; ++i) {
    EXPECT_NEAR(s.v[3 * i + 2], vz, 1e-12) << "vertex " << i;
    EXPECT_NEAR(s.q[3 * i + 2], z, 1e-12) << "vertex " << i;
  }
}

TEST(Simulation, RefusesNegativeDamping) {
  EXPECT_THROW(wb::Scene(wb::chain(3, 0.5, 40.0, 0.2), Eigen::VectorXi(0), g, 0.01, -1.0),
               std::invalid_argument);
}

TEST(Simulation, ReportsAnIndefiniteStepWithItsStepPivotAndCures) {
  wb::Simulation sim(wb::Scene(wb::chain(2, 1.0, 100.0, 0.1), Eigen::VectorXi(0), g, 0.1, 0.0,
                               wb::Hessian::exact));
  try {
    sim.step(compressed(sim.scene()));
    FAIL() << "a compressed stiff spring at dt = 0.1 must make M - dt^2 K indefinite";
  } catch (const wb::IndefiniteStep& e) {
    EXPECT_EQ(e.step(), 1);
    // the first pivot of a transverse coordinate is its diagonal m + dt^2 k (1 - l0/l) = m - k dt^2
    EXPECT_NEAR(e.pivots().smallest, 0.1 - 1.0, 1e-9);
    EXPECT_EQ(e.pivots().negative, 2);
    const std::string what = e.what();
    EXPECT_NE(what.find("stopped before step 1 (dt = 0.1): M - dt^2 K is indefinite: 2 negative "
                        "pivots in D of its LDL^T factorisation, the smallest -0.9"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("Cures: a smaller dt"), std::string::npos) << what;
    EXPECT_NE(what.find("1 - l0/l clamped at 0"), std::string::npos) << what;
  }
}

TEST(Simulation, TakesThatStepWithTheProjectedHessian) {
  wb::Simulation sim(wb::Scene(wb::chain(2, 1.0, 100.0, 0.1), Eigen::VectorXi(0), g, 0.1, 0.0,
                               wb::Hessian::projected));
  const wb::MeshState s = sim.step(compressed(sim.scene()));
  EXPECT_GT(s.q[3] - s.q[0], 0.5) << "the compressed spring pushes its ends apart";
}

TEST(StepMatrixPivots, SingularAndIndefiniteMatricesAreNotPositiveDefinite) {
  Eigen::SparseMatrix<double> A(2, 2);
  A.insert(0, 0) = 1.0;
  A.insert(1, 1) = 1e-16;
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  const wb::StepMatrixPivots p = wb::step_matrix_pivots(ldlt);
  EXPECT_FALSE(p.positive_definite());
  EXPECT_NE(p.describe("A").find("A is singular to working precision"), std::string::npos);
}
