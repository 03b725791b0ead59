// Chapter 3, forward Euler (eq. 3.4). On the harmonic oscillator (w^2 = k/m, z = h w) one step
// multiplies the energy by exactly 1 + z^2 from every state (eq. 3.5) and the one-step map has
// determinant 1 + z^2 (eq. 3.13); the global error is first order, on the spring and on a
// nonlinear damped spring, against GSL rk8pd.
#include "euler.h"
#include "graded.h"
#include "problems.h"

#include <cmath>

using namespace wb::test;

namespace {
const char* kNewVelocityHint =
    "forward Euler takes everything from the OLD state: q+ = q + dt v^t and v+ = v^t + dt M^-1 "
    "f(q^t, v^t). Moving q with v+ is symplectic Euler; taking the force at the moved q is "
    "another symplectic method: neither is forward Euler";
}

WB_TEST(ForwardEuler, EnergyGrowsByOnePlusZSquaredEachStep, 3, "forward_euler_step") {
  expect_same_step_twice(wb::forward_euler_step, "forward Euler");
  expect_energy_factor_each_step(
      wb::forward_euler_step, {0.1, 0.5, 1.5}, [](double z) { return 1 + z * z; }, "1 + z^2",
      std::string(kNewVelocityHint) + "; and v+ = v + dt f / m: divide the force by the mass");
}

WB_TEST(ForwardEuler, OneStepMapHasDeterminantOnePlusZSquared, 1, "forward_euler_step") {
  const double m = 0.5, k = 4.5, w = 3.0;
  const wb::Dynamics d = oscillator(m, k);
  const auto one_step = [&](double q, double v) {
    wb::State y = state(q, v);
    wb::Workspace ws(1);
    wb::forward_euler_step(d, 0.1, y, ws);
    return Eigen::Vector2d(y.q[0], y.v[0]);
  };
  expect_answers_in_a_row(
      "(q+, v+) = (q + dt v, v - dt k q / m) of one forward Euler step (m = 0.5, k = 4.5, "
      "dt = 0.1)",
      "(q, v) = (1.2, -0.7)", Eigen::Vector2d(1.2 - 0.1 * 0.7, -0.7 - 0.1 * 9.0 * 1.2),
      [&] { return one_step(1.2, -0.7); }, "(q, v) = (-0.4, 2.5)",
      Eigen::Vector2d(-0.4 + 0.1 * 2.5, 2.5 + 0.1 * 9.0 * 0.4),
      [&] { return one_step(-0.4, 2.5); }, 1e-14, kNewVelocityHint);
  for (double z : {0.3, 1.2}) {
    const double h = z / w;
    const Eigen::Matrix2d S = one_step_matrix([&](wb::State y) {
      wb::Workspace ws(1);
      wb::forward_euler_step(d, h, y, ws);
      return y;
    });
    EXPECT_TRUE(near_rel("determinant of forward Euler's one-step map (q, v) -> (q+, v+), "
                         "expected 1 + z^2 (z = " + fmt(z) + ", m = 0.5, k = 4.5)",
                         1 + z * z, S.determinant(), 1e-12, 1.0,
                         "the map is [1 h; -h k/m 1]: a determinant of 1 means a symplectic "
                         "method (q moved with v+, or the force taken at the moved q)"));
  }
}

WB_TEST(ForwardEuler, ConvergesWithOrderOneOnTheSpring, 2, "forward_euler_step") {
  expect_order_on_the_spring(wb::forward_euler_step, "forward Euler", 1.0, 2e-3, 4,
                             "a first-order method halves its error when dt halves");
}

WB_TEST(ForwardEuler, GrowsAtEveryStepSize, 1, "forward_euler_step") {
  expect_energy_grows_at_every_step_size(wb::forward_euler_step, "forward Euler", "1 + z^2",
                                         kNewVelocityHint);
}

WB_TEST(ForwardEuler, ConvergesWithOrderOneOnADampedCubicSpring, 2, "forward_euler_step") {
  expect_order_on_the_cubic_spring(wb::forward_euler_step, "forward Euler", 1.0, 2e-3, 4,
                                   "evaluate the force once, at the state (q^t, v^t) of the "
                                   "start of the step, and divide it by the mass");
}

WB_TEST(ForwardEuler, DividesEachForceByItsOwnMass, 1, "forward_euler_step") {
  expect_each_coordinate_steps_as_its_own_spring(wb::forward_euler_step, "forward Euler");
  wb::test::expect_each_mass_divides_its_own_force(
      wb::forward_euler_step, 0.2, [](double z) { return 1 + z * z; }, "1 + z^2",
      "M^-1 f divides force i by mass i: f.cwiseQuotient(d.m), not by d.m[0] or by the total "
      "mass");
}
