// Test problems for the integrators of chapters 3 and 4, written here independently of every
// chapter's code: the harmonic oscillator (closed-form oracles), n independent oscillators with
// different masses, and a damped spring with a cubic term (nonlinear, with a velocity-dependent
// force), each also as a GSL system for reference trajectories; plus the step-halving sweep
// that measures an order of convergence, and the one-step matrix of a linear method. The tests
// that several methods share (energy factor per step, growth at every step size, order on the
// spring and on the cubic spring, each mass its own force) are written once here, as
// expect_* helpers taking the step function, its closed form and the hint.
#pragma once

#include "compare.h"
#include "gsl_reference.h"
#include "observations.h"
#include "integrator.h"
#include "same_answer.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace wb::test {

/// A state of one degree of freedom.
inline State state(double q, double v) {
  return State(VectorXd::Constant(1, q), VectorXd::Constant(1, v));
}

/// "q = ..., v = ..." of a state of one degree of freedom, for failure messages.
inline std::string state_text(const State& y) {
  return "q = " + fmt(y.q[0]) + ", v = " + fmt(y.v[0]);
}

/// n independent springs: m_i qddot_i = -k_i q_i.
inline Dynamics oscillators(const VectorXd& m, const VectorXd& k) {
  return Dynamics(
      m, [k](const VectorXd& q, const VectorXd&, VectorXd& f) { f = -k.cwiseProduct(q); },
      [k](const VectorXd&, MatrixXd& K) { K = -k.asDiagonal().toDenseMatrix(); });
}

/// The harmonic oscillator m qddot = -k q (n = 1).
inline Dynamics oscillator(double m, double k) {
  return oscillators(VectorXd::Constant(1, m), VectorXd::Constant(1, k));
}

inline double oscillator_energy(double m, double k, const State& y) {
  return 0.5 * m * y.v[0] * y.v[0] + 0.5 * k * y.q[0] * y.q[0];
}

/// Energy of degree of freedom i of `oscillators(m, k)`.
inline double dof_energy(const VectorXd& m, const VectorXd& k, const State& y, Eigen::Index i) {
  return 0.5 * m[i] * y.v[i] * y.v[i] + 0.5 * k[i] * y.q[i] * y.q[i];
}

/// Runs 5 steps of `step` on three independent springs of different masses (w = 2, 1, 1/3) and
/// checks each degree of freedom's energy factor per step against factor(z_i), z_i = h w_i: a
/// step that divides every force by one mass (or by the total) fails it.
template <class StepFn, class Factor>
void expect_each_mass_divides_its_own_force(StepFn&& step, double h, Factor&& factor,
                                            const std::string& factor_text,
                                            const std::string& hint) {
  VectorXd m(3), k(3);
  m << 0.5, 2.0, 4.5;
  k << 2.0, 2.0, 0.5;
  const Dynamics d = oscillators(m, k);
  VectorXd q0(3), v0(3);  // displacements and velocities of both signs
  q0 << 0.9, -1.2, 0.5;
  v0 << -0.6, 0.4, 1.1;
  State y(q0, v0);
  Workspace ws(3);
  for (int n = 1; n <= 5; ++n) {
    VectorXd E(3);
    for (Eigen::Index i = 0; i < 3; ++i) E[i] = dof_energy(m, k, y, i);
    step(d, h, y, ws);
    for (Eigen::Index i = 0; i < 3; ++i) {
      const double z = h * std::sqrt(k[i] / m[i]);
      ASSERT_TRUE(near_rel("energy factor per step of degree of freedom " + std::to_string(i) +
                               " (m = " + fmt(m[i]) + ", k = " + fmt(k[i]) + "), expected " +
                               factor_text + " with z = " + fmt(z),
                           factor(z), dof_energy(m, k, y, i) / E[i], 1e-12, 1.0, hint));
    }
  }
}

/// n independent damped springs: m_i qddot_i = -k_i q_i - b_i qdot_i (K = -diag(k)).
inline Dynamics damped_oscillators(const VectorXd& m, const VectorXd& k, const VectorXd& b) {
  return Dynamics(
      m,
      [k, b](const VectorXd& q, const VectorXd& v, VectorXd& f) {
        f = -k.cwiseProduct(q) - b.cwiseProduct(v);
      },
      [k](const VectorXd&, MatrixXd& K) { K = -k.asDiagonal().toDenseMatrix(); });
}

