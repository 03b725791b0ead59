// Chapter 4, hidden tests: graded like the public ones, shown to students only after the due
// date, never part of the handout. Another angle on the same contract: on a linear system
// y' = L y (two coupled masses with damping, so the velocities enter the force) one step of an
// explicit Runge-Kutta method of order p with p stages is exactly the Taylor polynomial
// sum_{j <= p} (h L)^j / j! applied to y, computed here with matrix powers.
#include "../../03_euler/problems.h"
#include "graded.h"
#include "runge_kutta.h"

#include <functional>
#include <string>

using namespace wb::test;

namespace {
const wb::VectorXd kM = (wb::VectorXd(2) << 0.6, 1.9).finished();
const wb::MatrixXd kK = (wb::MatrixXd(2, 2) << -3.0, 1.2, 1.2, -1.6).finished();
const double kB = 0.45;
const wb::VectorXd kQ = (wb::VectorXd(2) << -0.8, 1.3).finished();
const wb::VectorXd kV = (wb::VectorXd(2) << 0.5, -1.1).finished();

wb::Dynamics coupled() {
  return wb::Dynamics(kM, [](const wb::VectorXd& q, const wb::VectorXd& v, wb::VectorXd& f) {
    f = kK * q - kB * v;
  });
}

// (q+, v+) stacked, after one step of the Taylor polynomial of degree p of exp(h L).
Eigen::VectorXd taylor_step(double h, int p) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(4, 4);
  L.topRightCorner(2, 2).setIdentity();
  L.bottomLeftCorner(2, 2) = kM.cwiseInverse().asDiagonal() * kK;
  L.bottomRightCorner(2, 2) = -kB * kM.cwiseInverse().asDiagonal().toDenseMatrix();
  Eigen::VectorXd y(4), term(4);
  y << kQ, kV;
  term = y;
  Eigen::VectorXd sum = y;
  for (int j = 1; j <= p; ++j) {
    term = h * L * term / j;
    sum += term;
  }
  return sum;
}

void expect_taylor_step(const std::function<void(wb::State&, double)>& step, int p,
                        const std::string& method, const std::string& hint) {
  for (double h : {0.07, 0.4}) {
    wb::State y(kQ, kV);
    step(y, h);
    Eigen::VectorXd got(4);
    got << y.q, y.v;
    EXPECT_TRUE(matrices_near("(q+, v+) of one " + method + " step on two coupled damped masses "
                              "(m = 0.6, 1.9, b = 0.45, dt = " + fmt(h) + "), against the "
                              "degree-" + std::to_string(p) + " Taylor polynomial of exp(dt L)",
                              taylor_step(h, p), got, 1e-13, hint));
  }
}
}  // namespace

WB_TEST(Heun, IsTheSecondOrderTaylorStepOnALinearSystem, 2, "heun_step") {
  expect_taylor_step([](wb::State& y, double h) {
    wb::Workspace ws(2);
    wb::heun_step(coupled(), h, y, ws);
  }, 2, "Heun", "kappa_2 at the end of a forward Euler step, both slopes weighted 1/2; the "
                "force takes the trial velocity too");
}

WB_TEST(RK4, IsTheFourthOrderTaylorStepOnALinearSystem, 2, "rk4_step") {
  expect_taylor_step([](wb::State& y, double h) {
    wb::Workspace ws(2);
    wb::rk4_step(coupled(), h, y, ws);
  }, 4, "RK4", "every stage starts from y; the force takes each stage's velocity too");
}

WB_TEST(ExplicitRK, GivesTheTaylorStepOfEachTableausOrder, 2, "explicit_rk_step") {
  wb::MatrixXd a = wb::MatrixXd::Zero(3, 3);  // Ralston's third-order rule: a(2, 0) = 0
  a(1, 0) = 0.5;
  a(2, 1) = 0.75;
  const wb::ButcherTableau ralston("Ralston 3", a,
                                   (wb::VectorXd(3) << 2.0 / 9, 1.0 / 3, 4.0 / 9).finished(),
                                   (wb::VectorXd(3) << 0.0, 0.5, 0.75).finished());
  struct Case {
    wb::ButcherTableau tab;
    int order;
  };
  for (const Case& c : {Case{wb::ButcherTableau::midpoint(), 2}, Case{ralston, 3},
                        Case{wb::ButcherTableau::rk4(), 4}})
    expect_taylor_step([&c](wb::State& y, double h) {
      wb::Workspace ws(2, c.tab.stages());
      wb::explicit_rk_step(c.tab, coupled(), h, y, ws);
    }, c.order, "explicit RK (" + c.tab.name + ")",
       "y~ = y + dt sum_{j<i} a(i, j) kappa_j over every j < i (a zero skips one term only), "
       "then y+ = y + dt sum_i b(i) kappa_i");
}
