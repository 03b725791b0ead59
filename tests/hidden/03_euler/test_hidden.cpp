// Chapter 3, hidden tests: graded like the public ones, shown to students only after the due
// date, never part of the handout. Other angles on the same contract: one step written out in
// closed form on a coupled, damped linear system (forward and symplectic Euler), and backward
// Euler undone exactly by a forward Euler step of -dt computed here (y = y+ - dt A^-1 f(y+)).
#include "../../03_euler/problems.h"
#include "euler.h"
#include "graded.h"

using namespace wb::test;

namespace {
const wb::VectorXd kQ = (wb::VectorXd(2) << -0.7, 1.2).finished();
const wb::VectorXd kV = (wb::VectorXd(2) << 0.9, -0.4).finished();

// Two masses coupled by a spring, each tied to a wall, with damping: f = K q - b v.
struct Coupled {
  wb::VectorXd m = (wb::VectorXd(2) << 0.8, 2.5).finished();
  wb::MatrixXd K = (wb::MatrixXd(2, 2) << -4.0, 1.5, 1.5, -2.5).finished();
  double b = 0.35;
  wb::Dynamics dynamics(double damping) const {
    const wb::MatrixXd K_ = K;
    return wb::Dynamics(
        m,
        [K_, damping](const wb::VectorXd& q, const wb::VectorXd& v, wb::VectorXd& f) {
          f = K_ * q - damping * v;
        },
        [K_](const wb::VectorXd&, wb::MatrixXd& Kq) { Kq = K_; });
  }
  // One step of `step` with damping b from (kQ, kV).
  template <class StepFn>
  wb::State one_step(StepFn&& step, double h) const {
    wb::State y(kQ, kV);
    wb::Workspace ws(2);
    step(dynamics(b), h, y, ws);
    return y;
  }
  // v + h M^-1 f(kQ, kV), written here.
  wb::VectorXd kicked_velocity(double h) const {
    return kV + h * (K * kQ - b * kV).cwiseQuotient(m);
  }
};
}  // namespace

WB_TEST(ForwardEuler, TakesOneStepOfACoupledDampedSystemInClosedForm, 2, "forward_euler_step") {
  const Coupled c;
  const double h = 0.12;
  const wb::State y = c.one_step(wb::forward_euler_step, h);
  EXPECT_TRUE(matrices_near("q+ of forward Euler on two coupled damped masses (dt = 0.12)",
                            kQ + h * kV, y.q, 1e-14, "q+ = q + dt v with the OLD velocity"));
  EXPECT_TRUE(matrices_near("v+ of forward Euler on two coupled damped masses (m = 0.8, 2.5)",
                            c.kicked_velocity(h), y.v, 1e-14,
                            "v+ = v + dt M^-1 f(q^t, v^t): the force at the start of the step, "
                            "damping included, each entry divided by its own mass"));
}

WB_TEST(SymplecticEuler, TakesOneStepOfACoupledDampedSystemInClosedForm, 2,
        "symplectic_euler_step") {
  const Coupled c;
  const double h = 0.12;
  const wb::State y = c.one_step(wb::symplectic_euler_step, h);
  EXPECT_TRUE(matrices_near("v+ of symplectic Euler on two coupled damped masses (dt = 0.12)",
                            c.kicked_velocity(h), y.v, 1e-14,
                            "the kick uses f(q^t, v^t), damping included, divided by each mass"));
  EXPECT_TRUE(matrices_near("q+ of symplectic Euler (drift with the new velocity)",
                            kQ + h * c.kicked_velocity(h), y.q, 1e-14, "q+ = q + dt v+"));
}

WB_TEST(BackwardEuler, IsUndoneByAForwardEulerStepBackwards, 2, "backward_euler_step") {
  const Coupled c;
  const wb::Dynamics d = c.dynamics(0.0);  // linear in q: backward Euler is exact, not linearised
  for (double h : {0.05, 0.6}) {
    wb::State y(kQ, kV);
    wb::Workspace ws(2);
    wb::backward_euler_step(d, h, y, ws);
    // y = y+ - dt A^-1 f(y+): forward Euler with -dt from y+ lands on y.
    EXPECT_TRUE(matrices_near("q+ - dt v+ (must give back q; dt = " + fmt(h) + ")", kQ,
                              y.q - h * y.v, 1e-12, "backward Euler's q+ = q + dt v+"));
    EXPECT_TRUE(matrices_near("v+ - dt M^-1 K q+ (must give back v; dt = " + fmt(h) + ")", kV,
                              y.v - h * (c.K * y.q).cwiseQuotient(c.m), 1e-12,
                              "backward Euler takes the force at the end: M (v+ - v) = dt K q+"));
  }
}

WB_TEST(BackwardEuler1D, IsUndoneByAForwardEulerStepBackwards, 1, "backward_euler_1d") {
  const wb::Spring1D s(1.7, 0.9);
  for (double h : {0.3, 4.0}) {
    const wb::State1D y{0.6, -2.1};
    const wb::State1D yp = wb::backward_euler_1d(s, y, h);
    EXPECT_TRUE(near_rel("q+ - dt v+ (must give back q = 0.6; dt = " + fmt(h) + ")", y.q,
                         yp.q - h * yp.v, 1e-12, 1.0, "q+ = q + dt v+, with the new velocity"));
    EXPECT_TRUE(near_rel("v+ + dt (k/m) q+ (must give back v = -2.1; m = 1.7, k = 0.9)", y.v,
                         yp.v + h * s.k / s.m * yp.q, 1e-12, 1.0,
                         "backward Euler's velocity equation is m (v+ - v) = -dt k q+"));
  }
}
