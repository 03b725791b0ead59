// Chapter 2, the phase-space vector field ydot = A^-1 f(y) (eq. 2.5) in the state y = (v, q).
// Oracles: the closed forms of A, B and grad H written here, chapter 1's force and exact
// motion (linked from the reference), GSL rk8pd trajectories and finite differences.
#include "compare.h"
#include "finite_difference.h"
#include "graded.h"
#include "same_answer.h"
#include "gsl_reference.h"
#include "phase_space.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using wb::test::fmt;
using wb::test::matrices_agree;
using wb::test::matrices_near;
using wb::test::near;
using wb::test::near_rel;
using wb::test::same_answer_twice;

namespace {

const char* kDivideByMass = "ydot = A^-1 f(y) = (-k q / m, v): the force is divided by the mass";
const char* kVelocityFirst =
    "y is (v, q): velocity first, so y[0] = v, y[1] = q, ydot[0] = vdot, ydot[1] = qdot";

std::string state(const Eigen::Vector2d& y) {
  return "y = (v, q) = (" + fmt(y[0]) + ", " + fmt(y[1]) + ")";
}

std::string params(double m, double k) { return "m = " + fmt(m) + ", k = " + fmt(k); }

// States all around the origin at three distances, off the axes, and two on them.
std::vector<Eigen::Vector2d> sample_states() {
  std::vector<Eigen::Vector2d> ys;
  for (double r : {0.3, 1.0, 2.5})
    for (int i = 0; i < 12; ++i) {
      const double a = 2 * M_PI * (i + 0.25) / 12;
      ys.emplace_back(r * std::cos(a), r * std::sin(a));
    }
  ys.emplace_back(0.0, 1.5);  // at rest, stretched
  ys.emplace_back(-2.0, 0.0);  // through the rest position, moving left
  return ys;
}

// Energy H = 1/2 m v^2 + 1/2 k q^2 and its gradient (m v, k q), written here as the oracle.
double energy(double m, double k, const Eigen::Vector2d& y) {
  return 0.5 * m * y[0] * y[0] + 0.5 * k * y[1] * y[1];
}
Eigen::Vector2d energy_gradient(double m, double k, const Eigen::Vector2d& y) {
  return Eigen::Vector2d(m * y[0], k * y[1]);
}

}  // namespace

WB_TEST(VectorField, SatisfiesAYdotEqualsF, 3, "vector_field") {
  const double m = 2.5, k = 7.0;
  const wb::Spring1D s(m, k);
  Eigen::Matrix2d A, B;
  A << m, 0.0, 0.0, 1.0;
  B << 0.0, -k, 1.0, 0.0;
  for (const auto& y : sample_states())
    ASSERT_TRUE(matrices_near("A ydot against f(y) = B y at " + state(y) + " (" + params(m, k) +
                                  ")",
                              B * y, A * wb::vector_field(s, y), 1e-13,
                              std::string(kDivideByMass) + "; " + kVelocityFirst));
}

WB_TEST(VectorField, MatchesTheChapterOneForceOverTheMass, 2, "vector_field") {
  const double m = 0.4, k = 1.8;
  const wb::Spring1D s(m, k);
  EXPECT_TRUE(same_answer_twice("ydot at y = (v, q) = (1.2, -0.9), called twice",
                                wb::vector_field(s, Eigen::Vector2d(1.2, -0.9)),
                                wb::vector_field(s, Eigen::Vector2d(1.2, -0.9))));
  for (const auto& y : sample_states()) {
    const Eigen::Vector2d ydot = wb::vector_field(s, y);
    const double v = y[0], q = y[1];
    ASSERT_TRUE(near_rel("vdot = ydot[0] at " + state(y) + " (" + params(m, k) +
                             "): chapter 1's force(q) / m",
                         wb::force(s, q) / m, ydot[0], 1e-13, 1.0,
                         std::string(kDivideByMass) + ", read at q = y[1]"));
    ASSERT_TRUE(near_rel("qdot = ydot[1] at " + state(y), v, ydot[1], 1e-13, 1.0,
                         "qdot is the velocity v = y[0] itself"));
  }
}

WB_TEST(VectorField, IsTheVelocityOfTheExactMotion, 2, "vector_field") {
  const double m = 3.0, k = 1.2;
  const wb::Spring1D s(m, k);
  const wb::State1D x0{1.5, -0.8};
  const auto y_of_t = [&](double t) { return wb::phase_state(wb::exact_solution(s, x0, t)); };
  for (double t : {0.0, 0.7, 2.9, 6.1}) {
    const Eigen::Vector2d y = y_of_t(t);
    const double h = 1e-5;
    const Eigen::Vector2d dydt = (y_of_t(t + h) - y_of_t(t - h)) / (2 * h);
    ASSERT_TRUE(matrices_near("ydot against dy/dt of chapter 1's exact motion at t = " + fmt(t) +
                                  " (" + params(m, k) + ", q0 = 1.5, v0 = -0.8)",
                              dydt, wb::vector_field(s, y), 1e-8,
                              std::string(kVelocityFirst) + "; " + kDivideByMass));
  }
}

