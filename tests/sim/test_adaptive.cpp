// The adaptive embedded pairs of wb/sim/adaptive.h against independent implementations:
//   * the tableaus' order conditions (b, bhat against the Butcher trees up to order 5);
//   * the Nystrom form against the first-order method of another library, step for step at
//     the same fixed h (GSL's rk8pd stepper for RK8(7), Boost.Odeint's dopri5 for DP5(4));
//   * the orders of convergence 5 and 8 by step halving on a nonlinear chain;
//   * the error controller: final errors against GSL rk8pd at 1e-13 shrink with the
//     tolerance and stay within a small multiple of it;
//   * bad input is a clear exception.
#include "problems.h"
#include "scenes.h"
#include "wb/sim/adaptive.h"

#include <boost/numeric/odeint.hpp>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

namespace sim = wb::sim;

sim::Setup chain_scene() {
  return sim::Setup(wb::bench::wp_chain(), wb::bench::wp_chain_pins(), wb::bench::gravity, 0.01,
                        wb::Integrator::rk4);
}

Eigen::VectorXd start(const sim::Setup& scene) {
  const Eigen::VectorXd q0 = wb::flatten(scene.mesh.X);
  Eigen::VectorXd y0(2 * q0.size());
  y0 << q0, Eigen::VectorXd::Zero(q0.size());
  return y0;
}

Eigen::VectorXd state(const sim::AdaptiveNystrom& a) {
  Eigen::VectorXd y(2 * a.q().size());
  y << a.q(), a.v();
  return y;
}

int gsl_rhs(double, const double y[], double dydt[], void* params) {
  static_cast<const wb::bench::MeshProblem*>(params)->deriv(y, dydt);
  return GSL_SUCCESS;
}

/// N fixed steps of GSL's rk8pd stepper (no control): the first-order method.
Eigen::VectorXd gsl_rk8pd_fixed(const wb::bench::MeshProblem& p, Eigen::VectorXd y, double h, int N) {
  gsl_odeiv2_system sys{gsl_rhs, nullptr, p.dim(), const_cast<wb::bench::MeshProblem*>(&p)};
  gsl_odeiv2_step* s = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, p.dim());
  std::vector<double> err(p.dim());
  for (int n = 0; n < N; ++n)
    EXPECT_EQ(gsl_odeiv2_step_apply(s, n * h, h, y.data(), err.data(), nullptr, nullptr, &sys), GSL_SUCCESS);
  gsl_odeiv2_step_free(s);
  return y;
}

/// GSL rk8pd under its driver at a tight tolerance: the reference trajectory's end.
Eigen::VectorXd gsl_reference(const wb::bench::MeshProblem& p, Eigen::VectorXd y, double T) {
  gsl_odeiv2_system sys{gsl_rhs, nullptr, p.dim(), const_cast<wb::bench::MeshProblem*>(&p)};
  gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-4, 1e-13, 1e-13);
  double t = 0;
  EXPECT_EQ(gsl_odeiv2_driver_apply(d, &t, T, y.data()), GSL_SUCCESS);
  gsl_odeiv2_driver_free(d);
  return y;
}

// ---------------------------------------------------------------- the tableaus

TEST(AdaptivePairs, SatisfyTheOrderConditionsUpToOrderFive) {
  for (const sim::EmbeddedPair& P : {sim::dormand_prince_54(), sim::prince_dormand_87()}) {
    const Eigen::VectorXd c = P.A.rowwise().sum(), Ac = P.A * c, Ac2 = P.A * c.cwiseAbs2();
    for (const Eigen::VectorXd* w : {&P.b, &P.bhat}) {
      const Eigen::VectorXd& b = *w;
      const std::string who = P.name + (w == &P.b ? " b" : " bhat");
      // order 1..4 conditions (both rows of both pairs have order >= 4)
      EXPECT_NEAR(b.sum(), 1.0, 1e-14) << who;
      EXPECT_NEAR(b.dot(c), 1.0 / 2, 1e-14) << who;
      EXPECT_NEAR(b.dot(c.cwiseAbs2()), 1.0 / 3, 1e-14) << who;
      EXPECT_NEAR(b.dot(Ac), 1.0 / 6, 1e-14) << who;
      EXPECT_NEAR(b.dot(c.array().cube().matrix()), 1.0 / 4, 1e-14) << who;
      EXPECT_NEAR(b.dot(c.cwiseProduct(Ac)), 1.0 / 8, 1e-14) << who;
      EXPECT_NEAR(b.dot(Ac2), 1.0 / 12, 1e-14) << who;
      EXPECT_NEAR(b.dot(P.A * Ac), 1.0 / 24, 1e-14) << who;
    }
    // order 5 for b (both pairs keep an order >= 5 solution): two of the nine trees
    EXPECT_NEAR(P.b.dot(c.array().pow(4).matrix()), 1.0 / 5, 1e-14) << P.name;
    EXPECT_NEAR(P.b.dot(P.A * (P.A * Ac)), 1.0 / 120, 1e-14) << P.name;
    // FSAL: A's last row is b
    if (P.fsal) {
      EXPECT_EQ((P.A.row(P.stages() - 1).transpose() - P.b).cwiseAbs().maxCoeff(), 0.0) << P.name;
    }
  }
}

