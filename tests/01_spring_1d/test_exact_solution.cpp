// Chapter 1, the exact solution q(t), v(t) of m qddot = -k q (eq. 1.6, 1.7), against an
// independent GSL rk8pd integration, the energy invariant, the period 2 pi sqrt(m/k) and the
// equation of motion itself (by finite differences in time).
#include "compare.h"
#include "finite_difference.h"
#include "graded.h"
#include "gsl_reference.h"
#include "same_answer.h"
#include "spring_1d.h"

#include <algorithm>
#include <cmath>
#include <string>

using wb::test::fmt;
using wb::test::agree_rel;
using wb::test::near_rel;
using wb::test::same_answer_twice;

namespace {

// m qddot = -k q as a first-order system in y = (q, v).
wb::test::OdeSystem hooke(double m, double k) {
  return {2, [m, k](double, const double* y, double* dy) {
            dy[0] = y[1];
            dy[1] = -k / m * y[0];
          }, {}};
}

double energy(double m, double k, const wb::State1D& y) {
  return 0.5 * m * y.v * y.v + 0.5 * k * y.q * y.q;
}

const char* kOmegaHint = "w = sqrt(k/m), and the sin term is (v0 / w) sin(w t)";


// Initial states in all four quadrants of the (q0, v0) plane: a negative displacement and a
// negative velocity must be handled as well as positive ones.
const wb::State1D kQuadrants[] = {{2.0, 0.5}, {-1.5, 0.8}, {-0.7, -1.9}, {1.1, -2.4}};

// The hint for q(t): names the negated motion when that is what came (an amplitude-phase form
// with atan instead of atan2 loses the quadrant of (q0, v0 / w) when q0 < 0).
std::string q_hint(double expected, double got, const wb::State1D& y0) {
  if (std::abs(expected) > 1e-6 && std::abs(got + expected) <= 1e-8 * std::max(1.0, std::abs(expected)))
    return "your q(t) is exactly MINUS the true motion from q0 = " + fmt(y0.q) + ", v0 = " +
           fmt(y0.v) + ": an amplitude-phase form A cos(w t - phi) with phi = atan(...) of a "
           "ratio loses the sign of q0; use atan2, or simply q0 cos(w t) + (v0 / w) sin(w t)";
  return kOmegaHint;
}
}  // namespace

WB_TEST(ExactSolution, StartsAtTheInitialState, 1, "exact_solution") {
  const wb::Spring1D s(2.0, 8.0);
  const wb::State1D first = wb::exact_solution(s, {-1.5, 0.7}, 1.3);
  const wb::State1D second = wb::exact_solution(s, {-1.5, 0.7}, 1.3);
  EXPECT_TRUE(same_answer_twice("(q, v)(t = 1.3) from (q0, v0) = (-1.5, 0.7), called twice",
                                Eigen::Vector2d(first.q, first.v),
                                Eigen::Vector2d(second.q, second.v)));
  const wb::State1D y = wb::exact_solution(s, {1.5, -0.7}, 0.0);
  EXPECT_TRUE(near_rel("q(0) for q0 = 1.5", 1.5, y.q, 1e-14));
  EXPECT_TRUE(near_rel("v(0) for v0 = -0.7", -0.7, y.v, 1e-14, 1.0,
                       "v(t) is the time derivative of q(t)"));
  for (const wb::State1D& y0 : kQuadrants) {
    const wb::State1D at0 = wb::exact_solution(s, y0, 0.0);
    const std::string from = " from (q0, v0) = (" + fmt(y0.q) + ", " + fmt(y0.v) + ")";
    EXPECT_TRUE(near_rel("q(0)" + from, y0.q, at0.q, 1e-14, 1.0, q_hint(y0.q, at0.q, y0)));
    EXPECT_TRUE(near_rel("v(0)" + from, y0.v, at0.v, 1e-14, 1.0,
                         "v(t) is the time derivative of q(t), and v(0) = v0 whatever the signs"));
  }
}

