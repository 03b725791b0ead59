// Anchors (wb/scene.h): a zero-rest-length spring from a vertex to a point fixed in space, the
// outside-force hook of both step drivers (the demo's mouse). The oracle is the scene it
// stands for: the same cloth with one more vertex, pinned at the anchor's point, and a spring of
// rest length 0 to it. Fast (sim/) == that scene == chapter 7's given driver, to 1e-10, for
// every solver, while anchored and after the release. Plain TESTs (label "stress").
#include "simulate.h"
#include "wb/sim/simulator.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <vector>

namespace {

namespace sim = wb::sim;
using Eigen::VectorXd;

const Eigen::Vector3d g(0, 0, -9.81);
const wb::Anchor pull{23, Eigen::Vector3d(0.7, -0.2, 0.25), 850.0};  // a free vertex, pulled

double max_diff(const VectorXd& a, const VectorXd& b) { return (a - b).cwiseAbs().maxCoeff(); }

// A damped hanging cloth, 7 x 6, projected Hessian (a pull compresses springs).
wb::Scene cloth_scene(double dt) {
  return wb::Scene(wb::grid_cloth(7, 6, 0.9, 0.7, {240.0, 45.0, 8.0}, 0.35), wb::top_corners(7, 6),
                   g, dt, 0.6, wb::Hessian::projected);
}

// The anchor as the scene it stands for: one more vertex, pinned at x*, and a spring of rest
// length 0 and stiffness k from it to the anchored vertex (its mass is never used: pinned).
sim::Setup with_anchor_vertex(sim::Setup d, const wb::Anchor& a) {
  wb::Mesh& mesh = d.mesh;
  const auto n = static_cast<int>(mesh.vertices());
  const auto j = static_cast<int>(mesh.springs());
  mesh.E.conservativeResize(j + 1, 2);
  mesh.E.row(j) << a.vertex, n;
  mesh.l0.conservativeResize(j + 1), mesh.k.conservativeResize(j + 1);
  mesh.l0[j] = 0, mesh.k[j] = a.k;
  mesh.X.conservativeResize(n + 1, 3);
  mesh.X.row(n) = a.target.transpose();
  mesh.m.conservativeResize(n + 1);
  mesh.m[n] = 1;
  d.pinned.conservativeResize(d.pinned.size() + 1);
  d.pinned[d.pinned.size() - 1] = n;
  return d;
}

// `anchored` steps pulled, then `free` steps released, from the rest state.
void pull_then_release(sim::Simulator& s, int anchored, int free) {
  s.set_anchors({pull});
  s.run(anchored);
  s.set_anchors({});
  s.run(free);
}

TEST(Anchors, ImplicitPullMatchesTheSceneItStandsForAndChapter7ForEverySolver) {
  const wb::Scene scene = cloth_scene(1.0 / 30);
  // the given driver (chapter 7's reference), anchored and released
  wb::Simulation reference(scene);
  reference.set_anchors({pull});
  const wb::MeshState held = reference.run(wb::rest_state(scene), 40, 40).back();
  reference.set_anchors({});
  const wb::MeshState released = reference.run(held, 20, 20).back();
  // the same 40 steps in the scene with the anchor's vertex and spring
  sim::Setup oracle_desc = with_anchor_vertex(sim::Setup(scene), pull);
  sim::Simulator oracle(oracle_desc);
  oracle.run(40);
  const Eigen::Index n3 = held.q.size();
  EXPECT_LT(max_diff(oracle.q().head(n3), held.q), 1e-10) << "the given driver's anchor";
  EXPECT_GT(max_diff(held.q, wb::rest_state(scene).q), 0.05) << "the pull should move the cloth";

  using P = sim::PreconditionedCG::Preconditioner;
  for (bool pattern : {true, false})
    for (sim::Solver solver : {sim::Solver::ldlt, sim::Solver::cg, sim::Solver::automatic}) {
      sim::Setup d(scene);
      d.solver = solver;
      d.preconditioner = P::multigrid;
      d.cg_tolerance = 1e-13;
      d.skips.pattern = pattern;
      sim::Simulator s(d);
      pull_then_release(s, 40, 20);
      EXPECT_LT(max_diff(s.q(), released.q), 1e-10) << sim::name(solver) << ", pattern once " << pattern;
      EXPECT_LT(max_diff(s.v(), released.v), 1e-10) << sim::name(solver) << ", pattern once " << pattern;
    }
}

// A linear scene factorises A once; an anchor changes A, so the anchored steps and the first one
// after the release factorise again, and the constant matrix is back after that.
TEST(Anchors, LinearSceneRefactorisesWhileAnchoredAndAfterTheRelease) {
  wb::Mesh cloth = wb::grid_cloth(7, 6, 0.9, 0.7, {240.0, 45.0, 8.0}, 0.35);
  cloth.l0.setZero();
  const wb::Scene scene(cloth, wb::top_corners(7, 6), g, 1.0 / 30);
  wb::Simulation reference(scene);
  reference.set_anchors({pull});
  wb::MeshState s_ref = reference.run(wb::rest_state(scene), 25, 25).back();
  reference.set_anchors({});
  s_ref = reference.run(s_ref, 25, 25).back();
  for (sim::Solver solver : {sim::Solver::ldlt, sim::Solver::cg}) {
    sim::Setup d(scene);
    d.solver = solver;
    d.cg_tolerance = 1e-14;
    sim::Simulator once(d);
    ASSERT_NE(once.stages().find("factorised once"), std::string::npos) << once.stages();
    pull_then_release(once, 25, 25);
    EXPECT_LT(max_diff(once.q(), s_ref.q), 1e-10) << sim::name(solver);
    EXPECT_LT(max_diff(once.v(), s_ref.v), 1e-10) << sim::name(solver);
  }
}

// Every explicit integrator adds the anchor's force (RK4 leaves its fused form for it).
TEST(Anchors, ExplicitPullMatchesTheSceneItStandsFor) {
  const wb::Scene scene = cloth_scene(2e-4);
  for (wb::Integrator I : {wb::Integrator::symplectic_euler, wb::Integrator::heun, wb::Integrator::rk4})
    for (double damping : {0.0, 0.6}) {
      sim::Setup d(wb::with_integrator(scene, I));
      d.damping = damping;
      sim::Simulator oracle(with_anchor_vertex(d, pull));
      sim::Simulator s(d);
      s.set_anchors({pull});
      s.run(400);
      oracle.run(400);
      EXPECT_LT(max_diff(s.q(), oracle.q().head(s.q().size())), 1e-10) << sim::name(I) << ", damping " << damping;
      EXPECT_LT(max_diff(s.v(), oracle.v().head(s.v().size())), 1e-10) << sim::name(I) << ", damping " << damping;
    }
}

TEST(Anchors, PinnedVertexStaysPutAndBadAnchorsAreRefused) {
  const wb::Scene scene = cloth_scene(1.0 / 30);
  sim::Simulator s(scene);
  const int pin = scene.pinned[0];
  s.set_anchors({{pin, Eigen::Vector3d(3, 3, 3), 1e4}});
  s.run(10);
  EXPECT_EQ(s.q().segment<3>(3 * pin), wb::rest_state(scene).q.segment<3>(3 * pin));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto refused = [&](const wb::Anchor& a, const char* why) {
    EXPECT_THROW(s.set_anchors({a}), std::invalid_argument) << why;
    wb::Simulation textbook(scene);
    EXPECT_THROW(textbook.set_anchors({a}), std::invalid_argument) << why;
  };
  refused({42, Eigen::Vector3d::Zero(), 10}, "vertex out of range");
  refused({-1, Eigen::Vector3d::Zero(), 10}, "negative vertex");
  refused({3, Eigen::Vector3d(nan, 0, 0), 10}, "target not finite");
  refused({3, Eigen::Vector3d::Zero(), 0}, "stiffness 0");
  sim::Setup guarded(scene);
  guarded.max_newton_iterations = 4;
  sim::Simulator safeguarded(guarded);
  EXPECT_THROW(safeguarded.set_anchors({pull}), std::invalid_argument);
}

// A state whose forces overflow (a vertex 1e200 m away: l^2 is infinite) diverges as such,
// whichever solver: wb::Diverged, not CG's "not positive definite" nor a silent no-op.
TEST(Anchors, ForcesThatOverflowAreReportedAsDivergedByEverySolver) {
  const wb::Scene scene = cloth_scene(1.0 / 30);
  for (sim::Solver solver : {sim::Solver::ldlt, sim::Solver::cg, sim::Solver::automatic}) {
    sim::Setup d(scene);
    d.solver = solver;
    sim::Simulator s(d);
    VectorXd q = s.q();
    q[0] = 1e200;
    s.set_state(q, s.v());
    EXPECT_THROW(s.step(), wb::Diverged) << sim::name(solver);
  }
}

}  // namespace
