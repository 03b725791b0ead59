// Chapter 3, symplectic Euler (eq. 3.11): kick v+ from q, then drift q+ with v+. On the spring
// it keeps the modified energy 1/2 (m v^2 + k q^2 - h k q v) exactly (eq. 3.12), its one-step
// map has determinant 1, it is bounded for z = h w < 2 and grows for z > 2 (eq. 3.13); its
// global error is first order, on the spring and on a nonlinear damped spring.
#include "euler.h"
#include "graded.h"
#include "problems.h"

#include <algorithm>
#include <cmath>

using namespace wb::test;

namespace {
const char* kOrderHint =
    "kick first, v+ = v + dt M^-1 f(q, v), then drift with the NEW velocity, q+ = q + dt v+";

// The quantity symplectic Euler (kick, then drift) keeps exactly on m q'' = -k q with step h.
double modified_energy(double m, double k, double h, double q, double v) {
  return 0.5 * (m * v * v + k * q * q - h * k * q * v);
}
}  // namespace

WB_TEST(SymplecticEuler, KeepsItsModifiedEnergyConstantOver100000Steps, 3,
        "symplectic_euler_step") {
  const double m = 2.5, k = 10.0, w = 2.0;
  const wb::Dynamics d = oscillator(m, k);
  for (double z : {0.1, 1.0}) {
    const double h = z / w;
    wb::State y = state(1.3, -0.4);
    wb::Workspace ws(1);
    const double H0 = modified_energy(m, k, h, 1.3, -0.4);
    double worst = 0;
    long worst_step = 0;
    for (long n = 1; n <= 100000; ++n) {
      wb::symplectic_euler_step(d, h, y, ws);
      const double drift = std::abs(modified_energy(m, k, h, y.q[0], y.v[0]) / H0 - 1);
      if (!(drift <= worst)) {
        worst = drift;
        worst_step = n;
      }
    }
    EXPECT_TRUE(bounded("largest relative drift |H/H0 - 1| over 100000 steps of the modified "
                        "energy H = 1/2 (m v^2 + k q^2 - h k q v), which symplectic Euler keeps "
                        "constant (z = h w = " + fmt(z) + ", m = 2.5, k = 10, h = " + fmt(h) + ")",
                        worst, Order::at_most, 1e-10, 0.0,
                        std::string(kOrderHint) + ". Drifting q before the kick keeps 1/2 (m v^2 "
                        "+ k q^2 + h k q v) instead; and v+ = v + dt f / m: divide the force by "
                        "the mass"))
        << "  (worst at step " << worst_step << " of 100000)";
  }
}

WB_TEST(SymplecticEuler, OneStepMapHasDeterminantOne, 1, "symplectic_euler_step") {
  expect_same_step_twice(wb::symplectic_euler_step, "symplectic Euler");
  const wb::Dynamics d = oscillator(0.5, 4.5);  // w = 3
  for (double z : {0.3, 1.2, 1.9}) {
    const Eigen::Matrix2d S = one_step_matrix([&](wb::State y) {
      wb::Workspace ws(1);
      wb::symplectic_euler_step(d, z / 3, y, ws);
      return y;
    });
    EXPECT_TRUE(near_rel("determinant of symplectic Euler's one-step map, expected 1 (it keeps "
                         "phase-space area; z = " + fmt(z) + ", m = 0.5, k = 4.5)",
                         1.0, S.determinant(), 1e-12, 1.0,
                         "1 + z^2 means q moved with the old velocity (forward Euler)"));
  }
}

WB_TEST(SymplecticEuler, ConvergesWithOrderOneOnTheSpring, 1, "symplectic_euler_step") {
  expect_order_on_the_spring(wb::symplectic_euler_step, "symplectic Euler", 1.0, 2e-3, 4,
                             kOrderHint);
}

WB_TEST(SymplecticEuler, IsBoundedBelowZEqualsTwoAndGrowsAbove, 2, "symplectic_euler_step") {
  const double m = 1.5, k = 6.0, w = 2.0;
  const wb::Dynamics d = oscillator(m, k);
  {
    // Below the bound the modified energy is constant, which keeps the energy between
    // E0 (1 - z/2) / (1 + z/2) and E0 (1 + z/2) / (1 - z/2).
    const double z = 1.99;
    const double bound = (1 + z / 2) / (1 - z / 2);
    wb::State y = state(0.7, 1.1);
    wb::Workspace ws(1);
    const double E0 = oscillator_energy(m, k, y);
    double largest = 1;
    for (long n = 1; n <= 100000; ++n) {
      wb::symplectic_euler_step(d, z / w, y, ws);
      largest = std::max(largest, oscillator_energy(m, k, y) / E0);
      if (!(largest <= bound * (1 + 1e-9))) break;
    }
    EXPECT_TRUE(bounded("largest E/E0 over 100000 steps at z = h w = 1.99, where symplectic "
                        "Euler is stable: at most (1 + z/2) / (1 - z/2) (m = 1.5, k = 6, from "
                        "(q, v) = (0.7, 1.1))",
                        largest, Order::at_most, bound, 1e-9, kOrderHint));
  }
  {
    // Above it the one-step map has an eigenvalue of modulus 1.22 at z = 2.01.
    const double z = 2.01;
    wb::State y = state(0.7, 1.1);
    wb::Workspace ws(1);
    const double E0 = oscillator_energy(m, k, y);
    for (int n = 1; n <= 200; ++n) wb::symplectic_euler_step(d, z / w, y, ws);
    EXPECT_TRUE(bounded("E/E0 after 200 steps at z = h w = 2.01, where symplectic Euler is "
                        "unstable: its energy must grow by more than 1e6 (m = 1.5, k = 6, from "
                        "(q, v) = (0.7, 1.1))",
                        oscillator_energy(m, k, y) / E0, Order::above, 1e6, 0.0, kOrderHint));
  }
}

WB_TEST(SymplecticEuler, ConvergesWithOrderOneOnADampedCubicSpring, 2, "symplectic_euler_step") {
  expect_order_on_the_cubic_spring(wb::symplectic_euler_step, "symplectic Euler", 1.0, 2e-3, 4,
                                   std::string(kOrderHint) + "; the force takes (q^t, v^t)");
}

WB_TEST(SymplecticEuler, KicksEachDegreeOfFreedomWithItsOwnMass, 1, "symplectic_euler_step") {
  expect_each_coordinate_steps_as_its_own_spring(wb::symplectic_euler_step, "symplectic Euler");
  wb::VectorXd m(3), k(3);
  m << 0.5, 2.0, 4.5;
  k << 2.0, 2.0, 0.5;  // w = 2, 1, 1/3
  const wb::Dynamics d = oscillators(m, k);
  const double h = 0.2;
  wb::State y(wb::VectorXd::Constant(3, 0.9), wb::VectorXd::Constant(3, -0.6));
  wb::Workspace ws(3);
  for (int n = 1; n <= 200; ++n) wb::symplectic_euler_step(d, h, y, ws);
  for (Eigen::Index i = 0; i < 3; ++i)
    EXPECT_TRUE(near_rel("modified energy of degree of freedom " + std::to_string(i) + " (m = " +
                             fmt(m[i]) + ", k = " + fmt(k[i]) + ") after 200 steps of h = 0.2",
                         modified_energy(m[i], k[i], h, 0.9, -0.6),
                         modified_energy(m[i], k[i], h, y.q[i], y.v[i]), 1e-11, 1.0,
                         "M^-1 f divides force i by mass i: f.cwiseQuotient(d.m)"));
}