// ---------------------------------------------------------------- the Nystrom form

TEST(AdaptiveNystrom, Rk87IsGslsRk8pdStepForStep) {
  const sim::Setup scene = chain_scene();
  const wb::bench::MeshProblem p(scene);
  sim::AdaptiveNystrom a(scene, sim::prince_dormand_87(), 1e-8);
  const double h = 0.01;
  for (int n = 0; n < 50; ++n) a.step_fixed(h);
  const Eigen::VectorXd expected = gsl_rk8pd_fixed(p, start(scene), h, 50);
  const double diff = (state(a) - expected).cwiseAbs().maxCoeff();
  EXPECT_LT(diff, 1e-12 * expected.cwiseAbs().maxCoeff())
      << "50 steps of h = 0.01 on the chain: the Nystrom form of RK8(7) and GSL's first-order rk8pd "
         "differ by " << diff;
  EXPECT_EQ(a.stats().evaluations, 50 * 13) << "13 force evaluations a step";
}

TEST(AdaptiveNystrom, Dp54IsOdeintsDopri5StepForStep) {
  namespace ode = boost::numeric::odeint;
  const sim::Setup scene = chain_scene();
  const wb::bench::MeshProblem p(scene);
  sim::AdaptiveNystrom a(scene, sim::dormand_prince_54(), 1e-8);
  const double h = 0.005;
  for (int n = 0; n < 100; ++n) a.step_fixed(h);
  const Eigen::VectorXd y0 = start(scene);
  std::vector<double> x(y0.data(), y0.data() + y0.size());
  ode::runge_kutta_dopri5<std::vector<double>> stepper;
  const auto f = [&p](const std::vector<double>& y, std::vector<double>& dydt, double) {
    p.deriv(y.data(), dydt.data());
  };
  for (int n = 0; n < 100; ++n) stepper.do_step(f, x, n * h, h);
  const Eigen::Map<const Eigen::VectorXd> expected(x.data(), y0.size());
  const double diff = (state(a) - expected).cwiseAbs().maxCoeff();
  EXPECT_LT(diff, 1e-12 * expected.cwiseAbs().maxCoeff())
      << "100 steps of h = 0.005: the Nystrom form of DP5(4) and odeint's dopri5 differ by " << diff;
  EXPECT_EQ(a.stats().evaluations, 1 + 100 * 6) << "FSAL: 6 force evaluations a step after the first";
}

TEST(AdaptiveNystrom, ConvergeWithOrdersFiveAndEight) {
  const sim::Setup scene = chain_scene();
  const wb::bench::MeshProblem p(scene);
  const double T = 0.2;
  const Eigen::VectorXd ref = gsl_reference(p, start(scene), T);
  for (const sim::EmbeddedPair& P : {sim::dormand_prince_54(), sim::prince_dormand_87()}) {
    std::vector<double> errors;
    const int N0 = P.order == 5 ? 40 : 20;
    for (int N : {N0, 2 * N0}) {
      sim::AdaptiveNystrom a(scene, P, 1e-8);
      for (int n = 0; n < N; ++n) a.step_fixed(T / N);
      errors.push_back((state(a) - ref).norm() / ref.norm());
    }
    const double order = std::log2(errors[0] / errors[1]);
    EXPECT_GT(errors[1], 1e-12) << P.name << ": the finer run should be far above the reference's error";
    EXPECT_NEAR(order, P.order, 0.6) << P.name << ": errors " << errors[0] << " -> " << errors[1]
                                     << " when h halves";
  }
}

