// Chapter 4, the classical Runge-Kutta method (eq. 4.3). On the harmonic oscillator one step
// multiplies the energy by exactly |R(iz)|^2 = 1 - z^6/72 + z^8/576 from every state (eq. 4.5),
// which is below 1 up to z = 2 sqrt(2) (eq. 4.6); the global error is fourth order, on the
// spring and on a nonlinear damped spring (GSL rk8pd).
#include "../03_euler/problems.h"
#include "graded.h"
#include "runge_kutta.h"

#include <algorithm>
#include <cmath>

using namespace wb::test;

namespace {
const char* kRk4Hint =
    "kappa_2 and kappa_3 are taken half a step ahead (y + dt/2 kappa_1, y + dt/2 kappa_2, both "
    "from y), kappa_4 a full step ahead (y + dt kappa_3); the weights are dt/6 (1, 2, 2, 1)";

double rk4_energy_factor(double z) {
  return 1 - std::pow(z, 6) / 72 + std::pow(z, 8) / 576;
}
}  // namespace

WB_TEST(RK4, EnergyChangesBy1MinusZ6Over72PlusZ8Over576EachStep, 3, "rk4_step") {
  expect_energy_factor_each_step(wb::rk4_step, {0.1, 0.5, 1.5, 2.5}, rk4_energy_factor,
                                 "1 - z^6/72 + z^8/576", kRk4Hint);
}

WB_TEST(RK4, ConvergesWithOrderFourOnTheSpring, 2, "rk4_step") {
  expect_order_on_the_spring(wb::rk4_step, "RK4", 4.0, 0.1, 4, kRk4Hint);
}

WB_TEST(RK4, ConvergesWithOrderFourOnADampedCubicSpring, 2, "rk4_step") {
  expect_order_on_the_cubic_spring(wb::rk4_step, "RK4", 4.0, 0.025, 3,
                                   std::string(kRk4Hint) + "; each slope takes the whole trial "
                                                           "state, its velocity too (the force "
                                                           "here depends on v)");
}

WB_TEST(RK4, IsBoundedAtZ282AndGrowsAtZ29, 2, "rk4_step") {
  // RK4 is stable on a spring while |R(iz)|^2 <= 1, that is z <= 2 sqrt(2) = 2.828.
  const double m = 1.5, k = 6.0, w = 2.0;
  const wb::Dynamics d = oscillator(m, k);
  {
    wb::State y = state(0.7, 1.1);
    wb::Workspace ws(1);
    const double E0 = oscillator_energy(m, k, y);
    double largest = 1;
    for (int n = 1; n <= 10000; ++n) {
      wb::rk4_step(d, 2.82 / w, y, ws);
      largest = std::max(largest, oscillator_energy(m, k, y) / E0);
    }
    EXPECT_TRUE(bounded("largest E/E0 over 10000 steps at z = h w = 2.82, where RK4 is "
                        "stable: it must never exceed 1 (each step multiplies E by 1 - z^6/72 + "
                        "z^8/576 = " + fmt(rk4_energy_factor(2.82)) + "; m = 1.5, k = 6)",
                        largest, Order::at_most, 1.0, 0.0, kRk4Hint));
  }
  {
    wb::State y = state(0.7, 1.1);
    wb::Workspace ws(1);
    const double E0 = oscillator_energy(m, k, y);
    for (int n = 1; n <= 100; ++n) wb::rk4_step(d, 2.9 / w, y, ws);
    EXPECT_TRUE(bounded("E/E0 after 100 steps at z = h w = 2.9, where RK4 is unstable: it "
                        "must grow by " + fmt(rk4_energy_factor(2.9)) + " a step, more than 1e10 "
                        "in 100 steps (m = 1.5, k = 6)",
                        oscillator_energy(m, k, y) / E0, Order::above, 1e10, 0.0, kRk4Hint));
  }
}

WB_TEST(RK4, DividesEachForceByItsOwnMass, 1, "rk4_step") {
  expect_same_step_twice(wb::rk4_step, "RK4");
  expect_each_coordinate_steps_as_its_own_spring(wb::rk4_step, "RK4");
  wb::test::expect_each_mass_divides_its_own_force(
      wb::rk4_step, 0.3, rk4_energy_factor, "1 - z^6/72 + z^8/576",
      "each slope is A^-1 f: force i divided by mass i (wb::slope does it)");
}
