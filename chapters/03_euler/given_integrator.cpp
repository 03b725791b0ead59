// Given code of chapter 3 (compiled into the student and the reference build): the state and
// dynamics types, the workspace, the slope A^-1 f(y) and the driver. Contract: integrator.h.
#include "integrator.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace wb {

State::State(Eigen::Index n) : q(VectorXd::Zero(n)), v(VectorXd::Zero(n)) {}

State::State(VectorXd q_, VectorXd v_) : q(std::move(q_)), v(std::move(v_)) {
  require_size("velocities v (one per coordinate in q)", v.size(), q.size());
}

Dynamics::Dynamics(VectorXd m_, Force f_, Stiffness K_, Potential V_)
    : m(std::move(m_)), f(std::move(f_)), K(std::move(K_)), V(std::move(V_)) {
  require_positive("number of masses m", static_cast<double>(m.size()));
  require_finite("masses m", m);
  for (Eigen::Index i = 0; i < m.size(); ++i) require_positive("every mass m[i]", m[i]);
  if (!f) throw std::invalid_argument("force f must be given (got an empty function)");
  if (!K)
    K = [](const VectorXd&, MatrixXd&) {
      throw std::invalid_argument(
          "this Dynamics has no stiffness K = df/dq, and backward Euler needs one: pass it as "
          "the third argument of the Dynamics constructor");
    };
}

namespace {

double kinetic_energy(const Dynamics& d, const State& y) {
  return 0.5 * (d.m.array() * y.v.array().square()).sum();
}

}  // namespace

double Dynamics::energy(const State& y) const {
  const double T = kinetic_energy(*this, y);
  return V ? T + V(y.q) : T;
}

Workspace::Workspace(Eigen::Index n, int stages) {
  require_positive("workspace size n", static_cast<double>(n));
  require_positive("workspace stages", stages);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const State garbage(VectorXd::Constant(n, nan), VectorXd::Constant(n, nan));
  f = garbage.q;
  ytilde = garbage;
  kappa.assign(static_cast<std::size_t>(stages), garbage);
}

// dq/dt = v, dv/dt = M^-1 f(q, v)  (eq. 3.2)
void slope(const Dynamics& d, const State& y, State& dydt) {
  dydt.q = y.v;
  d.f(y.q, y.v, dydt.v);
  dydt.v.array() /= d.m.array();
}

void add_scaled(const State& y, double h, const State& kappa, State& out) {
  out.q = y.q + h * kappa.q;
  out.v = y.v + h * kappa.v;
}

State integrate(const Method& method, const Dynamics& d, const State& y0, double dt, long steps,
                const IntegrateOptions& options) {
  if (!method.step)
    throw std::invalid_argument("method '" + method.name + "' has no step function");
  require_positive("time step dt", dt);
  require_non_negative("number of steps", static_cast<double>(steps));
  require_size("initial positions q", y0.q.size(), d.size());
  require_size("initial velocities v", y0.v.size(), d.size());
  require_finite("initial positions q", y0.q);
  require_finite("initial velocities v", y0.v);
  require_positive("energy growth bound", options.energy_growth);

  const double T_max = DivergenceRule{options.energy_growth}.kinetic_limit(d.energy(y0));
  Workspace w(d.size(), method.stages);
  State y = y0;
  if (options.observe) options.observe(0, 0.0, y);
  for (long n = 1; n <= steps; ++n) {
    method.step(d, dt, y, w);
    const bool finite = y.q.allFinite() && y.v.allFinite();
    if (DivergenceRule::diverged(finite, kinetic_energy(d, y), T_max))
      throw Diverged(method.name, n, dt, options.stable_dt_bound);
    if (options.observe) options.observe(n, static_cast<double>(n) * dt, y);
  }
  return y;
}

}  // namespace wb
