// Chapter 4, Heun's method (eq. 4.2). On the harmonic oscillator one step multiplies the energy
// by exactly |R(iz)|^2 = 1 + z^4/4 from every state (eq. 4.5), so it grows at every step size;
// the global error is second order, on the spring and on a nonlinear damped spring (GSL rk8pd).
#include "../03_euler/problems.h"
#include "graded.h"
#include "runge_kutta.h"

#include <cmath>

using namespace wb::test;

namespace {
const char* kHeunHint =
    "kappa_1 = A^-1 f(y) at the start, kappa_2 = A^-1 f(y + dt kappa_1) at the forward Euler "
    "guess, and y+ = y + dt/2 (kappa_1 + kappa_2): both weights are 1/2. Weights 1 and 0 give "
    "forward Euler (1 + z^2)";
}

WB_TEST(Heun, EnergyGrowsByOnePlusZ4Over4EachStep, 3, "heun_step") {
  // One step on m q'' = -k q is y+ = (I + h L + h^2 L^2 / 2) y, L = [0 1; -w^2 0] on (q, v).
  const double w2 = 4.0, h = 0.1;  // m = 2.5, k = 10
  const auto one_step = [h](double q, double v) {
    wb::State y = state(q, v);
    wb::Workspace ws(1);
    wb::heun_step(oscillator(2.5, 10.0), h, y, ws);
    return Eigen::Vector2d(y.q[0], y.v[0]);
  };
  const auto taylor = [&](double q, double v) {
    return Eigen::Vector2d(q + h * v - h * h * w2 * q / 2, v - h * w2 * q - h * h * w2 * v / 2);
  };
  expect_answers_in_a_row(
      "(q+, v+) of one Heun step, (I + h L + h^2 L^2 / 2) (q, v) (m = 2.5, k = 10, dt = 0.1)",
      "(q, v) = (1.3, -0.4)", taylor(1.3, -0.4), [&] { return one_step(1.3, -0.4); },
      "(q, v) = (-0.8, 2.1)", taylor(-0.8, 2.1), [&] { return one_step(-0.8, 2.1); }, 1e-14,
      kHeunHint);
  expect_energy_factor_each_step(
      wb::heun_step, {0.1, 0.5, 1.5}, [](double z) { return 1 + std::pow(z, 4) / 4; },
      "1 + z^4/4", kHeunHint);
}

WB_TEST(Heun, ConvergesWithOrderTwoOnTheSpring, 2, "heun_step") {
  expect_order_on_the_spring(wb::heun_step, "Heun", 2.0, 0.02, 4, kHeunHint);
}

WB_TEST(Heun, ConvergesWithOrderTwoOnADampedCubicSpring, 2, "heun_step") {
  // One step in closed form, y+ = y + dt/2 (F(y) + F(y + dt F(y))) with F(q, v) = (v, f/m).
  // On a linear force every second-order method with these stability factors agrees with
  // Heun; the explicit midpoint rule y + dt F(y + dt/2 F(y)) passed every other public check.
  const CubicSpring p{0.8, 2.0, 1.5, 0.3};
  const auto F = [&p](const Eigen::Vector2d& y) {
    return Eigen::Vector2d(y[1], (-p.k * y[0] - p.c * std::pow(y[0], 3) - p.b * y[1]) / p.m);
  };
  const double h = 0.25;
  const Eigen::Vector2d y0(1.2, -0.5);
  const Eigen::Vector2d expected = y0 + h / 2 * (F(y0) + F(y0 + h * F(y0)));
  wb::State y = state(y0[0], y0[1]);
  wb::Workspace ws(1);
  wb::heun_step(p.dynamics(), h, y, ws);
  EXPECT_TRUE(matrices_near("(q+, v+) of one Heun step on " + p.describe() + " from (q, v) = "
                            "(1.2, -0.5), dt = 0.25", expected, Eigen::Vector2d(y.q[0], y.v[0]),
                            1e-12, kHeunHint));
  expect_order_on_the_cubic_spring(wb::heun_step, "Heun", 2.0, 0.02, 4,
                                   "the second slope takes the WHOLE trial state y~ = y + dt "
                                   "kappa_1, its velocity too: the force here depends on v "
                                   "(damping)");
}

WB_TEST(Heun, GrowsAtEveryStepSize, 1, "heun_step") {
  expect_energy_grows_at_every_step_size(wb::heun_step, "Heun's method", "1 + z^4/4", kHeunHint);
}

WB_TEST(Heun, DividesEachForceByItsOwnMass, 1, "heun_step") {
  expect_same_step_twice(wb::heun_step, "Heun");
  expect_each_coordinate_steps_as_its_own_spring(wb::heun_step, "Heun");
  wb::test::expect_each_mass_divides_its_own_force(
      wb::heun_step, 0.3, [](double z) { return 1 + std::pow(z, 4) / 4; }, "1 + z^4/4",
      "each slope is A^-1 f: force i divided by mass i (wb::slope does it)");
}