WB_TEST(VectorField, IsTangentToTheEnergyLevelSets, 3, "vector_field") {
  const double m = 2.0, k = 5.0;
  const wb::Spring1D s(m, k);
  for (const auto& y : sample_states()) {
    const Eigen::Vector2d ydot = wb::vector_field(s, y);
    const Eigen::Vector2d grad = energy_gradient(m, k, y);
    ASSERT_GT(ydot.norm(), 0.1 * y.norm())
        << "the field is (almost) zero at " << state(y) << ": ydot = (" << fmt(ydot[0]) << ", "
        << fmt(ydot[1]) << ")\n  hint: " << kDivideByMass;
    ASSERT_TRUE(near("dH/dt = grad H . ydot at " + state(y) + " (" + params(m, k) +
                         "; grad H = (m v, k q), relative to |grad H| |ydot|)",
                     0.0, grad.dot(ydot) / (grad.norm() * ydot.norm()), 1e-13,
                     "energy is conserved, so the field is tangent to H = const; " +
                         std::string(kDivideByMass) + ", and " + kVelocityFirst));
  }
}

WB_TEST(VectorField, TrajectoriesStayOnTheirLevelSets, 3, "vector_field") {
  const double m = 1.6, k = 0.9;
  const wb::Spring1D s(m, k);
  const double period = 2 * M_PI * std::sqrt(m / k);
  const Eigen::Vector2d y0s[] = {Eigen::Vector2d(0.0, 2.0), Eigen::Vector2d(1.2, -0.4),
                                 Eigen::Vector2d(-3.0, 0.0)};
  for (const Eigen::Vector2d& y0 : y0s) {
    (void)wb::vector_field(s, y0);  // an exercise that throws does so here, not inside GSL
    wb::test::OdeSystem field{2, [&s](double, const double* y, double* dydt) {
                                const Eigen::Vector2d yd = wb::vector_field(s, {y[0], y[1]});
                                dydt[0] = yd[0];
                                dydt[1] = yd[1];
                              }, {}};
    const auto times = wb::test::linspace_times(5 * period, 50);
    const auto ys = wb::test::gsl_solve(field, y0, 0.0, times);
    const double E0 = energy(m, k, y0);
    for (std::size_t i = 0; i < times.size(); ++i)
      ASSERT_TRUE(near_rel("energy H along a GSL rk8pd trajectory of your field at t = " +
                               fmt(times[i]) + ", from " + state(y0) + " (" + params(m, k) + ")",
                           E0, energy(m, k, ys[i]), 1e-10, 1.0,
                           "a correct field keeps H = 1/2 m v^2 + 1/2 k q^2 constant; " +
                               std::string(kDivideByMass)));
  }
}

WB_TEST(VectorField, VanishesOnlyAtTheOrigin, 2, "vector_field") {
  const double m = 4.0, k = 0.5;  // |ydot| >= min(k/m, 1) |y| = |y| / 8
  const wb::Spring1D s(m, k);
  EXPECT_TRUE(matrices_near("ydot at rest, y = (0, 0)", Eigen::Vector2d::Zero(),
                            wb::vector_field(s, Eigen::Vector2d::Zero()), 1e-15,
                            "the origin is the only equilibrium: no force and no velocity"));
  for (const auto& y : sample_states()) {
    const Eigen::Vector2d ydot = wb::vector_field(s, y);
    const double lower = std::min(k / m, 1.0) * y.norm();
    EXPECT_GE(ydot.norm(), lower * (1 - 1e-12))
        << "|ydot| at " << state(y) << " (" << params(m, k) << "): expected at least "
        << fmt(lower) << " = min(k/m, 1) |y|, got " << fmt(ydot.norm()) << "\n  hint: "
        << "vdot = -k q / m depends on q = y[1] and qdot = v on v = y[0]; away from the origin "
        << "one of them is non-zero";
  }
}

WB_TEST(VectorField, TurnsClockwiseInThePhasePlane, 2, "vector_field") {
  const double m = 0.5, k = 2.0;
  const wb::Spring1D s(m, k);
  for (const auto& y : sample_states()) {
    const Eigen::Vector2d ydot = wb::vector_field(s, y);
    const double v = y[0], q = y[1], vdot = ydot[0], qdot = ydot[1];
    // With q horizontal and v vertical, the turning rate is q vdot - v qdot = -(k/m q^2 + v^2).
    ASSERT_TRUE(near_rel("q vdot - v qdot at " + state(y) + " (" + params(m, k) +
                             "; negative means clockwise in the (q, v) plane)",
                         -(k / m * q * q + v * v), q * vdot - v * qdot, 1e-13, 1.0,
                         "a stretched spring (q > 0) pulls back, so v decreases: orbits turn "
                         "clockwise; " + std::string(kVelocityFirst)));
  }
}

WB_TEST(VectorField, IsLinearWithJacobianAInverseB, 2, "vector_field") {
  const double m = 2.5, k = 0.6;
  const wb::Spring1D s(m, k);
  Eigen::Matrix2d J;
  J << 0.0, -k / m, 1.0, 0.0;
  const auto field = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
    return wb::vector_field(s, Eigen::Vector2d(y));
  };
  for (const Eigen::Vector2d& y : {Eigen::Vector2d(0.3, 0.9), Eigen::Vector2d(-4.0, 2.0)})
    ASSERT_TRUE(matrices_near("Jacobian d(ydot)/dy at " + state(y) + " (" + params(m, k) + ")",
                              J, wb::test::central_jacobian(field, y), 1e-8,
                              "d(ydot)/dy = A^-1 B = [[0, -k/m], [1, 0]] in the order (v, q)"));
  const Eigen::Vector2d y1(0.5, 1.5), y2(-2.0, 0.75);
  ASSERT_TRUE(matrices_agree("ydot(y1 + 4 y2) against ydot(y1) + 4 ydot(y2)",
                            wb::vector_field(s, y1) + 4 * wb::vector_field(s, y2),
                            wb::vector_field(s, y1 + 4 * y2), 1e-13,
                            "the spring is linear, and so is its field: no constant, no squares"));
}
