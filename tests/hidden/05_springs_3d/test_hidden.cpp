// Chapter 5, hidden tests: graded like the public ones, shown to students only after the due
// date, never part of the handout. Other angles on the same contract: the length scales with
// the points, the energy is even in the strain, the gradient integrates back to the energy
// (a line integral by Gauss-Legendre), and the Hessian's eigenvalues are 2k, 2k (1 - l0/l)
// twice and 0 three times.
#include "compare.h"
#include "graded.h"
#include "../../05_springs_3d/spring_cases.h"
#include "springs_3d.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

using wb::test::agree_rel;
using wb::test::fmt;
using wb::test::matrices_agree;
using wb::test::matrices_near;
using wb::test::near_rel;

WB_TEST(SpringLength, ScalesWithThePointsAndObeysTheTriangleInequality, 1, "spring_length") {
  const Eigen::Vector3d a(0.4, -1.3, 2.2), b(-0.9, 0.6, -0.5), c(1.7, 0.2, 0.8);
  for (double s : {-2.5, 0.3})
    EXPECT_TRUE(agree_rel("l(s a, s b) against |s| l(a, b) for s = " + fmt(s),
                         std::abs(s) * wb::spring_length(a, b), wb::spring_length(s * a, s * b),
                         1e-14, 1e-12, "the length is a norm of x1 - x0: every coordinate counts"));
  EXPECT_LE(wb::spring_length(a, c), wb::spring_length(a, b) + wb::spring_length(b, c) + 1e-14)
      << "the length must obey the triangle inequality l(a, c) <= l(a, b) + l(b, c)";
}

WB_TEST(SpringPotentialEnergy, IsEvenInTheStrain, 1, "spring_potential_energy") {
  const double l0 = 1.6, k = 13.0;
  const Eigen::Vector3d x0(-0.3, 0.8, 0.1), u = Eigen::Vector3d(2.0, 3.0, -6.0) / 7.0;
  for (double d : {0.25, 0.9}) {
    const double longer = wb::spring_potential_energy(x0, x0 + (l0 + d) * u, l0, k);
    const double shorter = wb::spring_potential_energy(x0, x0 + (l0 - d) * u, l0, k);
    EXPECT_TRUE(agree_rel("V at l = l0 + " + fmt(d) + " against l = l0 - " + fmt(d) +
                             " (l0 = 1.6, k = 13)", longer, shorter, 1e-12, 1e-12,
                         "V = k/2 (l - l0)^2 depends on the strain l - l0 squared"));
    EXPECT_TRUE(near_rel("V at l = l0 + " + fmt(d), 0.5 * k * d * d, longer, 1e-12, 1e-12,
                         "V = k/2 (l - l0)^2, with the factor 1/2"));
  }
}

WB_TEST(SpringGradient, IntegratesAlongAPathToTheChangeOfEnergy, 2, "spring_gradient") {
  // V(q_b) - V(q_a) = int_0^1 grad V(q_a + s (q_b - q_a)) . (q_b - q_a) ds, by 5-point
  // Gauss-Legendre on 40 panels; V written in the test.
  const double l0 = 0.7, k = 21.0;
  const Eigen::VectorXd qa = wb::test::stack({0.1, 0.2, -0.3}, {1.2, -0.4, 0.5});
  const Eigen::VectorXd qb = wb::test::stack({-0.6, 0.9, 0.4}, {0.3, 0.1, 1.6});
  const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                       0.9061798459386640};
  const double wt[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                        0.4786286704993665, 0.2369268850561891};
  const int panels = 40;
  double work = 0;
  for (int p = 0; p < panels; ++p)
    for (int i = 0; i < 5; ++i) {
      const double s = (p + 0.5 + 0.5 * x[i]) / panels;
      const Eigen::VectorXd q = qa + s * (qb - qa);
      const wb::Vector6d g = wb::spring_gradient(q.segment<3>(0), q.segment<3>(3), l0, k);
      work += 0.5 * wt[i] / panels * g.dot(qb - qa);
    }
  EXPECT_TRUE(near_rel("line integral of dV/dq from q_a to q_b (l0 = 0.7, k = 21)",
                       wb::test::spring_energy_in_test(qb, l0, k) -
                           wb::test::spring_energy_in_test(qa, l0, k),
                       work, 1e-10, 1.0,
                       "dV/dq = k (l - l0) (-u, u): the gradient of V, whose integral along any "
                       "path is the change of V"));
}

WB_TEST(SpringHessian, HasEigenvaluesTwoKTwiceKTimesOneMinusL0OverLAndZero, 2, "spring_hessian") {
  for (const auto& c : wb::test::spring_cases()) {
    const double l = (c.x1 - c.x0).norm();
    const Eigen::MatrixXd H = wb::spring_hessian(c.x0, c.x1, c.l0, c.k);
    const Eigen::MatrixXd Hs = 0.5 * (H + H.transpose());
    Eigen::VectorXd got = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Hs).eigenvalues();
    Eigen::VectorXd expected(6);
    const double t = 2 * c.k * (1 - c.l0 / l);
    expected << 0.0, 0.0, 0.0, t, t, 2 * c.k;
    std::sort(expected.data(), expected.data() + 6);
    EXPECT_TRUE(matrices_near("sorted eigenvalues of d2V/dq2, spring " + c.name, expected, got,
                              1e-10,
                              "along the spring (-u, u) the stiffness is 2k; across it the "
                              "geometric term gives 2k (1 - l0/l), twice; translations cost 0"));
  }
}

WB_TEST(GravityGradient, IsTheSameEverywhereAndScalesWithTheMass, 1, "gravity_gradient") {
  const Eigen::Vector3d g(-0.4, 0.7, -9.6);
  const Eigen::Vector3d here(0.0, 1.0, 2.0), there(-5.0, 3.5, -8.0);
  EXPECT_TRUE(matrices_agree("dV_g/dx at (-5, 3.5, -8) against (0, 1, 2), m = 1.3",
                            wb::gravity_gradient(here, 1.3, g), wb::gravity_gradient(there, 1.3, g),
                            1e-14, "V_g = -m g^T x is linear in x: its gradient is constant"));
  EXPECT_TRUE(matrices_agree("dV_g/dx for m = 3.9 against 3 times m = 1.3",
                            3 * wb::gravity_gradient(here, 1.3, g),
                            wb::gravity_gradient(here, 3.9, g), 1e-13,
                            "the weight m g is proportional to the mass"));
}
