// Chapter 2, the first-order system A ydot = f(y) in the state y = (v, q): the matrix A
// (eq. 2.2) and the right-hand side f(y) = B y (eq. 2.3). Oracles: closed forms written here,
// chapter 1's force (linked from the reference), and finite differences.
#include "compare.h"
#include "finite_difference.h"
#include "graded.h"
#include "same_answer.h"
#include "phase_space.h"

using wb::test::fmt;
using wb::test::matrices_agree;
using wb::test::matrices_near;
using wb::test::near_rel;
using wb::test::same_answer_twice;

namespace {

const char* kVelocityFirst = "y is (v, q): velocity first, so y[0] = v and y[1] = q";

std::string state(const Eigen::Vector2d& y) {
  return "y = (v, q) = (" + fmt(y[0]) + ", " + fmt(y[1]) + ")";
}

}  // namespace

WB_TEST(PhaseMatrix, IsDiagonalWithTheMassOnTheVelocityRow, 2, "phase_matrix") {
  const double m = 2.5;
  EXPECT_TRUE(same_answer_twice("A for m = 2.5, k = 7, called twice", wb::phase_matrix({m, 7.0}),
                                wb::phase_matrix({m, 7.0})));
  wb::test::expect_answers_in_a_row(
      "A", "m = 2.5, k = 7", Eigen::Vector2d(m, 1.0).asDiagonal().toDenseMatrix(),
      [&] { return wb::phase_matrix({m, 7.0}); }, "m = 0.8, k = 7",
      Eigen::Vector2d(0.8, 1.0).asDiagonal().toDenseMatrix(),
      [] { return wb::phase_matrix({0.8, 7.0}); }, 1e-15,
      "A = diag(m, 1) with the mass of the spring it is given");
  for (double k : {7.0, 0.3}) {
    Eigen::Matrix2d A;
    A << m, 0.0, 0.0, 1.0;
    EXPECT_TRUE(matrices_near("A for m = 2.5, k = " + fmt(k), A, wb::phase_matrix({m, k}), 1e-15,
                              "A = diag(m, 1): the mass multiplies vdot, and " +
                                  std::string(kVelocityFirst) +
                                  ", so m is the top-left entry; k does not appear in A"));
  }
}

WB_TEST(PhaseRhs, IsTheSpringForceThenTheVelocity, 2, "phase_rhs") {
  const wb::Spring1D s(1.5, 6.0);
  EXPECT_TRUE(same_answer_twice("f(y) at y = (v, q) = (-0.7, 1.3), called twice",
                                wb::phase_rhs(s, Eigen::Vector2d(-0.7, 1.3)),
                                wb::phase_rhs(s, Eigen::Vector2d(-0.7, 1.3))));
  for (const Eigen::Vector2d& y : {Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(2.0, 0.0),
                                  Eigen::Vector2d(-0.7, 1.3), Eigen::Vector2d(3.0, -2.5)}) {
    const Eigen::Vector2d f = wb::phase_rhs(s, y);
    const double v = y[0], q = y[1];
    EXPECT_TRUE(near_rel("f(y)[0] at " + state(y) + " (m = 1.5, k = 6): chapter 1's force(q)",
                         wb::force(s, q), f[0], 1e-14, 1.0,
                         "the first row of A ydot = f(y) is m vdot = -k q: f[0] = -k q, read at "
                         "q = y[1]; " + std::string(kVelocityFirst)));
    EXPECT_TRUE(near_rel("f(y)[1] at " + state(y) + " (m = 1.5, k = 6)", v, f[1], 1e-14, 1.0,
                         "the second row is qdot = v: f[1] = v = y[0], with no mass or "
                         "stiffness in it"));
  }
}

WB_TEST(PhaseRhs, IsTheLinearMapB, 2, "phase_rhs") {
  const double m = 0.8, k = 3.5;
  const wb::Spring1D s(m, k);
  Eigen::Matrix2d B;
  B << 0.0, -k, 1.0, 0.0;
  const auto f = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
    return wb::phase_rhs(s, Eigen::Vector2d(y));
  };
  EXPECT_TRUE(matrices_near("f(0) for m = 0.8, k = 3.5", Eigen::Vector2d::Zero(),
                            wb::phase_rhs(s, Eigen::Vector2d::Zero()), 1e-15,
                            "at rest (v = 0, q = 0) there is neither force nor motion"));
  EXPECT_TRUE(matrices_near("Jacobian df/dy (central differences) for k = 3.5", B,
                            wb::test::central_jacobian(f, Eigen::Vector2d(0.4, -1.1)), 1e-8,
                            "f(y) = B y with B = [[0, -k], [1, 0]] in the order (v, q); the mass "
                            "is in A, not in f"));
  const Eigen::Vector2d y1(1.0, -2.0), y2(-0.5, 0.25);
  EXPECT_TRUE(matrices_agree("f(2 y1 - 3 y2) against 2 f(y1) - 3 f(y2)",
                            2 * wb::phase_rhs(s, y1) - 3 * wb::phase_rhs(s, y2),
                            wb::phase_rhs(s, 2 * y1 - 3 * y2), 1e-13,
                            "f is linear in y: no constant term, no squares"));
}
