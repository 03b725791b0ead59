// Stability stress tests with fixed thresholds (no timings). Not graded (label "stress").
//   * the largest stable z = h w by bisection: symplectic Euler 2, RK4 2 sqrt 2 (within 0.5%),
//     measured by running chapter 3/4's steps through the given driver until it reports
//     wb::Diverged; forward Euler and Heun grow at every z, backward Euler decays;
//   * the stiff cloth 32 x 32, k = 1e2 ... 1e8, dt = 1/30, 1000 steps of the linearly-implicit
//     step: no NaN, total energy never above the start's;
//   * explicit methods on that cloth fail as a reported wb::Diverged (step, stable-dt bound);
//   * symplectic Euler over 1e8 steps stays in its analytic energy band;
//   * the largest stable step on a nonlinear chain against the linearised theory.
#include "euler.h"
#include "runge_kutta.h"
#include "spring_1d.h"
#include "wb/sim/oscillator.h"
#include "wb/sim/simulator.h"
#include "wb/mode_stability.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

namespace sim = wb::sim;
using Eigen::VectorXd;

// m = 0.5, k = 2: w = 2. A run of 4000 steps from (q, v) = (0.7, -0.3) is stable when the
// driver never reports Diverged (its energy bound: 1e6 times the start's).
const wb::Spring1D spring(0.5, 2.0);
const double w = 2.0;

bool stable_run(wb::Step step, const char* name, double z) {
  wb::IntegrateOptions options;
  options.energy_growth = 1e6;
  try {
    wb::integrate({name, step, 4}, wb::spring_dynamics(spring), wb::to_state({0.7, -0.3}), z / w,
                  4000, options);
    return true;
  } catch (const wb::Diverged&) {
    return false;
  }
}

TEST(Stability, SymplecticEulerIsStableUpToZEquals2) {
  const auto stable = [](double z) { return stable_run(wb::symplectic_euler_step, "symplectic Euler", z); };
  ASSERT_TRUE(stable(1.0));
  ASSERT_FALSE(stable(4.0));
  const double z = wb::bisect_largest_stable(stable, 1.0, 4.0, 1e-5);
  RecordProperty("measured_z", std::to_string(z));
  EXPECT_NEAR(z / 2.0, 1.0, 0.005) << "largest stable h w of symplectic Euler, theory 2";
}

TEST(Stability, BisectionRefusesABracketThatMissesTheLimit) {
  const auto stable = [](double z) { return z <= 2.0; };
  EXPECT_NEAR(wb::bisect_largest_stable(stable, 1.0, 4.0, 1e-9), 2.0, 1e-8);
  EXPECT_THROW(wb::bisect_largest_stable(stable, 2.5, 4.0, 1e-6), std::invalid_argument)
      << "unstable at both ends: the answer is not in [2.5, 4]";
  EXPECT_THROW(wb::bisect_largest_stable(stable, 0.5, 1.5, 1e-6), std::invalid_argument)
      << "stable at both ends: the answer is not in [0.5, 1.5]";
}

TEST(Stability, Rk4IsStableUpToZEquals2Sqrt2) {
  const auto stable = [](double z) { return stable_run(wb::rk4_step, "RK4", z); };
  ASSERT_TRUE(stable(1.0));
  ASSERT_FALSE(stable(4.0));
  const double z = wb::bisect_largest_stable(stable, 1.0, 4.0, 1e-5);
  RecordProperty("measured_z", std::to_string(z));
  EXPECT_NEAR(z / (2 * std::sqrt(2.0)), 1.0, 0.005) << "largest stable h w of RK4, theory 2 sqrt 2";
}

// Energy ratio over one step from a state that is neither at rest nor at q = 0.
double one_step_energy_ratio(wb::Step step, double z) {
  const wb::Dynamics d = wb::spring_dynamics(spring);
  const wb::State y0 = wb::to_state({0.7, -0.3});
  const wb::State y1 = wb::integrate({"m", step, 4}, d, y0, z / w, 1);
  return d.energy(y1) / d.energy(y0);
}

TEST(Stability, ForwardEulerAndHeunGrowAtEveryZ) {
  for (int e = -8; e <= 4; ++e) {
    const double z = std::pow(10.0, e / 4.0);  // 0.01 ... 10
    const double fe = one_step_energy_ratio(wb::forward_euler_step, z);
    const double heun = one_step_energy_ratio(wb::heun_step, z);
    EXPECT_GT(fe, 1.0) << "forward Euler must grow at z = " << z;
    EXPECT_GT(heun, 1.0) << "Heun must grow at z = " << z;
    EXPECT_NEAR(fe, 1 + z * z, 1e-12 * (1 + z * z)) << "forward Euler: |R(iz)|^2 = 1 + z^2";
    EXPECT_NEAR(heun, 1 + std::pow(z, 4) / 4, 1e-12 * (1 + std::pow(z, 4))) << "Heun: 1 + z^4/4";
  }
}

