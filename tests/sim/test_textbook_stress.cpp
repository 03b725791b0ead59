// The textbook step never gains energy silently: chapter 7's given driver wb::Simulation on a
// stiff hanging cloth (structural k, shear k/10, top corners pinned, gravity, dt = 1/30, from
// rest). With the projected spring Hessian (1 - l0/l clamped at 0) the cloth never ends above
// its starting energy; with the exact one, compressed springs make P (M - dt^2 K) P^T
// indefinite and the driver stops with wb::IndefiniteStep, naming the step, the smallest pivot
// and the cures, before the energy runs away. And the article's own scene, run with wb::Scene's
// defaults, never gains energy. Plain TESTs (not graded), label "stress".
#include "simulate.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

namespace {

const Eigen::Vector3d g(0.0, 0.0, -9.81);

wb::Scene stiff_cloth(int N, double k, wb::Hessian hessian) {
  return wb::Scene(wb::grid_cloth(N, N, 1.0, 1.0, {k, k / 10, 0.0}, 1.0), wb::top_corners(N, N),
                   g, 1.0 / 30, 0.0, hessian);
}

// 10 x 10 over 1000 steps; 32 x 32 over 200 (the textbook step assembles by triplets and
// factorises from scratch, 24 ms a step at 32 x 32: 1000 steps would take 24 s of CPU a
// stiffness, 3 minutes for the seven; by step 150 every cloth has settled within 1.5 J).
int steps_for(int N) { return N <= 10 ? 1000 : 200; }

// The smallest eigenvalue of the step's matrix P (M - dt^2 K) P^T at q, dense: the oracle of
// the driver's LDL^T check (Sylvester: as many negative pivots as negative eigenvalues).
double smallest_eigenvalue(const wb::Scene& scene, const Eigen::VectorXd& q) {
  const wb::Mesh& mesh = scene.mesh;
  const Eigen::MatrixXd P(wb::selection_matrix(static_cast<int>(mesh.vertices()), scene.pinned));
  const Eigen::MatrixXd A =
      P * (Eigen::MatrixXd(wb::mass_matrix(mesh.m)) -
           scene.dt * scene.dt * Eigen::MatrixXd(wb::assemble_stiffness(q, mesh.E, mesh.l0, mesh.k))) *
      P.transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues()[0];
}

}  // namespace

class ProjectedHessianCloth : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(ProjectedHessianCloth, NeverEndsAboveItsStartingEnergy) {
  const auto [N, exponent] = GetParam();
  const double k = std::pow(10.0, exponent);
  wb::Simulation sim(stiff_cloth(N, k, wb::Hessian::projected));
  wb::MeshState s = wb::rest_state(sim.scene());
  const double E0 = wb::mesh_energy(sim.scene(), s).total();
  double worst = -1e300;
  const int steps = steps_for(N);
  for (int n = 1; n <= steps; ++n) {
    ASSERT_NO_THROW(s = sim.step(s)) << "step " << n << ", k = " << k;
    worst = std::max(worst, wb::mesh_energy(sim.scene(), s).total() - E0);
  }
  const double E_end = wb::mesh_energy(sim.scene(), s).total();
  RecordProperty("max_energy_minus_start", std::to_string(worst));
  RecordProperty("end_energy_minus_start", std::to_string(E_end - E0));
  EXPECT_LE(E_end, E0) << N << " x " << N << " cloth, k = " << k << ", " << steps
                       << " steps: ends " << E_end - E0 << " J above its start (at most "
                       << worst << " J above on the way)";
}

INSTANTIATE_TEST_SUITE_P(KFrom1e2To1e8, ProjectedHessianCloth,
                         ::testing::Combine(::testing::Values(10, 32), ::testing::Range(2, 9)),
                         [](const auto& p) {
                           return "N" + std::to_string(std::get<0>(p.param)) + "_k1e" +
                                  std::to_string(std::get<1>(p.param));
                         });

