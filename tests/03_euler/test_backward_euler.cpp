// Chapter 3, backward Euler in the linear form (I - dt A^-1 B) y+ = y + dt A^-1 c (eq. 3.10)
// for n degrees of freedom. On the spring it divides the energy by exactly 1 + z^2 (eq. 3.9);
// on a coupled linear system it solves the implicit equations (eq. 3.6) exactly; on a damped
// cubic spring (force linearised about q^t) it still converges with order 1.
#include "euler.h"
#include "graded.h"
#include "problems.h"

#include <vector>

using namespace wb::test;

namespace {
const char* kLinearFormHint =
    "solve (I - dt A^-1 B) y+ = y with y = (v, q), A = [M 0; 0 I], B = [0 K; I 0]: the top "
    "block row is v+ - dt M^-1 K q+ = v + ..., the bottom row is q+ - dt v+ = q";

wb::State step(const wb::Dynamics& d, wb::State y, double h) {
  wb::Workspace ws(d.size());
  wb::backward_euler_step(d, h, y, ws);
  return y;
}
}  // namespace

WB_TEST(BackwardEuler, EnergyShrinksByOneOverOnePlusZSquaredEachStep, 2, "backward_euler_step") {
  expect_same_step_twice(wb::backward_euler_step, "backward Euler");
  expect_each_coordinate_steps_as_its_own_spring(wb::backward_euler_step, "backward Euler");
  expect_energy_factor_each_step(
      wb::backward_euler_step, {0.1, 0.5, 1.5, 8.0}, [](double z) { return 1 / (1 + z * z); },
      "1 / (1 + z^2)", kLinearFormHint);
}

WB_TEST(BackwardEuler, SolvesTheImplicitEquationsOfACoupledLinearSystem, 3,
        "backward_euler_step") {
  // Three masses in a row between two walls, four springs: f = K q with a tridiagonal K.
  // Backward Euler's definition A (y+ - y) / dt = f(y+) reads
  //   M (v+ - v) = dt K q+,   q+ - q = dt v+.
  wb::VectorXd m(3);
  m << 0.5, 2.0, 1.25;
  const double k1 = 3.0, k2 = 1.5, k3 = 4.0, k4 = 0.8;
  wb::MatrixXd K(3, 3);
  K << -(k1 + k2), k2, 0, k2, -(k2 + k3), k3, 0, k3, -(k3 + k4);
  const wb::Dynamics d(
      m, [K](const wb::VectorXd& q, const wb::VectorXd&, wb::VectorXd& f) { f = K * q; },
      [K](const wb::VectorXd&, wb::MatrixXd& Kq) { Kq = K; });
  wb::VectorXd q0(3), v0(3);
  q0 << 0.3, -0.2, 0.5;
  v0 << -1.0, 0.4, 0.9;
  for (double h : {0.01, 0.3, 2.0}) {
    const wb::State y(q0, v0);
    const wb::State yp = step(d, y, h);
    ASSERT_EQ(yp.size(), 3) << "backward Euler must return n = 3 positions and velocities";
    EXPECT_TRUE(matrices_near("momentum equations M (v+ - v) - dt K q+ (must be 0; dt = " +
                                  fmt(h) + ")",
                              wb::VectorXd::Zero(3),
                              m.asDiagonal() * (yp.v - y.v) - h * K * yp.q, 1e-12,
                              "the force is taken at the END of the step, K q+; and the "
                              "velocity rows are divided by the masses M^-1, one each"));
    EXPECT_TRUE(matrices_near("position equations q+ - q - dt v+ (must be 0; dt = " + fmt(h) +
                                  ")",
                              wb::VectorXd::Zero(3), yp.q - y.q - h * yp.v, 1e-12,
                              kLinearFormHint));
  }
}

WB_TEST(BackwardEuler, OneStepMapHasDeterminantOneOverOnePlusZSquared, 1,
        "backward_euler_step") {
  const wb::Dynamics d = oscillator(0.5, 4.5);  // w = 3
  for (double z : {0.3, 1.2}) {
    const Eigen::Matrix2d S = one_step_matrix([&](const wb::State& y) { return step(d, y, z / 3); });
    EXPECT_TRUE(near_rel("determinant of backward Euler's one-step map, expected 1 / (1 + z^2) "
                         "(z = " + fmt(z) + ", m = 0.5, k = 4.5)",
                         1 / (1 + z * z), S.determinant(), 1e-12, 1.0, kLinearFormHint));
  }
}

WB_TEST(BackwardEuler, ConvergesWithOrderOneOnTheSpring, 1, "backward_euler_step") {
  expect_order_on_the_spring(wb::backward_euler_step, "backward Euler", 1.0, 2e-3, 4,
                             kLinearFormHint);
}

WB_TEST(BackwardEuler, ConvergesWithOrderOneOnADampedCubicSpring, 2, "backward_euler_step") {
  // One step in closed form: with K = df/dq at q^t, the two rows give
  //   v+ = (v + dt f(q, v) / m) / (1 - dt^2 K(q) / m),   q+ = q + dt v+.
  // The force linearised anywhere but q^t (at v, at the mass...) converges with order 1 as
  // well, so only this one step tells the linearisation point.
  const CubicSpring p{0.8, 2.0, 1.5, 0.3};
  const double q = 1.2, v = -0.5, h = 0.2;
  const double f = -p.k * q - p.c * q * q * q - p.b * v, K = -p.k - 3 * p.c * q * q;
  const double v_next = (v + h * f / p.m) / (1 - h * h * K / p.m);
  wb::VectorXd expected(2), got(2);
  expected << q + h * v_next, v_next;
  const wb::State yp = step(p.dynamics(), state(q, v), h);
  got << yp.q[0], yp.v[0];
  EXPECT_TRUE(matrices_near("(q+, v+) of one step on " + p.describe() + " from (q, v) = (1.2, "
                            "-0.5), dt = 0.2", expected, got, 1e-12,
                            "linearise the force about the state at the START of the step: "
                            "K = df/dq evaluated at q^t (d.K(y.q, K)), c = f(q^t, v^t) - K q^t"));
  expect_order_on_the_cubic_spring(
      wb::backward_euler_step, "backward Euler", 1.0, 2e-3, 4,
      "a nonlinear force is not K q: linearise it, f(q) ~ K q + c with c = f(q^t) - K q^t, and "
      "keep c on the right-hand side (dt M^-1 c in the velocity rows)");
}

WB_TEST(BackwardEuler, DecaysAtEveryStepSize, 1, "backward_euler_step") {
  const double m = 1.5, k = 6.0, w = 2.0;
  const wb::Dynamics d = oscillator(m, k);
  for (double z : {0.01, 0.1, 1.0, 3.0, 100.0}) {
    wb::State y = state(0.7, 1.1);
    std::vector<double> E{oscillator_energy(m, k, y)};  // E[n]: after step n
    for (int n = 1; n <= 100 && E.back() > 1e-200; ++n) {
      y = step(d, y, z / w);
      E.push_back(oscillator_energy(m, k, y));
    }
    ASSERT_TRUE(each_step("energy of backward Euler at every step, which must shrink: it is "
                          "stable at every step size and damps a spring (z = h w = " + fmt(z) +
                              ", m = 1.5, k = 6, from (q, v) = (0.7, 1.1))",
                          E, Order::below, 0.0, kLinearFormHint))
        << "  (the state reached: " << state_text(y) << ")";
  }
}
