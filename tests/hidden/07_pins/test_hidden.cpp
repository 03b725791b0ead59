// Chapter 7, hidden tests: graded like the public ones, shown to students only after the due
// date, never part of the handout. Other angles on the same contract: the two extreme pin sets
// (none, all), b and q = P^T q^ + b as linear maps, and the reduced step with no pins (the full
// implicit step, solved densely here) and with garbage velocities at the pins (which the
// reduced system never sees).
#include "assembly.h"
#include "compare.h"
#include "graded.h"
#include "pins.h"
#include "../../07_pins/pins_in_test.h"

#include <Eigen/Dense>

#include <cmath>

using wb::test::fmt;
using wb::test::matrices_agree;
using wb::test::matrices_near;

namespace {
Eigen::VectorXd wavy(int size, double phase) {
  Eigen::VectorXd x(size);
  for (int i = 0; i < size; ++i) x[i] = std::sin(0.7 * i + phase) * (1.0 + 0.1 * i);
  return x;
}
}  // namespace

WB_TEST(SelectionMatrix, IsTheIdentityWithoutPinsAndEmptyWithAllPinned, 1, "selection_matrix") {
  const Eigen::SparseMatrix<double> none = wb::selection_matrix(4, Eigen::VectorXi());
  EXPECT_TRUE(matrices_near("P for 4 vertices, none pinned", Eigen::MatrixXd::Identity(12, 12),
                            Eigen::MatrixXd(none), 0.0,
                            "with nothing pinned every coordinate is free: P = I"));
  Eigen::VectorXi all(3);
  all << 2, 0, 1;
  const Eigen::SparseMatrix<double> every = wb::selection_matrix(3, all);
  EXPECT_EQ(every.rows(), 0) << "with every vertex pinned P has no rows (0 x 9)";
  EXPECT_EQ(every.cols(), 9) << "P always has one column per coordinate of q (3n = 9)";
}

WB_TEST(PinnedPositions, IsALinearProjection, 1, "pinned_positions") {
  Eigen::VectorXi pinned(2);
  pinned << 4, 1;
  const Eigen::SparseMatrix<double> P = wb::test::selection_in_test(5, pinned);
  const Eigen::VectorXd q1 = wavy(15, 0.2), q2 = wavy(15, 1.9);
  const Eigen::VectorXd b1 = wb::pinned_positions(q1, P);
  EXPECT_TRUE(matrices_agree("b(b(q)): b of the pinned positions themselves", b1,
                            wb::pinned_positions(b1, P), 1e-14,
                            "b keeps the pinned coordinates and zeroes the free ones: doing it "
                            "twice changes nothing"));
  EXPECT_TRUE(matrices_agree("b(q1 - 2.5 q2) against b(q1) - 2.5 b(q2)",
                            b1 - 2.5 * wb::pinned_positions(q2, P),
                            wb::pinned_positions(q1 - 2.5 * q2, P), 1e-13,
                            "b = q - P^T P q is linear in q"));
}

WB_TEST(FullCoordinates, MovesOnlyWithTheFreeCoordinates, 1, "full_coordinates") {
  Eigen::VectorXi pinned(1);
  pinned << 2;
  const Eigen::SparseMatrix<double> P = wb::test::selection_in_test(4, pinned);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(12);  // vertex 2 held at (0.4, -1.2, 2.5)
  b.segment<3>(6) << 0.4, -1.2, 2.5;
  const Eigen::VectorXd a = wavy(9, 0.3), c = wavy(9, 2.4);
  EXPECT_TRUE(matrices_near("q(a) - q(c) against P^T (a - c) (4 vertices, vertex 2 pinned)",
                            P.transpose() * (a - c),
                            wb::full_coordinates(a, P, b) - wb::full_coordinates(c, P, b), 1e-13,
                            "q = P^T q^ + b: the free coordinates come from q^, b is added as it is"));
  EXPECT_TRUE(matrices_near("q of q^ = 0: the pinned positions alone", b,
                            wb::full_coordinates(Eigen::VectorXd::Zero(9), P, b), 1e-14,
                            "with q^ = 0 only b is left"));
}

WB_TEST(ReducedStep, IsTheFullImplicitStepWithoutPinsAndIgnoresPinnedVelocities, 2, "reduced_step") {
  const wb::Mesh cloth = wb::grid_cloth(3, 3, 1.0, 1.0, {300.0, 80.0, 15.0}, 0.4);
  const int n = 9;
  Eigen::VectorXd q = wb::flatten(cloth.X) + 0.04 * wavy(3 * n, 0.1);
  const Eigen::VectorXd v = wavy(3 * n, 1.3);
  const Eigen::VectorXd f = wb::assemble_forces(q, cloth.E, cloth.l0, cloth.k);
  const Eigen::SparseMatrix<double> K = wb::assemble_stiffness(q, cloth.E, cloth.l0, cloth.k);
  const Eigen::SparseMatrix<double> M = wb::mass_matrix(cloth.m);
  const double dt = 0.04;
  const Eigen::MatrixXd A = Eigen::MatrixXd(M) - dt * dt * Eigen::MatrixXd(K);
  const Eigen::VectorXd v_full = A.fullPivLu().solve(M * v + dt * f);
  const wb::MeshState unpinned =
      wb::reduced_step(q, v, M, K, f, wb::test::selection_in_test(n, Eigen::VectorXi()), dt);
  EXPECT_TRUE(matrices_near("v+ with no pins (P = I) against (M - dt^2 K)^-1 (M v + dt f), "
                            "3 x 3 cloth, dt = 0.04", v_full, unpinned.v, 1e-10,
                            "with P = I the reduced step is chapter 6's step"));
  Eigen::VectorXi pinned(2);
  pinned << 0, 8;
  const Eigen::SparseMatrix<double> P = wb::test::selection_in_test(n, pinned);
  Eigen::VectorXd v_rest = v;
  for (int c : wb::test::coordinates(n, pinned, false)) v_rest[c] = 0;
  const wb::MeshState clean = wb::reduced_step(q, v_rest, M, K, f, P, dt);
  const wb::MeshState dirty = wb::reduced_step(q, v, M, K, f, P, dt);
  EXPECT_TRUE(matrices_agree("v+ with non-zero velocities at the pins against zero ones "
                            "(vertices 0 and 8 pinned)", clean.v, dirty.v, 1e-10,
                            "the reduced system sees P M v only: a pinned coordinate's velocity "
                            "never enters, and v+ = P^T v^ is zero there"));
}