// The measurement: 10 x 10, k = 1e5, the exact Hessian gained energy in 141 of 300
// steps and ended 8e9 J up (its step matrix reached the smallest eigenvalue -12.5). Now the
// driver stops at the first step whose matrix is indefinite (a dense eigenvalue oracle says
// which), a few joules from the start.
TEST(ExactHessianCloth, TheDriverStopsAtTheFirstIndefiniteStepBeforeTheEnergyRunsAway) {
  wb::Simulation sim(stiff_cloth(10, 1e5, wb::Hessian::exact));
  wb::MeshState s = wb::rest_state(sim.scene());
  const double E0 = wb::mesh_energy(sim.scene(), s).total();
  double worst = -1e300;
  for (int n = 1; n <= 300; ++n) {
    const double lambda_min = smallest_eigenvalue(sim.scene(), s.q);
    try {
      s = sim.step(s);
    } catch (const wb::IndefiniteStep& e) {
      RecordProperty("stopped_before_step", std::to_string(e.step()));
      RecordProperty("smallest_pivot", std::to_string(e.pivots().smallest));
      RecordProperty("smallest_eigenvalue", std::to_string(lambda_min));
      RecordProperty("max_energy_minus_start", std::to_string(worst));
      EXPECT_EQ(e.step(), n);
      EXPECT_LT(lambda_min, 0.0) << "the driver stopped at step " << n << " on a positive definite matrix";
      EXPECT_LT(e.pivots().smallest, 0.0);
      EXPECT_LT(worst, 10.0) << "the energy ran away before the driver said so";
      const std::string what = e.what();
      for (const char* part : {"before step", "indefinite", "smallest", "smaller dt",
                               "projected spring Hessian", "1 - l0/l clamped at 0"})
        EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' missing in: " << what;
      return;
    }
    ASSERT_GT(lambda_min, 0.0) << "step " << n << " was taken on an indefinite matrix, silently";
    worst = std::max(worst, wb::mesh_energy(sim.scene(), s).total() - E0);
  }
  FAIL() << "300 steps with the exact Hessian and no IndefiniteStep; the energy rose by up to "
         << worst << " J";
}

// The article's own chapter 7 scene (plots/07_pins.cpp's hanging cloth): 15 x 15 vertices, 1 m,
// 0.3 kg in all, k = 800 / 200 / 40 (structural / shear / bend), dt = 1/30, pinned at the two
// top corners, from rest, built with wb::Scene's defaults and nothing else (so the projected
// spring Hessian, the default: with the exact one the step matrix has one pivot of -1e-5 before
// step 6 and the driver refuses it). A student following the article runs it as written: 300
// steps, no exception, and the total energy never rises from one step to the next.
TEST(ArticleCloth, RunsThreeHundredStepsWithTheScenesDefaultsAndNeverGainsEnergy) {
  const wb::Scene scene(wb::grid_cloth(15, 15, 1.0, 1.0, {800.0, 200.0, 40.0}, 0.3),
                        wb::top_corners(15, 15), g, 1.0 / 30);
  wb::Simulation sim(scene);
  wb::MeshState s = wb::rest_state(scene);
  double E_previous = wb::mesh_energy(scene, s).total();
  const double E0 = E_previous;
  double largest_rise = -1e300;
  for (int n = 1; n <= 300; ++n) {
    ASSERT_NO_THROW(s = sim.step(s)) << "step " << n << " of the article's scene";
    const double E = wb::mesh_energy(scene, s).total();
    largest_rise = std::max(largest_rise, E - E_previous);
    E_previous = E;
  }
  RecordProperty("largest_rise_in_one_step", std::to_string(largest_rise));
  RecordProperty("end_energy_minus_start", std::to_string(E_previous - E0));
  EXPECT_LE(largest_rise, 0.0) << "the article's scene gained " << largest_rise
                               << " J in one step (expected no rise in any of the 300)";
  EXPECT_LT(E_previous, E0) << "expected the cloth to end below its starting energy " << E0
                            << " J (it fell and swung), got " << E_previous << " J";
}
