// Chapter 3, backward Euler on the 1D spring in the article's closed form (eq. 3.8). One step
// divides the energy by exactly 1 + z^2 (eq. 3.9), solves the implicit equations (eq. 3.6)
// exactly, has a one-step map of determinant 1 / (1 + z^2), converges with order 1 and decays
// at every step size.
#include "euler.h"
#include "graded.h"
#include "problems.h"

using namespace wb::test;

namespace {
const char* kFactorHint =
    "(1 + dt^2 k/m) v+ = v - dt (k/m) q: divide by the factor (1 + dt^2 k/m); then move q with "
    "the NEW velocity, q+ = q + dt v+. Without the factor you wrote symplectic Euler";

double energy(const wb::Spring1D& s, const wb::State1D& y) {
  return 0.5 * s.m * y.v * y.v + 0.5 * s.k * y.q * y.q;
}
std::string text(const wb::State1D& y) { return "q = " + fmt(y.q) + ", v = " + fmt(y.v); }
}  // namespace

WB_TEST(BackwardEuler1D, EnergyShrinksByOneOverOnePlusZSquaredEachStep, 2, "backward_euler_1d") {
  const wb::Spring1D s(2.5, 10.0);  // w = 2
  for (double z : {0.1, 0.5, 1.5, 8.0}) {
    const double h = z / 2.0;
    wb::State1D y{1.3, -0.4};
    for (int n = 1; n <= 25; ++n) {
      const wb::State1D next = wb::backward_euler_1d(s, y, h);
      ASSERT_TRUE(near_rel("energy factor per step E(y+)/E(y), expected 1 / (1 + z^2) (z = h w "
                           "= " + fmt(z) + "; m = 2.5, k = 10, step " + std::to_string(n) +
                               " from " + text(y) + ")",
                           1 / (1 + z * z), energy(s, next) / energy(s, y), 1e-12, 1.0,
                           kFactorHint));
      y = next;
    }
  }
}

WB_TEST(BackwardEuler1D, SolvesTheImplicitEquations, 2, "backward_euler_1d") {
  // The definition itself, A (y+ - y) / dt = f(y+):  m (v+ - v) = -dt k q+,  q+ - q = dt v+.
  const double m = 0.6, k = 7.5;
  const wb::Spring1D s(m, k);
  const wb::State1D once = wb::backward_euler_1d(s, {-0.9, 1.7}, 0.2);
  const wb::State1D twice = wb::backward_euler_1d(s, {-0.9, 1.7}, 0.2);
  EXPECT_TRUE(same_answer_twice("(q+, v+) from (q, v) = (-0.9, 1.7), dt = 0.2, called twice",
                                Eigen::Vector2d(once.q, once.v), Eigen::Vector2d(twice.q, twice.v)));
  for (double h : {0.01, 0.2, 1.0}) {
    const wb::State1D y{-0.9, 1.7};
    const wb::State1D yp = wb::backward_euler_1d(s, y, h);
    EXPECT_TRUE(near("momentum equation m (v+ - v) + dt k q+ (must be 0; m = 0.6, k = 7.5, "
                     "dt = " + fmt(h) + ")",
                     0.0, m * (yp.v - y.v) + h * k * yp.q, 1e-12,
                     "backward Euler takes the force at the END of the step: f(q+) = -k q+"));
    EXPECT_TRUE(near("position equation q+ - q - dt v+ (must be 0; dt = " + fmt(h) + ")", 0.0,
                     yp.q - y.q - h * yp.v, 1e-12,
                     "q+ = q + dt v+ uses the new velocity v+, not v"));
  }
}

WB_TEST(BackwardEuler1D, OneStepMapHasDeterminantOneOverOnePlusZSquared, 1,
        "backward_euler_1d") {
  const wb::Spring1D s(0.5, 4.5);  // w = 3
  for (double z : {0.3, 1.2}) {
    const Eigen::Matrix2d S = one_step_matrix([&](const wb::State& y) {
      return wb::to_state(wb::backward_euler_1d(s, wb::to_state1d(y), z / 3.0));
    });
    EXPECT_TRUE(near_rel("determinant of backward Euler's one-step map, expected 1 / (1 + z^2) "
                         "(z = " + fmt(z) + ", m = 0.5, k = 4.5)",
                         1 / (1 + z * z), S.determinant(), 1e-12, 1.0, kFactorHint));
  }
}

WB_TEST(BackwardEuler1D, ConvergesWithOrderOne, 1, "backward_euler_1d") {
  const double m = 2.0, k = 3.0, T = 10.0;
  const wb::Spring1D s(m, k);
  const Eigen::Vector2d ref =
      wb::test::gsl_solve_at(oscillator_ode(m, k), Eigen::Vector2d(1.5, -0.8), 0.0, T);
  const Sweep sw = sweep(
      [&](double dt, long steps) {
        wb::State1D y{1.5, -0.8};
        for (long n = 0; n < steps; ++n) y = wb::backward_euler_1d(s, y, dt);
        return wb::to_state(y);
      },
      ref, T, 2e-3, 4);
  EXPECT_TRUE(has_order("backward Euler (1D closed form) on the spring m = 2, k = 3 at t = 10",
                        sw, 1.0, kFactorHint));
}

WB_TEST(BackwardEuler1D, DecaysAtEveryStepSize, 1, "backward_euler_1d") {
  const wb::Spring1D s(1.5, 6.0);  // w = 2
  for (double z : {0.01, 0.1, 1.0, 3.0, 100.0}) {
    wb::State1D y{0.7, 1.1};
    std::vector<double> E{energy(s, y)};  // E[n]: after step n
    for (int n = 1; n <= 100 && E.back() > 1e-200; ++n) {
      y = wb::backward_euler_1d(s, y, z / 2.0);
      E.push_back(energy(s, y));
    }
    ASSERT_TRUE(each_step("energy of backward Euler (1D closed form) at every step, which must "
                          "shrink: it is stable at every step size and damps a spring (z = h w = " +
                              fmt(z) + ", m = 1.5, k = 6, from (q, v) = (0.7, 1.1))",
                          E, Order::below, 0.0, kFactorHint))
        << "  (the state reached: " << text(y) << ")";
  }
}
