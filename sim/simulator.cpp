// The fast simulator (see simulator.h for the stages it skips and why the math is the same):
// the fast kernels' construction (the stages a scene needs) and descriptions, and Simulator,
// the step driver (wb/step_driver.h) on them with its state. The stages live beside it:
// explicit_step.cpp, rk4_nystrom.cpp, implicit_step.cpp, newton_safeguard.cpp, spectrum.cpp;
// the scene in scene.cpp.
#include "wb/sim/simulator.h"
#include "energy_safeguard.h"
#include "fast_kernels.h"
#include "implicit_systems.h"
#include "solver_paths.h"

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
  mg3_ = m3_.cwiseProduct(g3_);
  gravity_term_ = !(skip.zero_gravity && setup_.g.isZero(0));
  damping_term_ = !(skip.zero_damping && setup_.damping == 0);
  linear_ = springs_.linear();
  f_ = Eigen::VectorXd::Zero(3 * n);

  const bool implicit = !is_explicit(setup_.integrator);
  const detail::PathScene scene{setup_, springs_, m3_, 1 + (implicit ? setup_.dt * setup_.damping : 0.0)};
  if (implicit && setup_.max_newton_iterations > 1) {
    if (setup_.solver != Solver::ldlt || !skip.pattern)
      throw std::invalid_argument("the energy safeguard (max_newton_iterations > 1) needs the LDLT "
                                  "solver with the pattern built once");
    safeguard_ = std::make_unique<detail::EnergySafeguard>(scene, mg3_);
  }
  if (implicit) {
    path_ = detail::solver_path(scene);
  } else {
    for (Eigen::VectorXd* x : {&a1_, &qt_}) x->setZero(3 * n);
    if (setup_.integrator == Integrator::heun || setup_.integrator == Integrator::rk4) {
      a2_.setZero(3 * n);
      if (damping_term_) vt_.setZero(3 * n);
    }
    if (setup_.integrator == Integrator::rk4) a3_.setZero(3 * n), a4_.setZero(3 * n);
  }
  if (!implicit && !skip.stiffness) {  // K assembled as code that always builds f and K does
    stiffness_ = std::make_unique<detail::CgSystem>();
    stiffness_->init(springs_, natural_unknowns(n, setup_.pinned), setup_.mesh.m, 1.0);
  }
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

Solver FastKernels::solver_in_use() const { return path_ ? path_->solver() : Solver::cg; }

std::string FastKernels::solver_description() const { return path_ ? path_->name() : "none"; }

double FastKernels::last_residual() const { return path_ ? path_->residual() : 0; }

std::string FastKernels::stages() const {
  std::ostringstream out;
  const bool implicit = !is_explicit(setup_.integrator);
  out << name(setup_.integrator) << ", " << vertices() << " vertices, " << springs_.size()
      << " springs, " << setup_.pinned.size() << " pinned\n";
  if (!implicit)
    out << (stiffness_ ? "forces and stiffness K assembled (stiffness skip off)\n"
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
    path_->describe(out);
    if (setup_.max_newton_iterations > 1)
      out << "energy safeguard: up to " << setup_.max_newton_iterations - 1
          << " more Newton iterations when a step raises the energy\n";
    out << "solver: " << name(setup_.solver);
    if (setup_.solver == Solver::automatic && !path_->choosing()) out << " (chose " << path_->name() << ")";
    out << "\n";
  }
  return out.str();
}

}  // namespace wb::sim
