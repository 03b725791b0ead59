// The fast simulator (see simulator.h for the stages it skips and why the math is the same):
// construction (the stages a scene needs), the state, the step driver and its descriptions.
// The stages live beside it: explicit_step.cpp, rk4_nystrom.cpp, implicit_step.cpp,
// newton_safeguard.cpp, spectrum.cpp; the scene in scene.cpp.
#include "wb/sim/simulator.h"
#include "implicit_systems.h"

#include "assembly.h"  // the generic path's M and P: chapters 6 and 7
#include "pins.h"
#include "wb/core.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace wb::sim {

using detail::Clock;
using detail::since;

// ---------------------------------------------------------------------------------------------
// Construction: the stages a scene needs
// ---------------------------------------------------------------------------------------------

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

Simulator::Simulator(Setup setup) : scene_(std::move(setup)) {
  CoordinateMasses per(scene_);  // validates the scene first
  springs_ = SpringSet(scene_.mesh);
  m3_ = std::move(per.m), w3_ = std::move(per.w), g3_ = std::move(per.g);
  const int n = vertices();
  const Skips& skip = scene_.skips;
  q_ = flatten(scene_.mesh.X);
  v_ = Eigen::VectorXd::Zero(3 * n);
  mg3_ = m3_.cwiseProduct(g3_);
  gravity_term_ = !(skip.zero_gravity && scene_.g.isZero(0));
  damping_term_ = !(skip.zero_damping && scene_.damping == 0);
  linear_ = springs_.linear();
  f_ = Eigen::VectorXd::Zero(3 * n);

  const bool implicit = !is_explicit(scene_.integrator);
  if (implicit && scene_.max_newton_iterations > 1) {
    if (scene_.solver != Solver::ldlt || !skip.pattern)
      throw std::invalid_argument("the energy safeguard (max_newton_iterations > 1) needs the LDLT "
                                  "solver with the pattern built once");
    for (Eigen::VectorXd* x : {&q_old_, &v_old_, &du_, &xt_}) x->setZero(3 * n);
  }
  if (!implicit) {
    for (Eigen::VectorXd* x : {&a1_, &qt_}) x->setZero(3 * n);
    if (scene_.integrator == Integrator::heun || scene_.integrator == Integrator::rk4) {
      a2_.setZero(3 * n);
      if (damping_term_) vt_.setZero(3 * n);
    }
    if (scene_.integrator == Integrator::rk4) a3_.setZero(3 * n), a4_.setZero(3 * n);
  }
  if (implicit || !skip.stiffness) {
    imp_ = std::make_unique<Implicit>();
    Implicit& s = *imp_;
    const double mass_factor = 1 + (implicit ? scene_.dt * scene_.damping : 0.0);
    // automatic also tries CG with the other preconditioner (block-Jacobi or multigrid)
    const auto other = scene_.preconditioner == PreconditionedCG::Preconditioner::multigrid
                           ? PreconditionedCG::Preconditioner::block_jacobi
                           : PreconditionedCG::Preconditioner::multigrid;
    solver_ = implicit ? (scene_.solver == Solver::automatic ? Solver::ldlt : scene_.solver)
                       : Solver::cg;
    if (implicit && !skip.pattern) {
      s.generic = true;
      s.natural.init_slots(natural_unknowns(n, scene_.pinned), scene_.mesh.m, mass_factor);
      if (scene_.solver != Solver::cg) {  // LDL^T (automatic tries it): the chapters' M and P
        s.generic_M = mass_factor * mass_matrix(scene_.mesh.m);
        s.generic_P = selection_matrix(n, scene_.pinned);
      }
      if (scene_.solver != Solver::ldlt) {
        s.cgs.init_slots(s.natural.u, scene_.mesh.m, mass_factor);
        s.cg = PreconditionedCG(s.cgs.u.slots(), scene_.preconditioner);
        if (scene_.solver == Solver::automatic) s.cg_other = PreconditionedCG(s.cgs.u.slots(), other);
      }
    } else {
      const bool want_ldl = implicit && scene_.solver != Solver::cg;
      const bool want_cg = !implicit || scene_.solver != Solver::ldlt;
      if (want_ldl) {
        s.ldl.init(springs_, amd_unknowns(n, scene_.pinned, springs_), scene_.mesh.m,
                   mass_factor);
        s.ldlt.analyzePattern(s.ldl.B.A);  // symbolic analysis, once
        s.ldl_built = true;
      }
      if (want_cg) {
        s.cgs.init(springs_, natural_unknowns(n, scene_.pinned), scene_.mesh.m, mass_factor);
        s.cg = PreconditionedCG(s.cgs.u.slots(), scene_.preconditioner);
        if (scene_.solver == Solver::automatic) s.cg_other = PreconditionedCG(s.cgs.u.slots(), other);
        s.cg_built = true;
      }
      if (implicit && linear_ && skip.constant_matrix) {
        // K is constant (zero rest lengths: every spring's H = k I), so A is too: assemble
        // and factorise it once; each step then only computes f and solves.
        const double dt2 = scene_.dt * scene_.dt;
        if (s.ldl_built) {
          s.ldl.assemble(springs_, scene_.hessian, dt2, q_.data(), f_.data());
          s.ldlt.refactorise(s.ldl.B.A);
          check_pivots(s.ldlt.info() == Eigen::Success, s.ldlt.pivots());
        }
        if (s.cg_built) {
          s.cgs.assemble(springs_, scene_.hessian, dt2, q_.data(), f_.data());
          s.cg.set_preconditioner(s.cgs.B);
          if (scene_.solver == Solver::automatic) s.cg_other.set_preconditioner(s.cgs.B);
        }
        s.constant = true;
      }
    }
  }
  set_state(q_, v_);
}

