// Tests of the workbook's one step driver (wb/step_driver.h, given code, not graded) on
// scripted kernels: what the driver decides whichever kernels it runs (the order of the stages,
// the check of the pivots before the solve, the step asked again, divergence and its bound),
// independently of the chapters' kernels and the fast ones (tests/sim compares those two).
#include "wb/mode_stability.h"
#include "wb/step_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// Two unit masses joined by one spring, vertex 0 pinned.
wb::Scene two_masses(wb::Integrator integrator, double damping = 0) {
  Eigen::MatrixXd X(2, 3);
  X << 0, 0, 0, 1, 0, 0;
  Eigen::MatrixXi E(1, 2);
  E << 0, 1;
  wb::Scene scene(wb::mesh_from_springs(X, E, 100.0, 1.0), Eigen::VectorXi::Constant(1, 0), Eigen::Vector3d::Zero(), 0.01, damping);
  return wb::with_integrator(scene, integrator);
}

// Kernels that record the stages called and do what the test scripts: v += 1 on each solve
// or explicit step (q += dt v), pivots as given, a solve that asks for the step again once.
struct Script {
  std::vector<std::string> calls;
  std::optional<wb::StepMatrixPivots> pivots;
  int retries = 0;          // solve returns false this many times first
  double v_after = 1;       // the velocity the step leaves
  double omega = 10;        // max_frequency
  long last_step = 0;       // the step number the kernels were told
  std::size_t anchors = 0;  // how many anchors the last stage saw
};

class ScriptedKernels final : public wb::StepKernels {
 public:
  ScriptedKernels(const wb::Scene& scene, Script& script) : scene_(scene), s_(script) {}
  const wb::Scene& scene() const override { return scene_; }
  void whole_step(const std::vector<wb::Anchor>& anchors, Eigen::VectorXd& q,
                  Eigen::VectorXd& v) override {
    s_.calls.push_back("explicit"), s_.anchors = anchors.size();
    v.setConstant(s_.v_after), q += scene_.dt * v;
  }
  void assemble(long step, const std::vector<wb::Anchor>& anchors, const Eigen::VectorXd&,
                const Eigen::VectorXd&) override {
    s_.calls.push_back("assemble"), s_.last_step = step, s_.anchors = anchors.size();
  }
  std::optional<wb::StepMatrixPivots> factorise() override {
    s_.calls.push_back("factorise");
    return s_.pivots;
  }
  bool solve(Eigen::VectorXd& q, Eigen::VectorXd& v) override {
    s_.calls.push_back("solve");
    if (s_.retries > 0) return --s_.retries, false;
    v.setConstant(s_.v_after), q += scene_.dt * v;
    return true;
  }
  double max_frequency(const Eigen::VectorXd&) const override { return s_.omega; }
  wb::MeshEnergy energy(const Eigen::VectorXd&, const Eigen::VectorXd& v) const override {
    wb::MeshEnergy e;
    e.T = 0.5 * v.squaredNorm();  // unit masses
    return e;
  }
  std::string description() const override { return "scripted"; }

 private:
  wb::Scene scene_;
  Script& s_;
};

wb::StepMatrixPivots pivots_of(const Eigen::VectorXd& D) { return wb::step_matrix_pivots(D, true); }

struct Driven {
  Script script;
  wb::StepDriver driver;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6), v = Eigen::VectorXd::Zero(6);
  explicit Driven(const wb::Scene& scene, Script s = {})
      : script(std::move(s)), driver(std::make_unique<ScriptedKernels>(scene, script)) {}
};

std::string joined(const std::vector<std::string>& calls) {
  std::string out;
  for (const std::string& c : calls) out += (out.empty() ? "" : " ") + c;
  return out;
}

}  // namespace

