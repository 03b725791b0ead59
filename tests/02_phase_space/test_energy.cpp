// Chapter 2, the energy H(y) = 1/2 m v^2 + 1/2 k q^2 of a state y = (v, q) (eq. 2.6) and the
// points of its level sets, ellipses traced by the motion (eq. 2.8). Oracles: closed forms
// written here, chapter 1's energies and exact motion (linked from the reference), finite
// differences and the exact area of an inscribed polygon.
#include "compare.h"
#include "finite_difference.h"
#include "graded.h"
#include "same_answer.h"
#include "phase_space.h"

#include <cmath>
#include <string>

using wb::test::fmt;
using wb::test::matrices_near;
using wb::test::near_rel;
using wb::test::same_answer_twice;

namespace {

const char* kVelocityFirst = "y is (v, q): velocity first, so v = y[0] and q = y[1]";
const char* kSemiAxes =
    "the ellipse H = E reaches q = sqrt(2E/k) (v = 0, all energy in the spring) and "
    "v = sqrt(2E/m) (q = 0, all energy kinetic): is the mass under the v, the stiffness under q?";

std::string state(const Eigen::Vector2d& y) {
  return "y = (v, q) = (" + fmt(y[0]) + ", " + fmt(y[1]) + ")";
}

std::string params(double m, double k) { return "m = " + fmt(m) + ", k = " + fmt(k); }

double energy(double m, double k, const Eigen::Vector2d& y) {
  return 0.5 * m * y[0] * y[0] + 0.5 * k * y[1] * y[1];
}

}  // namespace

WB_TEST(TotalEnergy, IsKineticPlusPotential, 3, "total_energy") {
  const double m = 2.5, k = 7.0;
  const wb::Spring1D s(m, k);
  EXPECT_TRUE(same_answer_twice("H at y = (v, q) = (-2, 0.5), called twice",
                                wb::total_energy(s, Eigen::Vector2d(-2.0, 0.5)),
                                wb::total_energy(s, Eigen::Vector2d(-2.0, 0.5))));
  for (const Eigen::Vector2d& y : {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0),
                                  Eigen::Vector2d(-2.0, 0.5), Eigen::Vector2d(0.3, -3.0)}) {
    const double H = wb::total_energy(s, y);
    EXPECT_TRUE(near_rel("H at " + state(y) + " (" + params(m, k) + ")", energy(m, k, y), H,
                         1e-14, 1e-12,
                         "H = 1/2 m v^2 + 1/2 k q^2: both terms have the factor 1/2; " +
                             std::string(kVelocityFirst)));
    EXPECT_TRUE(near_rel("H against chapter 1's T(v) + V(q) at " + state(y),
                         wb::kinetic_energy(s, y[0]) + wb::potential_energy(s, y[1]), H, 1e-14,
                         1e-12, "H = T + V, with T of the velocity y[0] and V of q = y[1]"));
  }
}

WB_TEST(TotalEnergy, HasGradientMassTimesVelocityAndStiffnessTimesPosition, 2, "total_energy") {
  const double m = 0.6, k = 4.0;
  const wb::Spring1D s(m, k);
  const auto H = [&](const Eigen::VectorXd& y) { return wb::total_energy(s, Eigen::Vector2d(y)); };
  for (const Eigen::Vector2d& y : {Eigen::Vector2d(1.5, -0.5), Eigen::Vector2d(-0.2, 2.0)})
    EXPECT_TRUE(matrices_near("grad H = (dH/dv, dH/dq) at " + state(y) + " (" + params(m, k) +
                                  ", central differences)",
                              Eigen::Vector2d(m * y[0], k * y[1]),
                              wb::test::central_gradient(H, y), 1e-7,
                              "dH/dv = m v and dH/dq = k q: with the factors 1/2, the squares "
                              "differentiate to exactly m v and k q; " +
                                  std::string(kVelocityFirst)));
}

WB_TEST(TotalEnergy, IsConstantAlongTheExactMotion, 1, "total_energy") {
  const double m = 1.8, k = 0.5;
  const wb::Spring1D s(m, k);
  const wb::State1D x0{-1.2, 0.9};
  const double E0 = 0.5 * m * 0.9 * 0.9 + 0.5 * k * 1.2 * 1.2;
  for (double t : {0.0, 1.1, 3.3, 7.7, 40.0})
    EXPECT_TRUE(near_rel("H along chapter 1's exact motion at t = " + fmt(t) + " (" +
                             params(m, k) + ", q0 = -1.2, v0 = 0.9)",
                         E0, wb::total_energy(s, wb::phase_state(wb::exact_solution(s, x0, t))),
                         1e-12, 1.0,
                         "kinetic and potential energy trade places along the motion, so a "
                         "wrong weight on either term shows as a varying H; " +
                             std::string(kVelocityFirst)));
}