/// Takes one step of `step` (dt = 0.15) on three independent damped springs at once (n = 3:
/// m = (0.5, 2, 4.5), k = (2, 3.5, 0.5), b = (0.3, 0, 0.8), from q = (0.9, -1.4, 0.3),
/// v = (-0.6, 0.8, -1.1)) and the same step on each spring alone (n = 1), and checks, degree of
/// freedom by degree of freedom, that row i of (q+, v+) is what spring i alone gives: the
/// springs do not interact, so a step that moves only q[0] and v[0] (written for one degree of
/// freedom), divides every force by one mass or mixes two entries fails it.
template <class StepFn>
void expect_each_coordinate_steps_as_its_own_spring(StepFn&& step, const std::string& method) {
  VectorXd m(3), k(3), b(3), q(3), v(3);
  m << 0.5, 2.0, 4.5;
  k << 2.0, 3.5, 0.5;
  b << 0.3, 0.0, 0.8;
  q << 0.9, -1.4, 0.3;
  v << -0.6, 0.8, -1.1;
  const double h = 0.15;
  State y(q, v);
  Workspace ws(3);
  step(damped_oscillators(m, k, b), h, y, ws);
  Eigen::MatrixXd together(3, 2), alone(3, 2);
  together << y.q, y.v;
  for (Eigen::Index i = 0; i < 3; ++i) {
    State yi = state(q[i], v[i]);
    Workspace wi(1);
    step(damped_oscillators(m.segment(i, 1), k.segment(i, 1), b.segment(i, 1)), h, yi, wi);
    alone.row(i) << yi.q[0], yi.v[0];
  }
  EXPECT_TRUE(matrices_agree(
      "(q+, v+) of one " + method + " step on three independent damped springs (m = 0.5, 2, "
      "4.5; k = 2, 3.5, 0.5; b = 0.3, 0, 0.8; dt = 0.15), row i against the same step on "
      "spring i alone (n = 1)",
      alone, together, 1e-12,
      "a step moves every degree of freedom: update the whole vectors (y.q += dt * y.v, not "
      "y.q[0]) and divide force i by mass i, so that each spring moves as it would alone"));
}

/// Takes one step of `step` twice from the same state (q, v) = ((0.9, -1.4, 0.3), (-0.6, 0.8,
/// -1.1)) on three springs of different masses, the second time with the workspace the first
/// step left behind (its contents are garbage on entry either way), and checks that both steps
/// gave the same state: a step that keeps state between calls (a static force accumulator, a
/// counter) does not.
template <class StepFn>
void expect_same_step_twice(StepFn&& step, const std::string& method) {
  VectorXd m(3), k(3), q(3), v(3);
  m << 0.5, 2.0, 4.5;
  k << 2.0, 3.5, 0.5;
  q << 0.9, -1.4, 0.3;
  v << -0.6, 0.8, -1.1;
  const Dynamics d = oscillators(m, k);
  Workspace ws(3);
  State first(q, v), second(q, v);
  step(d, 0.15, first, ws);
  step(d, 0.15, second, ws);
  Eigen::MatrixXd a(3, 2), b(3, 2);
  a << first.q, first.v;
  b << second.q, second.v;
  EXPECT_TRUE(same_answer_twice("(q+, v+) of one " + method + " step (dt = 0.15, columns q+ "
                                "and v+), taken twice from the same (q, v)", a, b));
}

/// Runs 25 steps of `step` on the harmonic oscillator m = 2.5, k = 10 (w = 2) from
/// (q, v) = (1.3, -0.4) and from (-0.8, -1.1) at each z in zs (h = z / w), and checks the energy
/// factor E(y+)/E(y) of every step against factor(z), the method's closed form |R(iz)|^2 on the
/// spring.
template <class StepFn, class Factor>
void expect_energy_factor_each_step(StepFn&& step, const std::vector<double>& zs,
                                    Factor&& factor, const std::string& factor_text,
                                    const std::string& hint) {
  const double m = 2.5, k = 10.0, w = 2.0;
  const Dynamics d = oscillator(m, k);
  for (const State& y0 : {state(1.3, -0.4), state(-0.8, -1.1)})
    for (double z : zs) {
      const double h = z / w;
      State y = y0;
      Workspace ws(1);
      for (int n = 1; n <= 25; ++n) {
        const double E = oscillator_energy(m, k, y);
        step(d, h, y, ws);
        // The label names the run's start, not the state before this step: that state is the
        // code under test's, and a label must not depend on it (the grader matches labels).
        const std::string what = "energy factor per step E(y+)/E(y), expected " + factor_text +
                                 " (z = h w = " + fmt(z) + "; m = " + fmt(m) + ", k = " + fmt(k) +
                                 ", h = " + fmt(h) + ", step " + std::to_string(n) +
                                 " of a run from " + state_text(y0) + ")";
        ASSERT_TRUE(near_rel(what, factor(z), oscillator_energy(m, k, y) / E, 1e-12, 1.0, hint));
      }
    }
}