TEST(StepDriver, TakesAnImplicitStepAsAssembleFactoriseSolve) {
  Driven run(two_masses(wb::Integrator::linearly_implicit));
  run.driver.step(run.q, run.v);
  run.driver.step(run.q, run.v);
  EXPECT_EQ(joined(run.script.calls), "assemble factorise solve assemble factorise solve");
  EXPECT_EQ(run.script.last_step, 2) << "the kernels are told the number of the step being taken";
  EXPECT_EQ(run.driver.steps_taken(), 2);
  EXPECT_DOUBLE_EQ(run.q[0], 0.02);
}

TEST(StepDriver, TakesAnExplicitStepInOneStage) {
  Driven run(two_masses(wb::Integrator::rk4));
  run.driver.step(run.q, run.v);
  EXPECT_EQ(joined(run.script.calls), "explicit");
}

TEST(StepDriver, RefusesAnIndefiniteMatrixBeforeTheSolveAndLeavesTheStateAlone) {
  Script script;
  script.pivots = pivots_of((Eigen::VectorXd(3) << 0.1, -12.5, 3.0).finished());
  Driven run(two_masses(wb::Integrator::linearly_implicit), script);
  run.q.setConstant(0.5);
  try {
    run.driver.step(run.q, run.v);
    FAIL() << "expected wb::IndefiniteStep";
  } catch (const wb::IndefiniteStep& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("before step 1"), std::string::npos) << what;
    EXPECT_NE(what.find("P (M - dt^2 K) P^T"), std::string::npos) << "a pinned scene: " << what;
    EXPECT_NE(what.find("-12.5"), std::string::npos) << "the smallest pivot: " << what;
    EXPECT_NE(what.find("projected"), std::string::npos) << "the cure: " << what;
  }
  EXPECT_EQ(joined(run.script.calls), "assemble factorise") << "no solve on a refused matrix";
  EXPECT_TRUE((run.q.array() == 0.5).all() && (run.v.array() == 0).all());
  EXPECT_EQ(run.driver.steps_taken(), 0);
}

TEST(StepDriver, RefusesASingularMatrixToo) {
  Script script;
  script.pivots = pivots_of((Eigen::VectorXd(2) << 1.0, 1e-17).finished());
  Driven run(two_masses(wb::Integrator::linearly_implicit), script);
  EXPECT_THROW(run.driver.step(run.q, run.v), wb::IndefiniteStep);
}

TEST(StepDriver, AssemblesAgainWhenTheKernelsAskForTheStepAgain) {
  Script script;
  script.retries = 1;  // e.g. CG failed and the kernels switched to LDL^T
  Driven run(two_masses(wb::Integrator::linearly_implicit), script);
  run.driver.step(run.q, run.v);
  EXPECT_EQ(joined(run.script.calls), "assemble factorise solve assemble factorise solve");
  EXPECT_EQ(run.driver.steps_taken(), 1);
}

TEST(StepDriver, GivesTheKernelsItsAnchorsAndRefusesOnesOutOfRange) {
  Driven run(two_masses(wb::Integrator::linearly_implicit));
  run.driver.set_anchors({wb::Anchor{1, Eigen::Vector3d(1, 1, 0), 5.0}});
  run.driver.step(run.q, run.v);
  EXPECT_EQ(run.script.anchors, 1u);
  EXPECT_THROW(run.driver.set_anchors({wb::Anchor{2, Eigen::Vector3d::Zero(), 5.0}}), std::invalid_argument);
  EXPECT_EQ(run.driver.anchors().size(), 1u) << "a refused set leaves the anchors as they were";
}

TEST(StepDriver, SaysAtWhichStepAStateStoppedBeingFiniteAndTheStableBound) {
  Script script;
  script.v_after = std::numeric_limits<double>::quiet_NaN();
  Driven run(two_masses(wb::Integrator::symplectic_euler), script);
  try {
    run.driver.step(run.q, run.v);
    FAIL() << "expected wb::Diverged";
  } catch (const wb::Diverged& e) {
    EXPECT_EQ(e.step(), 1);
    const std::string what = e.what();
    EXPECT_NE(what.find("symplectic Euler"), std::string::npos) << what;
    EXPECT_NEAR(e.stable_dt_bound(), 0.2, 1e-9) << "2 / omega_max = 2 / 10";
    EXPECT_NE(what.find("dt < 0.2"), std::string::npos) << what;
  }
}

