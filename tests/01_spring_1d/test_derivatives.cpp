// Chapter 1, derivatives: the force is minus the slope of V (eq. 1.4), the stiffness is the
// slope of the force (eq. 1.5). Checked against central finite differences and closed forms.
#include "compare.h"
#include "finite_difference.h"
#include "graded.h"
#include "same_answer.h"
#include "spring_1d.h"

using wb::test::agree_rel;
using wb::test::central_difference;
using wb::test::near_rel;
using wb::test::same_answer_twice;

namespace {
// Independent of the student's V: the potential written in the test itself.
double hooke_potential(double k, double q) { return 0.5 * k * q * q; }
}  // namespace

WB_TEST(Force, IsMinusTheDerivativeOfThePotential, 2, "force") {
  const double k = 4.5;
  const wb::Spring1D s(1.5, k);
  for (double q : {-2.0, -0.1, 0.0, 0.6, 2.5}) {
    const double dVdq = central_difference([&](double x) { return hooke_potential(k, x); }, q);
    EXPECT_TRUE(near_rel("f(q = " + wb::test::fmt(q) + ") = -dV/dq with k = 4.5", -dVdq,
                         wb::force(s, q), 1e-8, 1e-6,
                         "the force is MINUS the derivative of V: it pulls back to q = 0"));
  }
}

WB_TEST(Force, PullsTowardsRest, 1, "force") {
  const wb::Spring1D s(1.0, 2.0);
  EXPECT_TRUE(same_answer_twice("f(q = 1.5) with k = 2, called twice", wb::force(s, 1.5),
                                wb::force(s, 1.5)));
  EXPECT_LT(wb::force(s, 1.5), 0.0) << "a stretched spring (q = 1.5 > 0) must pull back (f < 0)";
  EXPECT_GT(wb::force(s, -1.5), 0.0) << "a compressed spring (q = -1.5) must push out (f > 0)";
  EXPECT_TRUE(near_rel("f(q = 0)", 0.0, wb::force(s, 0.0), 1e-15, 1e-12,
                       "no force at the rest position"));
}

WB_TEST(Stiffness, IsTheDerivativeOfTheForce, 2, "stiffness") {
  const double k = 4.5;
  const wb::Spring1D s(1.5, k);
  EXPECT_TRUE(same_answer_twice("K(q = 2) with k = 4.5, called twice", wb::stiffness(s, 2.0),
                                wb::stiffness(s, 2.0)));
  EXPECT_TRUE(agree_rel("K(q = 2) against K(q = -1) with k = 4.5 (the same at every q)",
                       wb::stiffness(s, -1.0), wb::stiffness(s, 2.0), 1e-12, 1e-6,
                       "Hooke's force is linear, so its derivative K is one constant: a K that "
                       "changes with q (sign and all) is the force -k q itself, not its slope"));
  const wb::Spring1D other(3.0, 0.8);
  wb::test::expect_answers_in_a_row(
      "K(q = 2) = -k", "the spring m = 1.5, k = 4.5", Eigen::MatrixXd::Constant(1, 1, -4.5),
      [&] { return wb::stiffness(s, 2.0); }, "the spring m = 3, k = 0.8",
      Eigen::MatrixXd::Constant(1, 1, -0.8), [&] { return wb::stiffness(other, 2.0); }, 1e-12,
      "K = df/dq = -k, the stiffness of the spring it is given");
  for (double q : {-1.0, 0.0, 2.0}) {
    const double dfdq = central_difference([&](double x) { return -k * x; }, q);
    EXPECT_TRUE(near_rel("K(q = " + wb::test::fmt(q) + ") = df/dq with k = 4.5", dfdq,
                         wb::stiffness(s, q), 1e-8, 1e-6,
                         "K = df/dq = -d2V/dq2 = -k: note the minus sign (the article's K)"));
  }
}

WB_TEST(Stiffness, IsMinusTheSecondDerivativeOfThePotential, 1, "stiffness") {
  const double k = 0.8;
  const wb::Spring1D s(3.0, k);
  const double h = 1e-4, q = 0.3;
  const double d2V = (hooke_potential(k, q + h) - 2 * hooke_potential(k, q) +
                      hooke_potential(k, q - h)) / (h * h);
  EXPECT_TRUE(near_rel("K(q = 0.3) = -d2V/dq2 with k = 0.8", -d2V, wb::stiffness(s, q), 1e-6,
                       1e-6, "the stiffness is k with a minus sign, and not the mass"));
}
