// Chapter 1, hidden tests: graded like the public ones, shown to students only after the due
// date (Gradescope visibility "after_due_date"), never part of the handout. They check the
// same contract from angles the public tests do not: scaling of V, the exact motion run
// backwards in time, the force as a linear map that ignores the mass, T in proportion to m.
#include "compare.h"
#include "graded.h"
#include "spring_1d.h"

#include <cmath>

using wb::test::agree_rel;
using wb::test::fmt;
using wb::test::near_rel;

WB_TEST(PotentialEnergy, QuadruplesWhenTheStretchDoubles, 1, "potential_energy") {
  const wb::Spring1D s(0.6, 3.7);
  for (double q : {-1.1, 0.3, 2.5}) {
    const double V = wb::potential_energy(s, q);
    EXPECT_TRUE(near_rel("V(2q) / V(q) for q = " + fmt(q) + ", k = 3.7", 4.0,
                         wb::potential_energy(s, 2 * q) / V, 1e-12, 1.0,
                         "V is quadratic in q: V = 1/2 k q^2, not linear and not |q|"));
    EXPECT_TRUE(agree_rel("V(-q) against V(q) for q = " + fmt(q), V,
                         wb::potential_energy(s, -q), 1e-14, 1e-12,
                         "stretching and compressing by the same amount store the same energy"));
  }
}

WB_TEST(ExactSolution, RunsBackwardsInTime, 2, "exact_solution") {
  const double m = 0.8, k = 2.9, q0 = 1.3, v0 = -0.4;
  const wb::Spring1D s(m, k);
  const double w = std::sqrt(k / m), t = -1.7;
  const wb::State1D y = wb::exact_solution(s, {q0, v0}, t);
  EXPECT_TRUE(near_rel("q(t = -1.7), m = 0.8, k = 2.9", q0 * std::cos(w * t) + v0 / w * std::sin(w * t),
                       y.q, 1e-12, 1.0, "the motion is defined for negative t too"));
  EXPECT_TRUE(near_rel("v(t = -1.7)", -q0 * w * std::sin(w * t) + v0 * std::cos(w * t), y.v,
                       1e-12, 1.0, "v(t) = -q0 w sin(w t) + v0 cos(w t)"));
  const wb::State1D back = wb::exact_solution(s, y, -t);
  EXPECT_TRUE(near_rel("q after running 1.7 s back and 1.7 s forward", q0, back.q, 1e-12, 1.0,
                       "the exact motion is reversible: from y(t), going -t returns to y(0)"));
  EXPECT_TRUE(near_rel("v after running back and forward", v0, back.v, 1e-12, 1.0));
}

WB_TEST(Force, IsLinearInTheDisplacementAndIgnoresTheMass, 1, "force") {
  const wb::Spring1D light(0.2, 5.3), heavy(7.0, 5.3);
  const double q1 = 0.45, q2 = -1.8;
  EXPECT_TRUE(agree_rel("f(2 q1 - 3 q2) against 2 f(q1) - 3 f(q2) for k = 5.3",
                       2 * wb::force(light, q1) - 3 * wb::force(light, q2),
                       wb::force(light, 2 * q1 - 3 * q2), 1e-13, 1.0,
                       "Hooke's force -k q is linear in q: no constant, no square"));
  EXPECT_TRUE(agree_rel("f(q = -1.8) for m = 7 against m = 0.2 (k = 5.3)", wb::force(light, q2),
                       wb::force(heavy, q2), 1e-14, 1.0, "the spring's force does not depend on the mass"));
}

WB_TEST(KineticEnergy, IsProportionalToTheMass, 1, "kinetic_energy") {
  const wb::Spring1D a(0.35, 2.0), b(4.2, 2.0);  // 12 times the mass
  for (double qdot : {-2.2, 0.9})
    EXPECT_TRUE(agree_rel("T(qdot = " + fmt(qdot) + ") for m = 4.2 against 12 times m = 0.35",
                         12 * wb::kinetic_energy(a, qdot), wb::kinetic_energy(b, qdot), 1e-13,
                         1e-12, "T = 1/2 m qdot^2 grows with the mass, not with the stiffness"));
}