/// Runs up to 100 steps of `step` on the spring m = 1.5, k = 6 (w = 2) from (q, v) = (0.7, 1.1)
/// at z = h w from 0.01 to 10, and checks that the energy grows at every step (until it passes
/// 1e200), as it must for a method whose factor per step |R(iz)|^2 = factor_text is above 1.
template <class StepFn>
void expect_energy_grows_at_every_step_size(StepFn&& step, const std::string& method,
                                            const std::string& factor_text,
                                            const std::string& hint) {
  const double m = 1.5, k = 6.0, w = 2.0;
  const Dynamics d = oscillator(m, k);
  for (double z : {0.01, 0.1, 1.0, 3.0, 10.0}) {
    State y = state(0.7, 1.1);
    Workspace ws(1);
    std::vector<double> E{oscillator_energy(m, k, y)};  // E[n]: after step n
    for (int n = 1; n <= 100 && E.back() < 1e200; ++n) {
      step(d, z / w, y, ws);
      E.push_back(oscillator_energy(m, k, y));
    }
    ASSERT_TRUE(each_step("energy of " + method + " at every step, which must grow: it is "
                          "unstable at every step size on an undamped spring (|R(iz)|^2 = " +
                              factor_text + " > 1; z = h w = " + fmt(z) +
                              ", m = 1.5, k = 6, from (q, v) = (0.7, 1.1))",
                          E, Order::above, 0.0, hint));
  }
}

/// A damped spring with a cubic (hardening) term: m qddot = -k q - c q^3 - b qdot.
struct CubicSpring {
  double m, k, c, b;

  Dynamics dynamics() const {
    const double k_ = k, c_ = c, b_ = b;
    return Dynamics(
        VectorXd::Constant(1, m),
        [k_, c_, b_](const VectorXd& q, const VectorXd& v, VectorXd& f) {
          f = -k_ * q - c_ * q.array().cube().matrix() - b_ * v;
        },
        [k_, c_](const VectorXd& q, MatrixXd& K) {
          K.setConstant(1, 1, -k_ - 3 * c_ * q[0] * q[0]);
        });
  }
  OdeSystem ode() const {
    const double m_ = m, k_ = k, c_ = c, b_ = b;
    return {2, [m_, k_, c_, b_](double, const double* y, double* dy) {
              dy[0] = y[1];
              dy[1] = (-k_ * y[0] - c_ * y[0] * y[0] * y[0] - b_ * y[1]) / m_;
            }, {}};
  }
  std::string describe() const {
    return "the damped cubic spring m q'' = -k q - c q^3 - b q' (m = " + fmt(m) + ", k = " +
           fmt(k) + ", c = " + fmt(c) + ", b = " + fmt(b) + ")";
  }
};

inline OdeSystem oscillator_ode(double m, double k) {
  return {2, [m, k](double, const double* y, double* dy) {
            dy[0] = y[1];
            dy[1] = -k / m * y[0];
          }, {}};
}

/// Runs `steps` steps of a step function (anything callable like wb::Step) from y0.
template <class StepFn>
State run(StepFn&& step, const Dynamics& d, State y, double dt, long steps) {
  Workspace w(d.size());
  for (long n = 0; n < steps; ++n) step(d, dt, y, w);
  return y;
}

/// Errors |y_T - y_ref| of a method at one final time T for a sequence of halved steps.
struct Sweep {
  std::vector<double> dt, error;

  /// Observed order between consecutive steps: log2(error[i] / error[i + 1]).
  double order(std::size_t i) const { return std::log2(error[i] / error[i + 1]); }
  std::string table() const {
    std::ostringstream out;
    for (std::size_t i = 0; i < dt.size(); ++i) {
      out << "\n    dt = " << fmt(dt[i]) << ": error " << fmt(error[i]);
      if (i + 1 < dt.size()) out << "   (order " << fmt(order(i)) << " to the next)";
    }
    return out.str();
  }
};