TEST(StepDriver, CountsAKineticEnergyAboveTheLimitAsDiverged) {
  Script script;
  script.v_after = 10;  // T = 1/2 (2 m) 3 * 100 = 300, from a start at rest (E_0 = 0: T_max = growth)
  Driven run(two_masses(wb::Integrator::rk4), script);
  run.driver.set_divergence({299});
  EXPECT_THROW(run.driver.step(run.q, run.v), wb::Diverged);
  EXPECT_EQ(run.driver.kinetic_limit(), 299) << "growth * max(|E_0|, 1 J) with E_0 = 0";
  Driven fine(two_masses(wb::Integrator::rk4), script);
  fine.driver.set_divergence({301});
  EXPECT_NO_THROW(fine.driver.step(fine.q, fine.v));
  EXPECT_THROW(fine.driver.set_divergence({0}), std::invalid_argument);
}

TEST(StepDriver, HasADefaultDivergenceRuleMeasuredFromTheStart) {
  Script script;
  script.v_after = 1e7;  // T = 1/2 (2 m) 3 * 1e14 = 3e14 J, above 1e12 * max(|E_0|, 1 J)
  Driven run(two_masses(wb::Integrator::linearly_implicit), script);
  EXPECT_EQ(run.driver.kinetic_limit(), std::numeric_limits<double>::infinity()) << "before the start";
  try {
    run.driver.step(run.q, run.v);
    FAIL() << "expected wb::Diverged from the default rule";
  } catch (const wb::Diverged& e) {
    EXPECT_EQ(e.step(), 1);
    EXPECT_NE(std::string(e.what()).find("linearly-implicit Euler diverged at step 1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(run.driver.kinetic_limit(), wb::DivergenceRule::kDefaultGrowth) << "E_0 = 0 at rest";
  Driven moving(two_masses(wb::Integrator::linearly_implicit), script);
  moving.v.setConstant(2e6);  // E_0 = T_0 = 1/2 * 6 * 4e12 = 1.2e13 J: 3e14 < 1e12 * 1.2e13
  moving.driver.set_start(moving.q, moving.v);
  EXPECT_NO_THROW(moving.driver.step(moving.q, moving.v));
  EXPECT_DOUBLE_EQ(moving.driver.kinetic_limit(), 1e12 * 1.2e13);
}

TEST(StepDriver, RefusesAStateOfTheWrongSize) {
  Driven run(two_masses(wb::Integrator::rk4));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(run.driver.step(q, run.v), std::invalid_argument);
  EXPECT_TRUE(run.script.calls.empty());
}

TEST(StepDriver, HasOneStableBoundRuleForEveryKernelSet) {
  const double w = 10;
  const auto bound = [&](wb::Integrator integrator, double damping) {
    Script script;
    script.omega = w;
    Driven run(two_masses(integrator, damping), script);
    return run.driver.stable_dt_bound();
  };
  EXPECT_NEAR(bound(wb::Integrator::symplectic_euler, 0), 2 / w, 1e-9);
  EXPECT_NEAR(bound(wb::Integrator::rk4, 0), 2 * std::sqrt(2.0) / w, 1e-9);
  EXPECT_EQ(bound(wb::Integrator::forward_euler, 0), 0) << "forward Euler gains energy at every dt";
  EXPECT_EQ(bound(wb::Integrator::heun, 0), 0);
  EXPECT_TRUE(std::isinf(bound(wb::Integrator::linearly_implicit, 0)));
  const double damped = bound(wb::Integrator::forward_euler, 4);  // the mode's own bound
  EXPECT_NEAR(damped, wb::stable_step_of_mode(wb::Integrator::forward_euler, wb::Oscillator{w * w, 4}, 1e3 / w), 1e-12);
  EXPECT_GT(damped, 0) << "damping makes forward Euler stable below some dt";
}
