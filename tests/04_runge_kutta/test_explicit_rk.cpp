// Chapter 4, the explicit Runge-Kutta step of a Butcher tableau (eq. 4.4, optional exercise).
// Each tableau must give its own amplification |R(iz)|^2 on the spring (eq. 4.5) and its own
// order of convergence on a nonlinear damped spring against GSL rk8pd.
#include "../03_euler/problems.h"
#include "graded.h"
#include "runge_kutta.h"

#include <cmath>
#include <functional>
#include <string>

using namespace wb::test;

namespace {
const char* kTableauHint =
    "stage i starts from y (not from the previous stage): y~ = y + dt sum_{j<i} a(i, j) kappa_j, "
    "kappa_i = A^-1 f(y~); then y+ = y + dt sum_i b(i) kappa_i. Use only j < i: kappa_i is not "
    "known yet (the workspace holds NaN)";

// Ralston's third-order method: a(2, 0) = 0 below the diagonal, as in classical RK4.
wb::ButcherTableau ralston3() {
  wb::MatrixXd a = wb::MatrixXd::Zero(3, 3);
  a(1, 0) = 0.5;
  a(2, 1) = 0.75;
  return wb::ButcherTableau("Ralston 3", a, (wb::VectorXd(3) << 2.0 / 9, 1.0 / 3, 4.0 / 9).finished(),
                            (wb::VectorXd(3) << 0.0, 0.5, 0.75).finished());
}

// The tableau's zeros strictly below the diagonal, "a(2, 0), a(3, 0)", or "" if there is none.
std::string zeros_below_diagonal(const wb::ButcherTableau& tab) {
  std::string zeros;
  for (int i = 0; i < tab.stages(); ++i)
    for (int j = 0; j < i; ++j)
      if (tab.a(i, j) == 0)
        zeros += (zeros.empty() ? "" : ", ") + std::string("a(") + std::to_string(i) + ", " +
                 std::to_string(j) + ")";
  return zeros;
}

// The tableau hint, plus what a zero below the diagonal means when the tableau has one.
std::string tableau_hint(const wb::ButcherTableau& tab) {
  const std::string zeros = zeros_below_diagonal(tab);
  if (zeros.empty()) return kTableauHint;
  return std::string(kTableauHint) + ". The " + tab.name + " tableau has zeros below the "
         "diagonal (" + zeros + "): a zero skips that one term only; stopping a row's sum at its "
         "first zero drops the later terms (kappa_2 in a(2, 1) kappa_2), and the stage is wrong";
}

wb::State rk_run(const wb::ButcherTableau& tab, const wb::Dynamics& d, wb::State y, double dt,
                 long steps) {
  wb::Workspace w(d.size(), tab.stages());
  for (long n = 0; n < steps; ++n) wb::explicit_rk_step(tab, d, dt, y, w);
  return y;
}
}  // namespace

