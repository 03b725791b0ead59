// The fast simulator (see simulator.h for the stages it skips and why the math is the same):
// the fast kernels' construction (the stages a scene needs) and descriptions, and Simulator,
// the step driver (wb/step_driver.h) on them with its state. The stages live beside it:
// explicit_step.cpp, rk4_nystrom.cpp, implicit_step.cpp, newton_safeguard.cpp, spectrum.cpp;
// the scene in scene.cpp.
#include "wb/sim/simulator.h"
#include "fast_kernels.h"
#include "implicit_systems.h"

#include "assembly.h"  // the generic path's M and P: chapters 6 and 7
#include "pins.h"
#include "wb/core.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace wb::sim {

// ---------------------------------------------------------------------------------------------
// Construction: the stages a scene needs
// ---------------------------------------------------------------------------------------------

FastKernels::~FastKernels() = default;

FastKernels::FastKernels(Setup setup) : setup_(std::move(setup)) {
  CoordinateMasses per(setup_);  // validates the scene first
  if (setup_.integrator == Integrator::backward_euler)
    throw std::invalid_argument("backward Euler is chapter 3's dense 6n x 6n solve, which the fast kernels do "
                                "not have: step the scene with wb::textbook_kernels (chapter 7's "
                                "wb::Simulation), or with linearly_implicit, its sparse linearisation");
  springs_ = SpringSet(setup_.mesh);
  m3_ = std::move(per.m), w3_ = std::move(per.w), g3_ = std::move(per.g);
  const int n = vertices();
  const Skips& skip = setup_.skips;
  const Eigen::VectorXd q0 = flatten(setup_.mesh.X);
  mg3_ = m3_.cwiseProduct(g3_);
  gravity_term_ = !(skip.zero_gravity && setup_.g.isZero(0));
  damping_term_ = !(skip.zero_damping && setup_.damping == 0);
  linear_ = springs_.linear();
  f_ = Eigen::VectorXd::Zero(3 * n);

  const bool implicit = !is_explicit(setup_.integrator);
  if (implicit && setup_.max_newton_iterations > 1) {
    if (setup_.solver != Solver::ldlt || !skip.pattern)
      throw std::invalid_argument("the energy safeguard (max_newton_iterations > 1) needs the LDLT "
                                  "solver with the pattern built once");
    for (Eigen::VectorXd* x : {&q_old_, &v_old_, &du_, &xt_}) x->setZero(3 * n);
  }
  if (!implicit) {
    for (Eigen::VectorXd* x : {&a1_, &qt_}) x->setZero(3 * n);
    if (setup_.integrator == Integrator::heun || setup_.integrator == Integrator::rk4) {
      a2_.setZero(3 * n);
      if (damping_term_) vt_.setZero(3 * n);
    }
    if (setup_.integrator == Integrator::rk4) a3_.setZero(3 * n), a4_.setZero(3 * n);
  }
  if (implicit || !skip.stiffness) {
    imp_ = std::make_unique<Implicit>();
    Implicit& s = *imp_;
    s.trial = detail::SolverTrial(implicit && setup_.solver == Solver::automatic);
    const double mass_factor = 1 + (implicit ? setup_.dt * setup_.damping : 0.0);
    // automatic also tries CG with the other preconditioner (block-Jacobi or multigrid)
    const auto other = setup_.preconditioner == PreconditionedCG::Preconditioner::multigrid
                           ? PreconditionedCG::Preconditioner::block_jacobi
                           : PreconditionedCG::Preconditioner::multigrid;
    solver_ = implicit ? (setup_.solver == Solver::automatic ? Solver::ldlt : setup_.solver)
                       : Solver::cg;
    if (implicit && !skip.pattern) {
      s.generic = true;
      s.natural.init_slots(natural_unknowns(n, setup_.pinned), setup_.mesh.m, mass_factor);
      if (setup_.solver != Solver::cg) {  // LDL^T (automatic tries it): the chapters' M and P
        s.generic_M = mass_factor * mass_matrix(setup_.mesh.m);
        s.generic_P = selection_matrix(n, setup_.pinned);
      }
      if (setup_.solver != Solver::ldlt) {
        s.cgs.init_slots(s.natural.u, setup_.mesh.m, mass_factor);
        s.cg = PreconditionedCG(s.cgs.u.slots(), setup_.preconditioner);
        if (setup_.solver == Solver::automatic) s.cg_other = PreconditionedCG(s.cgs.u.slots(), other);
      }
    } else {
      const bool want_ldl = implicit && setup_.solver != Solver::cg;
      const bool want_cg = !implicit || setup_.solver != Solver::ldlt;
      if (want_ldl) {
        s.ldl.init(springs_, amd_unknowns(n, setup_.pinned, springs_), setup_.mesh.m,
                   mass_factor);
        s.ldlt.analyzePattern(s.ldl.B.A);  // symbolic analysis, once
        s.ldl_built = true;
      }
      if (want_cg) {
        s.cgs.init(springs_, natural_unknowns(n, setup_.pinned), setup_.mesh.m, mass_factor);
        s.cg = PreconditionedCG(s.cgs.u.slots(), setup_.preconditioner);
        if (setup_.solver == Solver::automatic) s.cg_other = PreconditionedCG(s.cgs.u.slots(), other);
        s.cg_built = true;
      }
      if (implicit && linear_ && skip.constant_matrix) {
        // K is constant (zero rest lengths: every spring's H = k I), so A is too: assemble
        // and factorise it once; each step then only computes f and solves.
        const double dt2 = setup_.dt * setup_.dt;
        if (s.ldl_built) {
          s.ldl.assemble(springs_, setup_.hessian, dt2, q0.data(), f_.data());
          s.ldlt.refactorise(s.ldl.B.A);  // checked by the driver before the first step
          s.constant_pivots = step_matrix_pivots(s.ldlt.pivots(), s.ldlt.info() == Eigen::Success);
        }
        if (s.cg_built) {
          s.cgs.assemble(springs_, setup_.hessian, dt2, q0.data(), f_.data());
          s.cg.set_preconditioner(s.cgs.B);
          if (setup_.solver == Solver::automatic) s.cg_other.set_preconditioner(s.cgs.B);
        }
        s.constant = true;
      }
    }
  }
  f_.setZero();
}

