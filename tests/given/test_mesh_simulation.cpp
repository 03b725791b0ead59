// Tests of chapter 7's given driver (not graded, reference build): a free mesh at rest falls
// exactly with g (translations are in K's null space), pinned vertices stay put, the energies
// add up, bad arguments are refused, and chapter 3's backward Euler steps through it.
#include "euler.h"
#include "simulate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {
const Eigen::Vector3d g(0.0, 0.0, -9.81);
}

TEST(Simulation, AFreeMeshAtRestFallsWithG) {
  const wb::Mesh cloth = wb::grid_cloth(4, 4, 1.0, 1.0, {100.0, 30.0, 5.0}, 0.2);
  wb::Simulation sim(wb::Scene(cloth, Eigen::VectorXi(0), g, 0.01));
  const auto frames = sim.run(wb::rest_state(sim.scene()), 50, 10);
  ASSERT_EQ(frames.size(), 6u);
  const wb::MeshState& end = frames.back();
  for (Eigen::Index i = 0; i < cloth.vertices(); ++i) {
    EXPECT_NEAR(end.v[3 * i + 2], -9.81 * 0.5, 1e-9);
    // Implicit Euler: z after N steps is -g dt^2 N (N + 1) / 2.
    EXPECT_NEAR(end.q[3 * i + 2], -9.81 * 1e-4 * 50 * 51 / 2, 1e-9);
  }
}

TEST(Simulation, KeepsPinnedVerticesAndFindsTheForceResidual) {
  const wb::Mesh cloth = wb::grid_cloth(5, 4, 1.0, 0.8, {300.0, 60.0, 10.0}, 0.3);
  wb::Simulation sim(wb::Scene(cloth, wb::top_corners(5, 4), g, 1.0 / 30));
  const wb::MeshState start = wb::rest_state(sim.scene());
  const auto frames = sim.run(start, 90, 30);
  for (const auto& s : frames)
    for (Eigen::Index p = 0; p < 2; ++p) {
      const int i = sim.scene().pinned[p];
      EXPECT_EQ(s.q.segment<3>(3 * i), start.q.segment<3>(3 * i));
    }
  EXPECT_EQ(sim.free_force(start.q).size(), 3 * (20 - 2));
  EXPECT_NEAR(sim.free_force(start.q).sum(), -9.81 * 0.3 * 18 / 20, 1e-12);  // only gravity
}

TEST(Simulation, EnergiesAddUp) {
  const wb::Mesh c = wb::chain(3, 0.5, 40.0, 0.2);
  const wb::Scene scene(c, Eigen::VectorXi(0), g, 0.01);
  wb::MeshState s = wb::rest_state(scene);
  s.q[3 * 2] += 0.1;   // stretch the last spring by 0.1
  s.q[2] += 2.0;       // lift vertex 0 by 2 (stretches the first spring too)
  s.v[4] = 3.0;
  const wb::MeshEnergy e = wb::mesh_energy(scene, s);
  EXPECT_NEAR(e.T, 0.5 * 0.2 * 9.0, 1e-12);
  EXPECT_NEAR(e.V_gravity, 0.2 * 9.81 * 2.0, 1e-12);
  const double l1 = std::hypot(0.5, 2.0);
  EXPECT_NEAR(e.V_springs, 20.0 * ((l1 - 0.5) * (l1 - 0.5) + 0.01), 1e-12);
  EXPECT_NEAR(e.total(), e.T + e.V_springs + e.V_gravity, 1e-15);
}

TEST(Simulation, RefusesBadArguments) {
  const wb::Mesh c = wb::chain(3, 0.5, 40.0, 0.2);
  wb::Simulation sim(wb::Scene(c, Eigen::VectorXi(0), g, 0.01));
  wb::MeshState s = wb::rest_state(sim.scene());
  EXPECT_THROW(sim.run(s, -1), std::invalid_argument);
  EXPECT_THROW(sim.run(s, 10, 0), std::invalid_argument);
  s.v.resize(4);
  EXPECT_THROW(sim.step(s), std::invalid_argument);
}

TEST(Simulation, StepsChapter3sBackwardEulerAsWbIntegrateDoes) {
  // wb::Integrator::backward_euler: chapter 3's dense step on the scene as a wb::Dynamics,
  // through the driver's whole-step stage, the same steps as wb::integrate takes
  const wb::Mesh c = wb::chain(6, 0.1, 300.0, 0.02);
  const wb::Scene scene(c, Eigen::VectorXi::Constant(1, 0), g, 0.005, wb::Integrator::backward_euler);
  wb::Simulation sim(scene);
  const wb::MeshState rest = wb::rest_state(scene);
  const wb::MeshState end = sim.run(rest, 40, 40).back();
  const wb::State expected = wb::integrate({"backward Euler", wb::backward_euler_step},
                                           wb::mesh_dynamics(scene), wb::State(rest.q, rest.v), 0.005, 40);
  EXPECT_EQ((end.q - expected.q).lpNorm<Eigen::Infinity>(), 0.0) << "positions after 40 steps";
  EXPECT_EQ((end.v - expected.v).lpNorm<Eigen::Infinity>(), 0.0) << "velocities after 40 steps";
  EXPECT_GT((end.q - rest.q).lpNorm<Eigen::Infinity>(), 1e-3) << "the chain should have fallen";
  EXPECT_EQ(sim.stable_dt_bound(), std::numeric_limits<double>::infinity()) << "stable at every dt";
  EXPECT_STREQ(wb::name(scene.integrator), "backward Euler");
}