/// run_to_T(dt, steps) returns the state reached after `steps` steps of dt (steps * dt = T).
template <class RunToT>
Sweep sweep(RunToT&& run_to_T, const Eigen::Vector2d& reference, double T, double dt0,
            int levels) {
  Sweep s;
  for (int i = 0; i < levels; ++i) {
    const long steps = std::lround(T / dt0) << i;
    const double dt = T / static_cast<double>(steps);
    const State y = run_to_T(dt, steps);
    s.dt.push_back(dt);
    s.error.push_back(std::hypot(y.q[0] - reference[0], y.v[0] - reference[1]));
  }
  return s;
}

/// Every observed order of the sweep is within tol of `order`.
inline ::testing::AssertionResult has_order(const std::string& what, const Sweep& s,
                                            double order, const std::string& hint,
                                            double tol = 0.1) {
  Eigen::VectorXd orders(static_cast<Eigen::Index>(s.dt.size() - 1));
  for (Eigen::Index i = 0; i < orders.size(); ++i) orders[i] = s.order(static_cast<std::size_t>(i));
  const Eigen::VectorXd due = Eigen::VectorXd::Constant(orders.size(), order);
  observe({"order of convergence of " + what, Predicate::absolute, due, orders, tol, 0.0, hint,
           ((orders - due).cwiseAbs().array() <= tol).all()});
  for (std::size_t i = 0; i + 1 < s.dt.size(); ++i) {
    const double p = s.order(i);
    if (!(std::abs(p - order) <= tol))
      return ::testing::AssertionFailure()
             << "order of convergence of " << what << ": " << fmt(p) << " from dt = "
             << fmt(s.dt[i]) << " to dt = " << fmt(s.dt[i + 1]) << ", expected " << fmt(order)
             << " (within " << fmt(tol) << "); errors against GSL rk8pd:" << s.table()
             << (hint.empty() ? "" : "\n  hint: " + hint);
  }
  return ::testing::AssertionSuccess();
}

/// The order of convergence of `step` on the spring m = 2, k = 3 from (q, v) = (1.5, -0.8) at
/// t = 10 (errors against GSL rk8pd, dt0 halved levels - 1 times) is `order`.
template <class StepFn>
void expect_order_on_the_spring(StepFn&& step, const std::string& method, double order,
                                double dt0, int levels, const std::string& hint) {
  const double m = 2.0, k = 3.0, T = 10.0;
  const Dynamics d = oscillator(m, k);
  const State y0 = state(1.5, -0.8);
  const Eigen::Vector2d ref =
      gsl_solve_at(oscillator_ode(m, k), Eigen::Vector2d(1.5, -0.8), 0.0, T);
  const Sweep s = sweep([&](double dt, long n) { return run(step, d, y0, dt, n); }, ref, T,
                        dt0, levels);
  const std::string what =
      method + " on the spring m = " + fmt(m) + ", k = " + fmt(k) + " at t = " + fmt(T);
  EXPECT_TRUE(has_order(what, s, order, hint));
}

/// The same on the damped cubic spring m = 0.8, k = 2, c = 1.5, b = 0.3 from
/// (q, v) = (1.2, -0.5) at t = 5: a nonlinear force that depends on the velocity too.
template <class StepFn>
void expect_order_on_the_cubic_spring(StepFn&& step, const std::string& method, double order,
                                      double dt0, int levels, const std::string& hint) {
  const CubicSpring p{0.8, 2.0, 1.5, 0.3};
  const double T = 5.0;
  const Dynamics d = p.dynamics();
  const State y0 = state(1.2, -0.5);
  const Eigen::Vector2d ref = gsl_solve_at(p.ode(), Eigen::Vector2d(1.2, -0.5), 0.0, T);
  const Sweep s = sweep([&](double dt, long n) { return run(step, d, y0, dt, n); }, ref, T,
                        dt0, levels);
  const std::string what = method + " on " + p.describe() + " at t = " + fmt(T);
  EXPECT_TRUE(has_order(what, s, order, hint));
}

/// The 2x2 matrix S of a linear one-step map (q, v) -> (q+, v+) = S (q, v), column by column.
template <class OneStep>
Eigen::Matrix2d one_step_matrix(OneStep&& one_step) {
  Eigen::Matrix2d S;
  const State a = one_step(state(1.0, 0.0)), b = one_step(state(0.0, 1.0));
  S << a.q[0], b.q[0], a.v[0], b.v[0];
  return S;
}

}  // namespace wb::test