TEST(Stability, BackwardEulerDecaysAtEveryZ) {
  const wb::Dynamics d = wb::spring_dynamics(spring);
  for (int e = -8; e <= 8; ++e) {
    const double z = std::pow(10.0, e / 4.0);  // 0.01 ... 100
    const wb::State1D y1 = wb::backward_euler_1d(spring, {0.7, -0.3}, z / w);
    const double ratio = d.energy(wb::to_state(y1)) / d.energy(wb::to_state({0.7, -0.3}));
    EXPECT_LT(ratio, 1.0) << "backward Euler must decay at z = " << z;
    EXPECT_NEAR(ratio, 1 / (1 + z * z), 1e-12) << "backward Euler: 1 / (1 + z^2)";
    const double dense = one_step_energy_ratio(wb::backward_euler_step, z);
    EXPECT_NEAR(dense, ratio, 1e-12) << "the n-dof backward Euler step on the same spring";
  }
}

// Symplectic Euler conserves the modified energy E~ = 1/2 (v^2 + w^2 q^2 - h w^2 q v); the true
// energy stays in E~ [1 / (1 + hw/2), 1 / (1 - hw/2)]. 1e8 steps in a tight loop that tracks the
// band at every step (about half a second); rounding may move E~ by ~1e-16 a step at most.
TEST(Stability, SymplecticEulerStaysInItsEnergyBandFor1e8Steps) {
  const double w2 = 3.0, h = 0.07, hw = h * std::sqrt(w2);
  double q = 1.1, v = 0.4;
  const double E_mod = sim::symplectic_modified_energy(w2, h, q, v);
  double lo = 1e300, hi = -1e300;
  const long N = 100000000;
  for (long n = 0; n < N; ++n) {
    v -= h * w2 * q;
    q += h * v;
    const double E = 0.5 * (v * v + w2 * q * q);
    lo = std::min(lo, E), hi = std::max(hi, E);
  }
  RecordProperty("band", std::to_string(lo / E_mod) + " .. " + std::to_string(hi / E_mod));
  EXPECT_GE(lo, E_mod / (1 + hw / 2) * (1 - 1e-9)) << "energy below the band";
  EXPECT_LE(hi, E_mod / (1 - hw / 2) * (1 + 1e-9)) << "energy above the band";
  EXPECT_NEAR(sim::symplectic_modified_energy(w2, h, q, v) / E_mod, 1.0, 1e-7)
      << "the modified energy drifted over 1e8 steps";
  // the band is reached, not just respected: the orbit fills it
  EXPECT_LT(lo, E_mod / (1 + hw / 2) * (1 + 1e-3));
  EXPECT_GT(hi, E_mod / (1 - hw / 2) * (1 - 1e-3));
}

// The stiff hanging cloth: 32 x 32, 1 m, 1 kg, structural k, shear k/10, top corners pinned,
// gravity, dt = 1/30, 1000 steps from rest (energy 0). The scene uses the spring Hessian
// projected to its positive part (1 - l0/l clamped at 0) and the energy safeguard
// (max_newton_iterations = 20: a step that raised the energy continues with Newton iterations
// of backward Euler and a line search). With the exact Hessian, compressed springs make
// M - dt^2 K indefinite and the energy explodes; with the projected one but the plain step,
// the rotating stiff springs gain energy (up to 2e4 J at k = 1e8): bench/stability measures both.
class StiffCloth : public ::testing::TestWithParam<double> {};

TEST_P(StiffCloth, LinearlyImplicitStepStaysFiniteAndBelowTheStartEnergy) {
  const double k = GetParam();
  const int N = 32;
  sim::Setup d(wb::grid_cloth(N, N, 1.0, 1.0, {k, k / 10, 0.0}, 1.0), wb::top_corners(N, N),
                   Eigen::Vector3d(0, 0, -9.81), 1.0 / 30, wb::Integrator::linearly_implicit);
  d.hessian = sim::Hessian::projected;
  d.max_newton_iterations = 20;
  sim::Simulator s(d);
  RecordProperty("stages", s.stages());
  const double E0 = s.energy().total();
  double worst = -1e300;
  for (int n = 1; n <= 1000; ++n) {
    ASSERT_NO_THROW(s.step()) << "step " << n;
    ASSERT_TRUE(s.q().allFinite() && s.v().allFinite()) << "NaN at step " << n;
    worst = std::max(worst, s.energy().total() - E0);
    ASSERT_LE(s.energy().total(), E0 + 1e-9) << "energy above the start's at step " << n << ", k = " << k;
  }
  RecordProperty("max_energy_minus_start", std::to_string(worst));
  RecordProperty("extra_newton_iterations", std::to_string(s.times().newton));
  EXPECT_LT(s.energy().total(), E0 - 1.0) << "the cloth should have fallen and settled";
}

