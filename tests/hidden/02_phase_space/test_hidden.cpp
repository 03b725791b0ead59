// Chapter 2, hidden tests: graded like the public ones, shown to students only after the due
// date, never part of the handout. Other angles on the same contract: H as a quadratic form
// (the parallelogram law), the symmetries of f and of the level-set parametrisation, and the
// field's dependence on k/m alone with zero divergence (the flow keeps phase-space area).
#include "compare.h"
#include "finite_difference.h"
#include "graded.h"
#include "phase_space.h"

#include <cmath>

using wb::test::agree_rel;
using wb::test::fmt;
using wb::test::matrices_agree;
using wb::test::matrices_near;
using wb::test::near;
using wb::test::near_rel;

WB_TEST(TotalEnergy, ObeysTheParallelogramLawOfAQuadraticForm, 1, "total_energy") {
  const wb::Spring1D s(0.7, 5.5);
  const Eigen::Vector2d y1(1.3, -0.4), y2(-0.6, 2.2);
  const double lhs = wb::total_energy(s, y1 + y2) + wb::total_energy(s, y1 - y2);
  const double rhs = 2 * wb::total_energy(s, y1) + 2 * wb::total_energy(s, y2);
  EXPECT_TRUE(agree_rel("H(y1 + y2) + H(y1 - y2) against 2 H(y1) + 2 H(y2) (m = 0.7, k = 5.5)",
                       rhs, lhs, 1e-13, 1.0,
                       "H = 1/2 m v^2 + 1/2 k q^2 is a quadratic form: no linear term, no |.|"));
  EXPECT_TRUE(near_rel("H at y = (v, q) = (2, 0), all kinetic (m = 0.7)", 0.5 * 0.7 * 4.0,
                       wb::total_energy(s, Eigen::Vector2d(2.0, 0.0)), 1e-14, 1.0,
                       "y[0] is the velocity: H(v, 0) = 1/2 m v^2"));
}

WB_TEST(PhaseRhs, IsOddAndDoesNotDependOnTheMass, 1, "phase_rhs") {
  const wb::Spring1D light(0.3, 2.4), heavy(5.0, 2.4);
  for (const Eigen::Vector2d& y : {Eigen::Vector2d(0.9, -1.7), Eigen::Vector2d(-2.5, 0.35)}) {
    const std::string at = "y = (" + fmt(y[0]) + ", " + fmt(y[1]) + ")";
    EXPECT_TRUE(matrices_agree("f(-y) against -f(y) at " + at + " (k = 2.4)",
                              -wb::phase_rhs(light, y), wb::phase_rhs(light, -y), 1e-14,
                              "f(y) = B y is linear: no constant term"));
    EXPECT_TRUE(matrices_agree("f(y) for m = 5 against m = 0.3 at " + at + " (k = 2.4)",
                              wb::phase_rhs(light, y), wb::phase_rhs(heavy, y), 1e-14,
                              "the mass belongs to A, not to f: f = (-k q, v)"));
  }
}

WB_TEST(PhaseMatrix, ScalesTheVelocityRowOnly, 1, "phase_matrix") {
  for (double m : {0.45, 6.0}) {
    const Eigen::Matrix2d A = wb::phase_matrix({m, 1.7});
    const Eigen::Vector2d ydot(-0.8, 3.1);
    EXPECT_TRUE(matrices_near("A ydot for ydot = (vdot, qdot) = (-0.8, 3.1), m = " + fmt(m),
                              Eigen::Vector2d(m * -0.8, 3.1), A * ydot, 1e-14,
                              "A multiplies vdot (the first entry) by m and leaves qdot alone"));
  }
}

WB_TEST(VectorField, DependsOnKOverMOnlyAndHasZeroDivergence, 2, "vector_field") {
  const wb::Spring1D a(0.5, 2.0), b(3.0, 12.0);  // the same k/m = 4
  const auto field = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
    return wb::vector_field(a, Eigen::Vector2d(y));
  };
  for (const Eigen::Vector2d& y : {Eigen::Vector2d(1.1, -0.6), Eigen::Vector2d(-0.3, 2.4)}) {
    const std::string at = "y = (" + fmt(y[0]) + ", " + fmt(y[1]) + ")";
    EXPECT_TRUE(matrices_agree("ydot for m = 3, k = 12 against m = 0.5, k = 2 at " + at,
                              wb::vector_field(a, y), wb::vector_field(b, y), 1e-13,
                              "ydot = (-k q / m, v) depends on k/m only"));
    const Eigen::MatrixXd J = wb::test::central_jacobian(field, y);
    EXPECT_TRUE(near("divergence d(vdot)/dv + d(qdot)/dq at " + at + " (m = 0.5, k = 2)", 0.0,
                     J.trace(), 1e-8,
                     "the spring's flow keeps phase-space area: vdot does not depend on v, "
                     "qdot does not depend on q"));
  }
}

WB_TEST(LevelSet, IsPeriodicAndMirroredInTheta, 2, "level_set_point") {
  const wb::Spring1D s(1.9, 0.65);
  const double E = 3.3;
  for (double theta : {0.35, 2.0, 4.4}) {
    const Eigen::Vector2d y = wb::level_set_point(s, E, theta);
    EXPECT_TRUE(matrices_agree("point at theta + 2 pi against theta = " + fmt(theta),
                              y, wb::level_set_point(s, E, theta + 2 * M_PI), 1e-12,
                              "theta is a phase: period 2 pi"));
    const Eigen::Vector2d mirrored = wb::level_set_point(s, E, -theta);
    EXPECT_TRUE(matrices_agree("point at -theta against theta = " + fmt(theta) +
                                  " with v negated (m = 1.9, k = 0.65, E = 3.3)",
                              Eigen::Vector2d(-y[0], y[1]), mirrored, 1e-12,
                              "q = sqrt(2E/k) cos(theta) is even in theta, v = -sqrt(2E/m) "
                              "sin(theta) is odd"));
  }
}