WB_TEST(LevelSet, PointsHaveTheRequestedEnergy, 3, "level_set_point") {
  const double m = 2.5, k = 7.0;
  const wb::Spring1D s(m, k);
  EXPECT_TRUE(same_answer_twice("level-set point at E = 2, theta = 2.2, called twice",
                                wb::level_set_point(s, 2.0, 2.2), wb::level_set_point(s, 2.0, 2.2)));
  for (double E : {0.3, 2.0, 12.5})
    for (int i = 0; i < 10; ++i) {
      const double theta = 0.1 + 2 * M_PI * i / 10;
      const Eigen::Vector2d y = wb::level_set_point(s, E, theta);
      ASSERT_TRUE(near_rel("H of the level-set point at theta = " + fmt(theta) + ", E = " +
                               fmt(E) + " (" + params(m, k) + ")",
                           E, energy(m, k, y), 1e-13, 1.0, kSemiAxes))
          << "  your point: " << state(y);
    }
}

WB_TEST(LevelSet, StartsAtTheRightmostPointWithSemiAxesSqrt2EOverKAndSqrt2EOverM, 2,
        "level_set_point") {
  const double m = 0.5, k = 8.0, E = 4.0;  // q_max = 1, v_max = 4
  const wb::Spring1D s(m, k);
  const std::string where = " on H = 4 (" + params(m, k) + ")";
  EXPECT_TRUE(matrices_near("point at theta = 0" + where + ": at rest, stretched to q = 1",
                            Eigen::Vector2d(0.0, 1.0), wb::level_set_point(s, E, 0.0), 1e-14,
                            std::string(kVelocityFirst) + "; " + kSemiAxes));
  EXPECT_TRUE(matrices_near("point at theta = pi/2" + where + ": through rest at v = -4",
                            Eigen::Vector2d(-4.0, 0.0), wb::level_set_point(s, E, M_PI / 2),
                            1e-14,
                            "q = sqrt(2E/k) cos(theta), v = -sqrt(2E/m) sin(theta): the block "
                            "released at q > 0 moves towards q = 0 with v < 0"));
  EXPECT_TRUE(matrices_near("point at theta = pi" + where + ": compressed to q = -1",
                            Eigen::Vector2d(0.0, -1.0), wb::level_set_point(s, E, M_PI), 1e-14,
                            kSemiAxes));
  EXPECT_TRUE(matrices_near("point on H = 0" + where, Eigen::Vector2d::Zero(),
                            wb::level_set_point(s, 0.0, 1.0), 1e-15,
                            "the level set of zero energy is the rest state alone"));
}

WB_TEST(LevelSet, IsTheExactMotionAtPhaseOmegaT, 2, "level_set_point") {
  const double m = 3.0, k = 0.75;  // w = 0.5
  const wb::Spring1D s(m, k);
  const double w = std::sqrt(k / m);
  for (double E : {0.5, 6.0}) {
    const double q0 = std::sqrt(2 * E / k);
    for (double theta : {0.4, 1.9, 3.5, 5.2, 8.0}) {
      const Eigen::Vector2d exact = wb::phase_state(wb::exact_solution(s, {q0, 0.0}, theta / w));
      ASSERT_TRUE(matrices_near("level-set point at theta = " + fmt(theta) + ", E = " + fmt(E) +
                                    " against chapter 1's exact motion from q0 = sqrt(2E/k), "
                                    "v0 = 0 at t = theta / w (" + params(m, k) + ")",
                                exact, wb::level_set_point(s, E, theta), 1e-12,
                                "v = -sqrt(2E/m) sin(theta): mind the minus sign (the motion "
                                "turns clockwise); " + std::string(kVelocityFirst)));
    }
  }
}

WB_TEST(LevelSet, PointsAreDistinctAndGoRoundClockwise, 2, "level_set_point") {
  const double m = 1.25, k = 5.0, E = 2.5;  // semi-axes a = 1 (q), b = 2 (v)
  const wb::Spring1D s(m, k);
  const double a = 1.0, b = 2.0;
  const int n = 24;
  double area = 0;  // shoelace, with q horizontal and v vertical: < 0 when clockwise
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d y0 = wb::level_set_point(s, E, 2 * M_PI * i / n);
    const Eigen::Vector2d y1 = wb::level_set_point(s, E, 2 * M_PI * (i + 1) / n);
    const double turn = y0[1] * y1[0] - y0[0] * y1[1];  // q0 v1 - v0 q1
    // Scaled to the unit circle, consecutive points are 2 pi / n apart, clockwise.
    ASSERT_TRUE(near_rel("turn q_i v_{i+1} - v_i q_{i+1} from point " + std::to_string(i) +
                             " to " + std::to_string(i + 1) + " of " + std::to_string(n) +
                             " (theta = 2 pi i / n, E = 2.5, " + params(m, k) + ")",
                         -a * b * std::sin(2 * M_PI / n), turn, 1e-12, 1.0,
                         "equal steps of theta must go round the ellipse clockwise, each by the "
                         "same angle; v = -sqrt(2E/m) sin(theta), q = sqrt(2E/k) cos(theta)"));
    area += 0.5 * turn;
  }
  EXPECT_TRUE(near_rel("signed area of the 24-gon of level-set points (E = 2.5, " +
                           params(m, k) + ")",
                       -0.5 * n * a * b * std::sin(2 * M_PI / n), area, 1e-12, 1.0,
                       "the points of one turn are distinct and enclose pi sqrt(2E/k) "
                       "sqrt(2E/m) (nearly): does theta enter as cos(theta), sin(theta)?"));
}