WB_TEST(ExactSolution, MatchesAGslRk8pdTrajectory, 3, "exact_solution") {
  const double m = 2.0, k = 8.0;  // w = 2
  const wb::Spring1D s(m, k);
  const auto times = wb::test::linspace_times(10.0, 40);
  for (const wb::State1D& y0 : kQuadrants) {
    const auto ref = wb::test::gsl_solve(hooke(m, k), Eigen::Vector2d(y0.q, y0.v), 0.0, times);
    const std::string from = " from (q0, v0) = (" + fmt(y0.q) + ", " + fmt(y0.v) + ")";
    for (std::size_t i = 0; i < times.size(); ++i) {
      const wb::State1D y = wb::exact_solution(s, y0, times[i]);
      ASSERT_TRUE(near_rel("q(t = " + fmt(times[i]) + ") for m = 2, k = 8" + from, ref[i][0],
                           y.q, 1e-9, 1.0, q_hint(ref[i][0], y.q, y0)));
      ASSERT_TRUE(near_rel("v(t = " + fmt(times[i]) + ") for m = 2, k = 8" + from, ref[i][1],
                           y.v, 1e-9, 1.0, "v(t) = -q0 w sin(w t) + v0 cos(w t)"));
    }
  }
}

WB_TEST(ExactSolution, KeepsTheEnergyConstant, 2, "exact_solution") {
  const double m = 0.5, k = 3.0;
  const wb::Spring1D s(m, k);
  const wb::State1D y0{-1.0, 2.0};
  const double E0 = energy(m, k, y0);
  for (double t : {0.3, 1.7, 5.0, 50.0, 500.0})
    EXPECT_TRUE(near_rel("energy T + V at t = " + fmt(t) + " (m = 0.5, k = 3)", E0,
                         energy(m, k, wb::exact_solution(s, y0, t)), 1e-12, 1.0, kOmegaHint));
}

WB_TEST(ExactSolution, HasPeriodTwoPiSqrtMOverK, 2, "exact_solution") {
  const double m = 3.0, k = 0.75;  // period 2 pi sqrt(4) = 4 pi
  const wb::Spring1D s(m, k);
  const wb::State1D y0{1.0, 0.4};
  const double period = 2 * M_PI * std::sqrt(m / k);
  for (int n : {1, 3, 10}) {
    const wb::State1D y = wb::exact_solution(s, y0, n * period);
    EXPECT_TRUE(near_rel("q after " + std::to_string(n) + " period(s) of 2 pi sqrt(m/k) = 4 pi",
                         y0.q, y.q, 1e-10, 1.0, "w = sqrt(k/m), not sqrt(m/k) or sqrt(k m)"));
    EXPECT_TRUE(near_rel("v after " + std::to_string(n) + " period(s)", y0.v, y.v, 1e-10));
  }
  const wb::State1D half = wb::exact_solution(s, y0, period / 2);
  EXPECT_TRUE(near_rel("q after half a period", -y0.q, half.q, 1e-10, 1.0,
                       "after half a period the motion is mirrored: q = -q0"));
}

WB_TEST(ExactSolution, SatisfiesTheEquationOfMotion, 2, "exact_solution") {
  const double m = 1.5, k = 6.0;
  const wb::Spring1D s(m, k);
  const wb::State1D y0{0.8, -1.2};
  const auto q = [&](double t) { return wb::exact_solution(s, y0, t).q; };
  for (double t : {0.1, 0.9, 2.2}) {
    const double h = 1e-4;
    const double qddot = (q(t + h) - 2 * q(t) + q(t - h)) / (h * h);
    EXPECT_TRUE(near_rel("m qddot + k q at t = " + fmt(t) + " (must be 0)", 0.0,
                         m * qddot + k * q(t), 1e-5, 1.0, kOmegaHint));
    EXPECT_TRUE(agree_rel("v(t) against dq/dt at t = " + fmt(t),
                         wb::test::central_difference(q, t), wb::exact_solution(s, y0, t).v,
                         1e-7, 1.0, "v(t) must be the derivative of your q(t)"));
  }
}
