// Chapter 5, derivatives of the spring's energy: the 6-gradient (eq. 5.5) and the 6x6 Hessian
// (eq. 5.6), against central finite differences of the energy written in the test, and the
// invariants that hold for any spring: forces sum to zero, the Hessian is symmetric, a
// translation of both ends costs nothing (it is in the Hessian's null space), and the gradient
// turns with a rotation. Also gravity's gradient (eq. 5.9).
#include "compare.h"
#include "finite_difference.h"
#include "graded.h"
#include "same_answer.h"
#include "spring_cases.h"
#include "springs_3d.h"

#include <algorithm>
#include <cmath>

using wb::test::fmt;
using wb::test::matrices_agree;
using wb::test::matrices_near;
using wb::test::near_rel;
using wb::test::same_answer_twice;

namespace {

// d2f/dx2 by central second differences of f alone: h_ij = (f(x + h e_i + h e_j) -
// f(x + h e_i - h e_j) - f(x - h e_i + h e_j) + f(x - h e_i - h e_j)) / (4 h^2).
template <class F>
Eigen::MatrixXd central_hessian(F f, const Eigen::VectorXd& x, double h = 1e-4) {
  const Eigen::Index n = x.size();
  Eigen::MatrixXd H(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto at = [&](double si, double sj) {
        Eigen::VectorXd y = x;
        y[i] += si * h;
        y[j] += sj * h;
        return f(y);
      };
      H(i, j) = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4 * h * h);
    }
  return H;
}

Eigen::Matrix<double, 6, 6> rotate_both_ends(const Eigen::Matrix3d& R) {
  Eigen::Matrix<double, 6, 6> R2 = Eigen::Matrix<double, 6, 6>::Zero();
  R2.topLeftCorner<3, 3>() = R;
  R2.bottomRightCorner<3, 3>() = R;
  return R2;
}

const char* kGradientHint =
    "dV/dq = k (l - l0) (-u, u) with u = (x1 - x0) / l: the x0 half has the minus sign";
const char* kHessianHint =
    "d2V/dq2 = [H -H; -H H], H = k (u u^T + (1 - l0/l) (I - u u^T)): both terms, and the "
    "off-diagonal blocks negative";

}  // namespace

WB_TEST(SpringGradient, MatchesCentralFiniteDifferencesOfTheEnergy, 3, "spring_gradient") {
  for (const auto& c : wb::test::spring_cases()) {
    const Eigen::VectorXd q = wb::test::stack(c.x0, c.x1);
    const Eigen::VectorXd fd = wb::test::central_gradient(
        [&](const Eigen::VectorXd& y) { return wb::test::spring_energy_in_test(y, c.l0, c.k); },
        q);
    const Eigen::VectorXd got = wb::spring_gradient(c.x0, c.x1, c.l0, c.k);
    EXPECT_TRUE(matrices_near("dV/dq for the spring " + c.name + " (relative to max|dV/dq|)", fd,
                              got, 1e-6 * std::max(1e-12, fd.cwiseAbs().maxCoeff()) /
                                       std::max(1.0, fd.cwiseAbs().maxCoeff()),
                              kGradientHint));
  }
}

WB_TEST(SpringGradient, GivesForcesThatSumToZero, 1, "spring_gradient") {
  EXPECT_TRUE(same_answer_twice(
      "dV/dq from (0.3, -0.2, 1.1) to (1.4, 0.9, -0.6), l0 = 0.8, k = 40, called twice",
      wb::spring_gradient({0.3, -0.2, 1.1}, {1.4, 0.9, -0.6}, 0.8, 40.0),
      wb::spring_gradient({0.3, -0.2, 1.1}, {1.4, 0.9, -0.6}, 0.8, 40.0)));
  for (const auto& c : wb::test::spring_cases()) {
    const wb::Vector6d g = wb::spring_gradient(c.x0, c.x1, c.l0, c.k);
    EXPECT_TRUE(matrices_near("force on x0 plus force on x1, spring " + c.name,
                              Eigen::Vector3d::Zero(), -(g.head<3>() + g.tail<3>()), 1e-12,
                              "a spring pulls its two ends with equal and opposite forces"));
    const Eigen::Vector3d u = (c.x1 - c.x0).normalized();
    EXPECT_TRUE(matrices_near("force on x1 minus its component along the spring, " + c.name,
                              Eigen::Vector3d::Zero(),
                              g.tail<3>() - g.tail<3>().dot(u) * u, 1e-12,
                              "the force acts along the spring's direction u = (x1 - x0) / l"));
  }
}

