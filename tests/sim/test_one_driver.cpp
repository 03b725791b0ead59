// The workbook's one step driver (wb/step_driver.h) on its two kernel sets: the README's C++
// example as written, a user's own driver on the fast kernels, and the driver's rules (the
// step count, the stable bound) seen through wb::StepDriver whichever kernels run.
#include "simulate.h"
#include "wb/sim/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

double max_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>();
}

}  // namespace

TEST(OneDriver, TheReadmesExampleRunsAndItsTwoKernelSetsAgree) {
  // README.md, "Your own scene", in C++ (10 steps of each instead of 1 and 100)
  wb::Scene scene(wb::grid_cloth(32, 32, 1.0, 1.0, {800, 200, 40}, 0.3), wb::top_corners(32, 32),
                  Eigen::Vector3d(0, 0, -9.81), 1.0 / 30, /*damping*/ 0.1, wb::Hessian::projected);
  wb::Simulation textbook(scene);
  wb::MeshState s = wb::rest_state(scene);
  for (int n = 0; n < 10; ++n) s = textbook.step(s);
  wb::sim::Simulator fast(scene);
  fast.run(10);
  EXPECT_LT(max_difference(s.q, fast.q()), 1e-10) << "positions after 10 steps";
  EXPECT_LT(max_difference(s.v, fast.v()), 1e-9) << "velocities after 10 steps";
  EXPECT_NEAR(wb::mesh_energy(scene, s).total(), fast.energy().total(), 1e-9);
  EXPECT_LT(fast.energy().total(), 0) << "the cloth fell: gravity's energy went down";
}

TEST(OneDriver, AUsersDriverOnTheFastKernelsStepsAsTheSimulator) {
  wb::Scene scene(wb::grid_cloth(8, 8, 0.5, 0.5, {300, 60, 10}, 0.1), wb::top_corners(8, 8),
                  Eigen::Vector3d(0, 0, -9.81), 0.01, 0.2);
  wb::StepDriver driver(wb::sim::fast_kernels(scene));
  Eigen::VectorXd q = wb::flatten(scene.mesh.X), v = Eigen::VectorXd::Zero(q.size());
  for (int n = 0; n < 50; ++n) driver.step(q, v);
  wb::sim::Simulator sim(scene);
  sim.run(50);
  EXPECT_EQ(max_difference(q, sim.q()), 0) << "the same kernels through the same driver";
  EXPECT_EQ(driver.steps_taken(), 50);
  EXPECT_EQ(driver.kernels_description(), "fast engine (sim/, LDLT)");
}

TEST(OneDriver, CountsStepsAndBoundsDtAlikeWhicheverKernelsRun) {
  wb::Scene scene(wb::grid_cloth(6, 6, 0.5, 0.5, {100, 20, 5}, 0.1), wb::top_corners(6, 6),
                  Eigen::Vector3d(0, 0, -9.81), 0.001, wb::Integrator::symplectic_euler);
  wb::Simulation textbook(scene);
  wb::sim::Simulator fast(scene);
  const wb::StepDriver& a = textbook;
  const wb::StepDriver& b = fast;
  const double omega_a = a.max_frequency(), omega_b = b.max_frequency();
  EXPECT_NEAR(omega_a, omega_b, 1e-3 * omega_b) << "power iteration (chapters) vs Lanczos (sim/)";
  EXPECT_NEAR(a.stable_dt_bound(), 2 / omega_a, 1e-9 / omega_a) << "symplectic Euler: 2 / omega_max";
  EXPECT_NEAR(a.stable_dt_bound(), b.stable_dt_bound(), 1e-3 * b.stable_dt_bound());
  wb::MeshState s = wb::rest_state(scene);
  for (int n = 0; n < 7; ++n) s = textbook.step(s);
  fast.run(7);
  EXPECT_EQ(a.steps_taken(), 7);
  EXPECT_EQ(b.steps_taken(), 7);
}

TEST(OneDriver, TheArticlesSceneRunsWithTheScenesDefaultsOnBothKernelSets) {
  // chapter 7's cloth as the article builds it (tests/sim/test_textbook_stress.cpp runs it 300
  // steps on the chapters' functions): wb::Scene's defaults, the projected Hessian among them
  const wb::Scene scene(wb::grid_cloth(15, 15, 1.0, 1.0, {800, 200, 40}, 0.3), wb::top_corners(15, 15),
                        Eigen::Vector3d(0, 0, -9.81), 1.0 / 30);
  ASSERT_EQ(scene.hessian, wb::Hessian::projected) << "wb::Scene's default spring Hessian";
  wb::sim::Simulator fast(scene);
  double E_previous = fast.energy().total(), largest_rise = -1e300;
  for (int n = 1; n <= 300; ++n) {
    ASSERT_NO_THROW(fast.step()) << "step " << n;
    largest_rise = std::max(largest_rise, fast.energy().total() - E_previous);
    E_previous = fast.energy().total();
  }
  EXPECT_LE(largest_rise, 0.0) << "expected no step to gain energy, the largest rise was " << largest_rise << " J";
  wb::Simulation textbook(scene);
  wb::MeshState s = wb::rest_state(scene);
  wb::sim::Simulator again(scene);
  for (int n = 0; n < 20; ++n) s = textbook.step(s), again.step();
  EXPECT_LT(max_difference(s.q, again.q()), 1e-10) << "the two kernel sets after 20 steps";
}

TEST(OneDriver, TheFastKernelsRefuseBackwardEulerAndSayWhichKernelsTakeIt) {
  const wb::Scene scene(wb::chain(5, 0.1, 50.0, 0.01), Eigen::VectorXi::Constant(1, 0),
                        Eigen::Vector3d(0, 0, -9.81), 0.01, wb::Integrator::backward_euler);
  try {
    wb::sim::Simulator fast(scene);
    FAIL() << "expected std::invalid_argument for backward Euler on the fast kernels";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const char* words : {"backward Euler", "wb::textbook_kernels", "linearly_implicit"})
      EXPECT_NE(what.find(words), std::string::npos) << "expected \"" << words << "\" in: " << what;
  }
  EXPECT_NO_THROW(wb::Simulation(scene).step(wb::rest_state(scene))) << "the chapters' kernels take it";
}