void Simulator::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  require_size("state q", q.size(), 3 * vertices());
  require_size("state v", v.size(), 3 * vertices());
  require_finite("state q", q);
  require_finite("state v", v);
  q_ = q;
  v_ = v;
  for (Eigen::Index i = 0; i < scene_.pinned.size(); ++i) v_.segment<3>(3 * scene_.pinned[i]).setZero();
  q_start_ = q_;
  energy_limit_ = scene_.energy_growth * std::max(std::abs(energy().total()), 1.0);
  stable_dt_ = omega_ = -1;
}

MeshEnergy Simulator::energy() const { return sim::energy(scene_, springs_, q_, v_); }

// ---------------------------------------------------------------------------------------------
// Anchors: outside springs to points in space
// ---------------------------------------------------------------------------------------------

void Simulator::set_anchors(const std::vector<Anchor>& anchors) {
  validate_anchors(vertices(), anchors);
  if (!anchors.empty() && scene_.max_newton_iterations > 1)
    throw std::invalid_argument("anchors cannot be combined with the energy safeguard "
                                "(max_newton_iterations > 1): its line search knows only the "
                                "scene's energy");
  anchors_.assign(anchors.begin(), anchors.end());  // no allocation once the capacity is there
}

// ---------------------------------------------------------------------------------------------
// The step driver
// ---------------------------------------------------------------------------------------------

double Simulator::kinetic() const { return 0.5 * m3_.dot(v_.cwiseAbs2()); }

void Simulator::check_divergence(double T) {
  // T alone: a non-finite q makes the forces, hence v and T, non-finite too (q+ = q + dt v+).
  if (!(T <= energy_limit_))
    throw Diverged(name(scene_.integrator), steps_, scene_.dt, stable_dt_bound());
}