WB_TEST(SpringGradient, PullsAStretchedSpringTogetherAndPushesACompressedOneApart, 1,
        "spring_gradient") {
  const Eigen::Vector3d x0(0.0, 1.0, 0.0), x1(0.0, 1.0, 2.0);  // l = 2
  const double k = 5.0;
  const wb::Vector6d stretched = wb::spring_gradient(x0, x1, 1.5, k);
  EXPECT_LT(-stretched[5], 0.0) << "stretched spring (l = 2, l0 = 1.5): the force -dV/dx1 on x1 "
                                   "must point back towards x0 (negative z); got dV/dq = "
                                << stretched.transpose();
  EXPECT_TRUE(near_rel("|force on x1| for l = 2, l0 = 1.5, k = 5", 2.5, stretched.tail<3>().norm(),
                       1e-12, 1.0, "|f| = k |l - l0|"));
  const wb::Vector6d compressed = wb::spring_gradient(x0, x1, 3.0, k);
  EXPECT_GT(-compressed[5], 0.0) << "compressed spring (l = 2, l0 = 3): the force on x1 must push "
                                    "it away from x0; got dV/dq = "
                                 << compressed.transpose();
  EXPECT_TRUE(matrices_near("dV/dq at the rest length l = l0 = 2", wb::Vector6d::Zero(),
                            wb::spring_gradient(x0, x1, 2.0, k), 1e-12,
                            "no force at the rest length"));
}

WB_TEST(SpringGradient, TurnsWithARigidMotion, 1, "spring_gradient") {
  const Eigen::Matrix3d R = wb::test::some_rotation();
  const Eigen::Vector3d t = wb::test::some_translation();
  for (const auto& c : wb::test::spring_cases())
    EXPECT_TRUE(matrices_agree("dV/dq of the rotated, translated spring against R dV/dq, " + c.name,
                              rotate_both_ends(R) * wb::spring_gradient(c.x0, c.x1, c.l0, c.k),
                              wb::spring_gradient(R * c.x0 + t, R * c.x1 + t, c.l0, c.k), 1e-12,
                              kGradientHint));
}

WB_TEST(SpringHessian, MatchesCentralFiniteDifferencesOfTheEnergy, 3, "spring_hessian") {
  for (const auto& c : wb::test::spring_cases()) {
    const Eigen::MatrixXd fd = central_hessian(
        [&](const Eigen::VectorXd& y) { return wb::test::spring_energy_in_test(y, c.l0, c.k); },
        wb::test::stack(c.x0, c.x1));
    const Eigen::MatrixXd got = wb::spring_hessian(c.x0, c.x1, c.l0, c.k);
    EXPECT_TRUE(matrices_near("d2V/dq2 (6x6) for the spring " + c.name +
                                  " (relative to max|entry| = " + fmt(fd.cwiseAbs().maxCoeff()) +
                                  ")",
                              fd, got, 1e-6 * fd.cwiseAbs().maxCoeff() /
                                           std::max(1.0, fd.cwiseAbs().maxCoeff()),
                              kHessianHint));
  }
}

WB_TEST(SpringHessian, IsSymmetric, 1, "spring_hessian") {
  EXPECT_TRUE(same_answer_twice(
      "d2V/dq2 from (0.3, -0.2, 1.1) to (1.4, 0.9, -0.6), l0 = 0.8, k = 40, called twice",
      wb::spring_hessian({0.3, -0.2, 1.1}, {1.4, 0.9, -0.6}, 0.8, 40.0),
      wb::spring_hessian({0.3, -0.2, 1.1}, {1.4, 0.9, -0.6}, 0.8, 40.0)));
  for (const auto& c : wb::test::spring_cases()) {
    const Eigen::MatrixXd H = wb::spring_hessian(c.x0, c.x1, c.l0, c.k);
    EXPECT_TRUE(matrices_agree("transpose of d2V/dq2, spring " + c.name, H, H.transpose(), 1e-12,
                              "second derivatives commute: the Hessian equals its transpose"));
  }
}