WB_TEST(ExplicitRK, GivesEachTableausEnergyFactorPerStep, 2, "explicit_rk_step") {
  struct Case {
    wb::ButcherTableau tab;
    const char* formula;
    std::function<double(double)> factor;
  };
  const Case cases[] = {
      {wb::ButcherTableau::forward_euler(), "1 + z^2", [](double z) { return 1 + z * z; }},
      {wb::ButcherTableau::heun(), "1 + z^4/4", [](double z) { return 1 + std::pow(z, 4) / 4; }},
      {wb::ButcherTableau::kutta3(), "1 - z^4/12 + z^6/36",
       [](double z) { return 1 - std::pow(z, 4) / 12 + std::pow(z, 6) / 36; }},
      {wb::ButcherTableau::three_eighths(), "1 - z^6/72 + z^8/576",
       [](double z) { return 1 - std::pow(z, 6) / 72 + std::pow(z, 8) / 576; }},
      {wb::ButcherTableau::rk4(), "1 - z^6/72 + z^8/576",
       [](double z) { return 1 - std::pow(z, 6) / 72 + std::pow(z, 8) / 576; }},
      {ralston3(), "1 - z^4/12 + z^6/36",
       [](double z) { return 1 - std::pow(z, 4) / 12 + std::pow(z, 6) / 36; }}};
  expect_same_step_twice(
      [](const wb::Dynamics& dd, double h, wb::State& y, wb::Workspace& ws) {
        wb::explicit_rk_step(wb::ButcherTableau::rk4(), dd, h, y, ws);
      },
      "explicit RK (RK4 tableau)");
  expect_each_coordinate_steps_as_its_own_spring(
      [](const wb::Dynamics& dd, double h, wb::State& y, wb::Workspace& ws) {
        wb::explicit_rk_step(wb::ButcherTableau::kutta3(), dd, h, y, ws);
      },
      "explicit RK (Kutta 3 tableau)");
  const double m = 2.5, k = 10.0, w = 2.0;
  const wb::Dynamics d = oscillator(m, k);
  for (const Case& c : cases)
    for (double z : {0.3, 1.5}) {
      wb::State y = state(1.3, -0.4);
      wb::Workspace ws(1, c.tab.stages());
      for (int n = 1; n <= 10; ++n) {
        if (n == 6) y = state(-0.9, -1.6);  // and from a negative displacement and velocity
        const double E = oscillator_energy(m, k, y);
        wb::explicit_rk_step(c.tab, d, z / w, y, ws);
        ASSERT_TRUE(near_rel("energy factor per step with the " + c.tab.name +
                                 " tableau, expected " + c.formula + " (z = h w = " + fmt(z) +
                                 ", m = 2.5, k = 10, step " + std::to_string(n) + ")",
                             c.factor(z), oscillator_energy(m, k, y) / E, 1e-12, 1.0,
                             tableau_hint(c.tab)));
      }
    }
  // Several degrees of freedom with different masses: each force over its own mass.
  for (const Case& c : cases)
    expect_each_mass_divides_its_own_force(
        [&c](const wb::Dynamics& dd, double h, wb::State& y, wb::Workspace& ws) {
          wb::explicit_rk_step(c.tab, dd, h, y, ws);
        },
        0.3, c.factor, std::string(c.formula) + " (the " + c.tab.name + " tableau)",
        "each slope is A^-1 f: force i divided by mass i (wb::slope does it), not every force by "
        "the first mass d.m[0] or by the total mass");
}

WB_TEST(ExplicitRK, ReachesTheOrderOfItsTableau, 3, "explicit_rk_step") {
  const CubicSpring p{0.8, 2.0, 1.5, 0.3};
  const double T = 5.0;
  const wb::Dynamics d = p.dynamics();
  const wb::State y0 = state(1.2, -0.5);
  const Eigen::Vector2d ref = wb::test::gsl_solve_at(p.ode(), Eigen::Vector2d(1.2, -0.5), 0.0, T);
  struct Case {
    wb::ButcherTableau tab;
    double order, dt0;
    int levels;
  };
  const Case cases[] = {{wb::ButcherTableau::forward_euler(), 1, 2e-3, 4},
                        {wb::ButcherTableau::midpoint(), 2, 0.02, 4},
                        {wb::ButcherTableau::kutta3(), 3, 0.025, 3},
                        {wb::ButcherTableau::three_eighths(), 4, 0.025, 3},
                        {wb::ButcherTableau::rk4(), 4, 0.025, 3},
                        {ralston3(), 3, 0.025, 3}};
  for (const Case& c : cases) {
    const Sweep s = sweep([&](double dt, long n) { return rk_run(c.tab, d, y0, dt, n); }, ref, T,
                          c.dt0, c.levels);
    EXPECT_TRUE(has_order("explicit RK with the " + c.tab.name + " tableau on " + p.describe() +
                              " at t = 5",
                          s, c.order, tableau_hint(c.tab)));
  }
}
