// The fast simulator's energy safeguard: Newton iterations of backward Euler with a line
// search after a linearly-implicit step that raised the energy (Setup::max_newton_iterations).
#include "fast_kernels.h"
#include "implicit_systems.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wb::sim {

// Backward Euler's velocity u = v+ makes M (u - v) = dt f(q + dt u) - dt alpha M u; it is the
// minimiser of the incremental potential Phi(u) = c/2 u^T M u - u^T M v + V(q + dt u) / dt^2
// (c = 1 + dt alpha). The linearly-implicit step is Newton's first iteration from u = 0; each
// further one solves (c M - dt^2 K) du = M v + dt f(q + dt u) - c M u = -dt grad Phi (the same
// matrix, assembled at q + dt u), then halves the step until Phi decreases enough (Armijo).
void FastKernels::newton_safeguard(Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const double energy_before = energy_before_;
  Implicit& s = *imp_;
  const double dt = setup_.dt, dt2 = dt * dt, c = 1 + dt * setup_.damping;
  const double tolerance = 1e-12 * std::max(1.0, std::abs(energy_before));
  const auto phi = [&](double t) {  // Phi(v + t du_), without temporaries
    double kinetic = 0, Vg = 0;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const double u = v[i] + t * du_[i];
      xt_[i] = q_old_[i] + dt * u;
      kinetic += m3_[i] * u * (0.5 * c * u - v_old_[i]);
      Vg -= mg3_[i] * xt_[i];  // pinned vertices: constant, left out of both sides
    }
    return kinetic + (spring_energy(springs_, xt_.data()) + Vg) / dt2;
  };
  for (int k = 1; k < setup_.max_newton_iterations; ++k) {
    if (energy(q, v).total() <= energy_before + tolerance) return;
    f_.setZero();
    s.ldl.assemble(springs_, setup_.hessian, dt2, q.data(), f_.data());
    if (gravity_term_) f_ += mg3_;
    s.ldlt.refactorise(s.ldl.B.A);
    if (s.ldlt.info() != Eigen::Success)
      throw std::runtime_error("Newton iteration: c M - dt^2 K could not be factorised");
    for (int p = 0; p < s.ldl.u.slots(); ++p) {  // b = -dt grad Phi at u = v
      const int i = 3 * s.ldl.u.vertex_of_slot[static_cast<std::size_t>(p)];
      for (int e = 0; e < 3; ++e)
        s.ldl.b[3 * p + e] = m3_[i + e] * (v_old_[i + e] - c * v[i + e]) + dt * f_[i + e];
    }
    s.ldl.x = s.ldlt.solve(s.ldl.b);
    du_.setZero();
    double slope = 0;  // -dt grad Phi . du
    for (int p = 0; p < s.ldl.u.slots(); ++p) {
      const int i = 3 * s.ldl.u.vertex_of_slot[static_cast<std::size_t>(p)];
      for (int e = 0; e < 3; ++e) {
        du_[i + e] = s.ldl.x[3 * p + e];
        slope += s.ldl.b[3 * p + e] * s.ldl.x[3 * p + e];
      }
    }
    const double phi0 = phi(0);
    double t = 1;
    while (t > 1.0 / 64 && phi(t) > phi0 - 1e-4 * t * slope / dt) t /= 2;
    v += t * du_;
    q = q_old_ + dt * v;
    ++times_.newton;
  }
}

}  // namespace wb::sim