INSTANTIATE_TEST_SUITE_P(KFrom1e2To1e8, StiffCloth, ::testing::Values(1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8),
                         [](const auto& param) { return "k1e" + std::to_string(2 + static_cast<int>(param.index)); });

// The explicit methods on the stiff cloth (k = 1e4) at dt = 1/30 fail: Diverged, with the step
// and the stable-dt bound, never a crash.
TEST(Stability, ExplicitMethodsOnTheStiffClothReportDivergence) {
  const int N = 32;
  const wb::Integrator methods[] = {wb::Integrator::forward_euler, wb::Integrator::symplectic_euler,
                                     wb::Integrator::heun, wb::Integrator::rk4};
  for (wb::Integrator I : methods) {
    sim::Setup d(wb::grid_cloth(N, N, 1.0, 1.0, {1e4, 1e3, 0.0}, 1.0), wb::top_corners(N, N),
                     Eigen::Vector3d(0, 0, -9.81), 1.0 / 30, I);
    sim::Simulator s(d);
    try {
      s.run(1000);
      ADD_FAILURE() << sim::name(I) << " should diverge at dt = 1/30";
    } catch (const wb::Diverged& e) {
      const std::string what = e.what();
      EXPECT_GT(e.step(), 0);
      EXPECT_LT(e.step(), 1000);
      EXPECT_NE(what.find(sim::name(I)), std::string::npos) << what;
      const double bound = e.stable_dt_bound();
      if (I == wb::Integrator::forward_euler || I == wb::Integrator::heun) {
        EXPECT_EQ(bound, 0.0) << "undamped: unstable at every dt";
      } else {
        // omega_max^2 <= max over vertices of (sum of |K| row blocks) / m: a Gershgorin bound
        const double m = 1.0 / (N * N), omega_bound = std::sqrt(4 * (2 * 1e4 + 2 * 1e3) / m);
        const double theory = (I == wb::Integrator::rk4 ? 2 * std::sqrt(2.0) : 2.0) / omega_bound;
        EXPECT_GE(bound, theory * 0.999) << sim::name(I);
        EXPECT_LT(bound, 1.0 / 30) << sim::name(I) << ": the bound must explain the failure";
      }
      RecordProperty(std::string(sim::name(I)) + "_report", what);
    }
  }
}

// The largest stable dt on a nonlinear chain (12 particles, one end pinned, no gravity, a small
// perturbation of the rest state), measured by bisection over 3000-step runs, against the
// theory of its linearisation's top mode (omega_max by Lanczos): within 3%. A run is stable when
// its energy stays below 1e4 times the start's (an unstable top mode grows past that within a
// few hundred steps, even where the chain's nonlinearity later saturates it).
TEST(Stability, LargestStableStepOfAChainMatchesTheLinearTheory) {
  for (double k : {30.0, 3000.0}) {
    for (wb::Integrator I : {wb::Integrator::symplectic_euler, wb::Integrator::rk4}) {
      sim::Setup d(wb::chain(12, 0.1, k, 0.02), Eigen::VectorXi::Constant(1, 0), Eigen::Vector3d::Zero(),
                       1e-3, I);
      const sim::Simulator probe(d);
      const double theory = probe.stable_dt_bound();
      VectorXd q0 = probe.q();
      for (Eigen::Index i = 3; i < q0.size(); ++i) q0[i] += 1e-4 * std::sin(1.9 * static_cast<double>(i));
      const auto stable = [&](double dt) {
        sim::Setup e = d;
        e.dt = dt;
        sim::Simulator s(e);
        s.set_state(q0, VectorXd::Zero(q0.size()));
        const double E0 = s.energy().total();
        try {
          for (int n = 0; n < 3000; ++n) {
            s.step();
            if (!(s.energy().total() <= 1e4 * E0)) return false;
          }
          return true;
        } catch (const wb::Diverged&) {
          return false;
        }
      };
      ASSERT_TRUE(stable(0.5 * theory));
      ASSERT_FALSE(stable(1.5 * theory));
      const double measured = wb::bisect_largest_stable(stable, 0.5 * theory, 1.5 * theory, 1e-3);
      EXPECT_NEAR(measured / theory, 1.0, 0.03) << sim::name(I) << ", k = " << k;
    }
  }
}

}  // namespace