WB_TEST(SpringHessian, HasTranslationsInItsNullSpace, 1, "spring_hessian") {
  for (const auto& c : wb::test::spring_cases()) {
    const Eigen::MatrixXd H = wb::spring_hessian(c.x0, c.x1, c.l0, c.k);
    for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                    Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.3, -0.7, 0.2)}) {
      const Eigen::VectorXd t = wb::test::stack(d, d);  // both ends moved by the same d
      EXPECT_TRUE(matrices_near("d2V/dq2 times a translation (d, d) with d = (" + fmt(d[0]) + ", " +
                                    fmt(d[1]) + ", " + fmt(d[2]) + "), spring " + c.name,
                                Eigen::VectorXd::Zero(6), H * t, 1e-12 * c.k,
                                "moving both ends together does not stretch the spring: "
                                "the blocks must be [H -H; -H H]"));
    }
  }
}

WB_TEST(SpringHessian, IsKTimesUUTransposeBlocksAtTheRestLength, 1, "spring_hessian") {
  const Eigen::Vector3d x0(1.0, 0.0, -1.0), u = Eigen::Vector3d(1.0, 2.0, 2.0) / 3.0;
  const double l0 = 0.6, k = 11.0;
  const Eigen::Matrix3d H = k * u * u.transpose();
  Eigen::Matrix<double, 6, 6> expected;
  expected << H, -H, -H, H;
  EXPECT_TRUE(matrices_near("d2V/dq2 at the rest length (l = l0 = 0.6, k = 11)", expected,
                            wb::spring_hessian(x0, x0 + l0 * u, l0, k), 1e-12,
                            "at l = l0 the (1 - l0/l) term vanishes: only k u u^T is left"));
}

WB_TEST(GravityGradient, MatchesCentralFiniteDifferencesOfTheGravityPotential, 2,
        "gravity_gradient") {
  const double m = 0.45;
  const Eigen::Vector3d g(0.8, -1.2, -9.81);
  EXPECT_TRUE(same_answer_twice("dV_g/dx at x = (1.5, -2, 4), m = 0.45, called twice",
                                wb::gravity_gradient({1.5, -2.0, 4.0}, m, g),
                                wb::gravity_gradient({1.5, -2.0, 4.0}, m, g)));
  const Eigen::Vector3d down(0.0, 0.0, -9.81);
  wb::test::expect_answers_in_a_row(
      "dV_g/dx = -m g at x = (1.5, -2, 4)", "m = 0.45, g = (0.8, -1.2, -9.81)",
      Eigen::Vector3d(-0.45 * 0.8, 0.45 * 1.2, 0.45 * 9.81),
      [&] { return wb::gravity_gradient({1.5, -2.0, 4.0}, m, g); }, "m = 1.3, g = (0, 0, -9.81)",
      Eigen::Vector3d(0.0, 0.0, 1.3 * 9.81),
      [&] { return wb::gravity_gradient({1.5, -2.0, 4.0}, 1.3, down); }, 1e-14,
      "dV_g/dx = -m g with the mass and the g it is given");
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.5, -2.0, 4.0)}) {
    const Eigen::VectorXd fd = wb::test::central_gradient(
        [&](const Eigen::VectorXd& y) { return -m * g.dot(y); }, x);
    EXPECT_TRUE(matrices_near("dV_g/dx for m = 0.45, g = (0.8, -1.2, -9.81)", fd,
                              wb::gravity_gradient(x, m, g), 1e-8,
                              "V_g = -m g^T x, so dV_g/dx = -m g: gravity's force m g is minus "
                              "the gradient"));
  }
}