// ---------------------------------------------------------------- the controller

TEST(AdaptiveNystrom, ErrorFollowsTheTolerance) {
  const sim::Setup scene = chain_scene();
  const wb::bench::MeshProblem p(scene);
  const double T = 1.0;
  const Eigen::VectorXd ref = gsl_reference(p, start(scene), T);
  for (const sim::EmbeddedPair& P : {sim::dormand_prince_54(), sim::prince_dormand_87()}) {
    double previous = 1;
    for (double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
      sim::AdaptiveNystrom a(scene, P, tol);
      a.advance(T);
      EXPECT_EQ(a.time(), T) << P.name << " lands on T exactly";
      const double err = (state(a) - ref).norm() / ref.norm();
      EXPECT_LT(err, 300 * tol) << P.name << " at tolerance " << tol << " (" << a.stats().accepted
                                << " steps, " << a.stats().rejected << " rejected)";
      EXPECT_LT(err, previous) << P.name << ": a tighter tolerance must give a smaller error";
      previous = err;
    }
  }
}

TEST(AdaptiveNystrom, AdvancingTwiceIsAdvancingOnce) {
  const sim::Setup scene = chain_scene();
  sim::AdaptiveNystrom once(scene, sim::prince_dormand_87(), 1e-10), twice(scene, sim::prince_dormand_87(), 1e-10);
  once.advance(0.6);
  twice.advance(0.25);
  twice.advance(0.35);
  EXPECT_NEAR(twice.time(), 0.6, 1e-15);
  EXPECT_LT((state(once) - state(twice)).norm() / state(once).norm(), 1e-9);
}

TEST(AdaptiveNystrom, PinnedVerticesStayPut) {
  const sim::Setup scene = chain_scene();
  sim::AdaptiveNystrom a(scene, sim::dormand_prince_54(), 1e-6);
  a.advance(0.5);
  EXPECT_EQ((a.q().head<3>() - wb::flatten(scene.mesh.X).head<3>()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.v().head<3>().cwiseAbs().maxCoeff(), 0.0);
}

TEST(AdaptiveNystrom, RejectsBadInputWithClearErrors) {
  sim::Setup damped = chain_scene();
  damped.damping = 0.1;
  EXPECT_THROW(sim::AdaptiveNystrom(damped, sim::dormand_prince_54(), 1e-6), std::invalid_argument);
  EXPECT_THROW(sim::AdaptiveNystrom(chain_scene(), sim::dormand_prince_54(), 0.0), std::invalid_argument);
  sim::Setup negative_mass = chain_scene();
  negative_mass.mesh.m[3] = -0.01;  // the scene is validated as the Simulator's is
  EXPECT_THROW(sim::AdaptiveNystrom(negative_mass, sim::dormand_prince_54(), 1e-6), std::invalid_argument);
  sim::EmbeddedPair implicit_pair = sim::dormand_prince_54();
  implicit_pair.A(0, 0) = 0.5;
  EXPECT_THROW(sim::AdaptiveNystrom(chain_scene(), implicit_pair, 1e-6), std::invalid_argument);
  sim::AdaptiveNystrom a(chain_scene(), sim::dormand_prince_54(), 1e-6);
  EXPECT_THROW(a.advance(0.0), std::invalid_argument);
  EXPECT_THROW(a.step_fixed(-1.0), std::invalid_argument);
  Eigen::VectorXd q = a.q();
  q[4] = std::nan("");
  EXPECT_THROW(a.set_state(q, a.v()), std::invalid_argument);
  Eigen::VectorXd together = a.q();
  together.segment<3>(6) = together.segment<3>(3);  // particles 1 and 2 at one point: 0/0 forces
  sim::AdaptiveNystrom b(chain_scene(), sim::prince_dormand_87(), 1e-6);
  b.set_state(together, a.v());
  try {
    b.advance(0.1);
    ADD_FAILURE() << "expected an error for non-finite forces";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("diverging"), std::string::npos) << e.what();
  }
  try {
    a.advance(1.0, 5);  // far fewer steps than 1 s needs at 1e-6
    ADD_FAILURE() << "expected a step-limit error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("at t = "), std::string::npos) << e.what();
  }
}

}  // namespace
