// Chapter 1, energies: T (eq. 1.2) and V (eq. 1.3). Masses and stiffnesses differ from 1 so
// that a formula which forgets m or k, or the factor 1/2, cannot pass by accident.
#include "compare.h"
#include "graded.h"
#include "same_answer.h"
#include "spring_1d.h"

#include <gsl/gsl_integration.h>

#include <cmath>

using wb::test::agree_rel;
using wb::test::near_rel;
using wb::test::same_answer_twice;

WB_TEST(KineticEnergy, IsHalfMassTimesVelocitySquared, 2, "kinetic_energy") {
  const wb::Spring1D s(2.5, 7.0);
  EXPECT_TRUE(same_answer_twice("T(qdot = -3) with m = 2.5, called twice",
                                wb::kinetic_energy(s, -3.0), wb::kinetic_energy(s, -3.0)));
  for (double qdot : {-3.0, -0.5, 0.0, 1.0, 4.0})
    EXPECT_TRUE(near_rel("T(qdot = " + wb::test::fmt(qdot) + ") with m = 2.5",
                         0.5 * 2.5 * qdot * qdot, wb::kinetic_energy(s, qdot), 1e-14, 1e-12,
                         "T = 1/2 m qdot^2: check the factor 1/2, the mass and the square"));
}

WB_TEST(KineticEnergy, DoesNotDependOnTheStiffness, 1, "kinetic_energy") {
  const wb::Spring1D soft(3.0, 0.1), stiff(3.0, 100.0);
  EXPECT_TRUE(agree_rel("T(qdot = 2) for k = 100 against k = 0.1", wb::kinetic_energy(soft, 2.0),
                       wb::kinetic_energy(stiff, 2.0), 1e-14, 1e-12,
                       "kinetic energy depends on m and qdot only"));
}

// The potential is the negative of the work done by Hooke's force f = -k x (the chapter's
// derivation): V(q) = -int_0^q (-k x) dx, integrated numerically by GSL's QAG rule.
WB_TEST(PotentialEnergy, IsTheWorkDoneAgainstHookesForce, 2, "potential_energy") {
  const double k = 7.0;
  const wb::Spring1D s(2.5, k);
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(100);
  for (double q : {-2.0, -0.3, 0.0, 0.7, 3.0}) {
    gsl_function hooke;
    hooke.function = [](double x, void* kp) { return *static_cast<double*>(kp) * x; };
    hooke.params = const_cast<double*>(&k);
    double work = 0, err = 0;
    gsl_integration_qag(&hooke, 0.0, q, 1e-14, 1e-13, 100, GSL_INTEG_GAUSS21, w, &work, &err);
    EXPECT_TRUE(near_rel("V(q = " + wb::test::fmt(q) + ") with k = 7", work,
                         wb::potential_energy(s, q), 1e-12, 1e-12,
                         "V = 1/2 k q^2 (is the factor 1/2 there? is it k, not m?)"));
  }
  gsl_integration_workspace_free(w);
}

WB_TEST(PotentialEnergy, IsZeroAtRestAndEvenInQ, 1, "potential_energy") {
  const wb::Spring1D s(0.5, 3.0);
  EXPECT_TRUE(same_answer_twice("V(q = -1.5) with k = 3, called twice",
                                wb::potential_energy(s, -1.5), wb::potential_energy(s, -1.5)));
  EXPECT_TRUE(near_rel("V at rest (q = 0)", 0.0, wb::potential_energy(s, 0.0), 1e-15));
  for (double q : {0.25, 1.0, 5.0})
    EXPECT_TRUE(agree_rel("V(-q) against V(q) for q = " + wb::test::fmt(q),
                         wb::potential_energy(s, q), wb::potential_energy(s, -q), 1e-14, 1e-12,
                         "a stretched and a compressed spring store the same energy"));
  EXPECT_GT(wb::potential_energy(s, 1.0), 0.0) << "V must be positive away from rest";
}