void Simulator::step() {
  double T = 0;  // the kinetic energy after the step
  if (is_explicit(scene_.integrator)) {
    T = explicit_step();
  } else {
    const bool trial = scene_.solver == Solver::automatic && steps_ < 9;
    const Clock::time_point t0 = trial ? Clock::now() : Clock::time_point{};
    const bool safeguard = scene_.max_newton_iterations > 1;
    const double before = safeguard ? energy().total() : 0.0;
    if (safeguard) q_old_ = q_, v_old_ = v_;
    implicit_step();
    if (safeguard) newton_safeguard(before);
    if (trial) {
      Implicit& s = *imp_;
      double& best = s.trial[steps_ / 3];
      best = std::min(best, since(t0));
      if (steps_ == 8) {  // keep the fastest (LDL^T when CG failed)
        const int pick = s.cg_failed ? 0 : static_cast<int>(std::min_element(s.trial, s.trial + 3) - s.trial);
        solver_ = pick == 0 ? Solver::ldlt : Solver::cg;
        s.use_other = pick == 2;
      }
    }
    T = kinetic();
  }
  ++steps_;
  ++times_.steps;
  check_divergence(T);
}

void Simulator::run(long steps) {
  for (long n = 0; n < steps; ++n) step();
}
// ---------------------------------------------------------------------------------------------
// Descriptions
// ---------------------------------------------------------------------------------------------

std::string Simulator::solver_description() const {
  if (!imp_ || is_explicit(scene_.integrator)) return "none";
  if (solver_ == Solver::ldlt) return "LDLT";
  using P = PreconditionedCG::Preconditioner;
  P p = scene_.preconditioner;
  if (imp_->use_other) p = p == P::multigrid ? P::block_jacobi : P::multigrid;
  return p == P::multigrid ? "CG, multigrid" : p == P::block_jacobi ? "CG, block-Jacobi" : "CG, Jacobi";
}

double Simulator::last_residual() const {
  if (!imp_) return 0;
  const Implicit& s = *imp_;
  if (s.residual >= 0) return s.residual;
  if (s.generic) {
    const Eigen::VectorXd r = s.natural.b - s.generic_A * s.natural.x;
    return r.norm() / s.natural.b.norm();
  }
  const Eigen::VectorXd r = s.ldl.b - s.ldl.B.A.selfadjointView<Eigen::Upper>() * s.ldl.x;
  return r.norm() / s.ldl.b.norm();
}

std::string Simulator::stages() const {
  std::ostringstream out;
  const Skips& skip = scene_.skips;
  const bool implicit = !is_explicit(scene_.integrator);
  out << name(scene_.integrator) << ", " << vertices() << " vertices, " << springs_.size()
      << " springs, " << scene_.pinned.size() << " pinned\n";
  if (!implicit)
    out << (imp_ ? "forces and stiffness K assembled (stiffness skip off)\n"
                 : "forces only: no stiffness assembly (explicit integrator)\n");
  if (linear_) out << "linear springs (rest length 0): forces without square roots\n";
  out << (gravity_term_ ? "gravity term\n" : "no gravity term (g = 0)\n");
  out << (damping_term_ ? "damping term\n" : "no damping term (alpha = 0)\n");
  if (!implicit && !damping_term_ &&
      (scene_.integrator == Integrator::heun || scene_.integrator == Integrator::rk4))
    out << "no velocity stages (Runge-Kutta-Nystrom form: the force does not depend on v)\n";
  if (implicit) {
    out << "Hessian: " << (scene_.hessian == Hessian::exact ? "exact" : "projected (1 - l0/l >= 0)")
        << "\n";
    if (imp_->generic)
      out << "pattern rebuilt every step (triplets, ordering, analysis: pattern skip off)\n";
    else
      out << "pattern and symbolic analysis built once; values refilled through indices\n";
    if (imp_->constant) out << "constant matrix: factorised once\n";
    if (scene_.max_newton_iterations > 1)
      out << "energy safeguard: up to " << scene_.max_newton_iterations - 1
          << " more Newton iterations when a step raises the energy\n";
    out << "solver: " << name(scene_.solver);
    if (scene_.solver == Solver::automatic && steps_ >= 9) out << " (chose " << solver_description() << ")";
    out << "\n";
    if (imp_->cg_built && !imp_->generic)
      out << (imp_->cgs.u.identity() && skip.reduction ? "CG: no reduction (nothing pinned)\n"
                                                        : "CG: reduced to the free vertices\n");
  }
  return out.str();
}

}  // namespace wb::sim