void FastKernels::accept_anchors(const std::vector<Anchor>& anchors) const {
  if (!anchors.empty() && setup_.max_newton_iterations > 1)
    throw std::invalid_argument("anchors cannot be combined with the energy safeguard "
                                "(max_newton_iterations > 1): its line search knows only the "
                                "scene's energy");
}

MeshEnergy FastKernels::energy(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  return sim::energy(setup_, springs_, q, v);
}

std::string FastKernels::description() const {
  const std::string solver = solver_description();
  return solver == "none" ? "fast engine (sim/)" : "fast engine (sim/, " + solver + ")";
}

std::unique_ptr<StepKernels> fast_kernels(Setup setup) {
  return std::make_unique<FastKernels>(std::move(setup));
}

// ---------------------------------------------------------------------------------------------
// Simulator: the driver on the fast kernels, and the state
// ---------------------------------------------------------------------------------------------

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

Simulator::Simulator(Setup setup)
    : StepDriver(std::make_unique<FastKernels>(std::move(setup))),
      fast_(static_cast<FastKernels*>(&kernels())) {
  const Scene& s = scene();
  set_state(flatten(s.mesh.X), Eigen::VectorXd::Zero(3 * s.mesh.vertices()));
}

void Simulator::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  validate_state(q, v);
  q_ = q;
  v_ = v;
  zero_pinned_velocities(v_);
  set_linearisation(q_);
  set_start(q_, v_);
}

MeshEnergy Simulator::energy() const { return StepDriver::energy(q_, v_); }

void Simulator::step() {
  StepDriver::step(q_, v_);
  ++fast_->times().steps;
}

void Simulator::run(long steps) {
  for (long n = 0; n < steps; ++n) step();
}

std::string Simulator::stages() const { return fast_->stages(); }
const Setup& Simulator::scene() const { return fast_->setup(); }
const PhaseTimes& Simulator::times() const { return fast_->times(); }
void Simulator::reset_times() { fast_->times() = PhaseTimes{}; }
Solver Simulator::solver_in_use() const { return fast_->solver_in_use(); }
std::string Simulator::solver_description() const { return fast_->solver_description(); }
double Simulator::last_residual() const { return fast_->last_residual(); }

// ---------------------------------------------------------------------------------------------
// Descriptions
// ---------------------------------------------------------------------------------------------

std::string FastKernels::solver_description() const {
  if (!imp_ || is_explicit(setup_.integrator)) return "none";
  if (solver_ == Solver::ldlt) return "LDLT";
  using P = PreconditionedCG::Preconditioner;
  P p = setup_.preconditioner;
  if (imp_->uses_other_cg()) p = p == P::multigrid ? P::block_jacobi : P::multigrid;
  return p == P::multigrid ? "CG, multigrid" : p == P::block_jacobi ? "CG, block-Jacobi" : "CG, Jacobi";
}

double FastKernels::last_residual() const {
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

std::string FastKernels::stages() const {
  std::ostringstream out;
  const Skips& skip = setup_.skips;
  const bool implicit = !is_explicit(setup_.integrator);
  out << name(setup_.integrator) << ", " << vertices() << " vertices, " << springs_.size()
      << " springs, " << setup_.pinned.size() << " pinned\n";
  if (!implicit)
    out << (imp_ ? "forces and stiffness K assembled (stiffness skip off)\n"
                 : "forces only: no stiffness assembly (explicit integrator)\n");
  if (linear_) out << "linear springs (rest length 0): forces without square roots\n";
  out << (gravity_term_ ? "gravity term\n" : "no gravity term (g = 0)\n");
  out << (damping_term_ ? "damping term\n" : "no damping term (alpha = 0)\n");
  if (!implicit && !damping_term_ &&
      (setup_.integrator == Integrator::heun || setup_.integrator == Integrator::rk4))
    out << "no velocity stages (Runge-Kutta-Nystrom form: the force does not depend on v)\n";
  if (implicit) {
    out << "Hessian: " << (setup_.hessian == Hessian::exact ? "exact" : "projected (1 - l0/l >= 0)")
        << "\n";
    if (imp_->generic)
      out << "pattern rebuilt every step (triplets, ordering, analysis: pattern skip off)\n";
    else
      out << "pattern and symbolic analysis built once; values refilled through indices\n";
    if (imp_->constant) out << "constant matrix: factorised once\n";
    if (setup_.max_newton_iterations > 1)
      out << "energy safeguard: up to " << setup_.max_newton_iterations - 1
          << " more Newton iterations when a step raises the energy\n";
    out << "solver: " << name(setup_.solver);
    if (setup_.solver == Solver::automatic && !imp_->trial.running()) out << " (chose " << solver_description() << ")";
    out << "\n";
    if (imp_->cg_built && !imp_->generic)
      out << (imp_->cgs.u.identity() && skip.reduction ? "CG: no reduction (nothing pinned)\n"
                                                        : "CG: reduced to the free vertices\n");
  }
  return out.str();
}

}  // namespace wb::sim
