#include "wb/step_driver.h"

#include "wb/mode_stability.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace wb {

StepDriver::StepDriver(std::unique_ptr<StepKernels> kernels) : kernels_(std::move(kernels)) {
  if (!kernels_) throw std::invalid_argument("StepDriver: no kernels");
  const Scene& scene = kernels_->scene();
  const long n = scene.mesh.vertices();
  m3_.resize(3 * n);
  for (long i = 0; i < n; ++i) m3_.segment<3>(3 * i).setConstant(scene.mesh.m[i]);
  q_linearised_ = flatten(scene.mesh.X);
}

void StepDriver::set_anchors(const std::vector<Anchor>& anchors) {
  validate_anchors(scene().mesh.vertices(), anchors);
  kernels_->accept_anchors(anchors);
  anchors_.assign(anchors.begin(), anchors.end());  // no allocation once the capacity is there
}

void StepDriver::validate_state(const VectorXd& q, const VectorXd& v) const {
  require_size("state q", q.size(), m3_.size());
  require_size("state v", v.size(), m3_.size());
  require_finite("state q", q);
  require_finite("state v", v);
}

void StepDriver::zero_pinned_velocities(VectorXd& v) const {
  const Eigen::VectorXi& pinned = scene().pinned;
  for (Eigen::Index i = 0; i < pinned.size(); ++i) v.segment<3>(3 * pinned[i]).setZero();
}

void StepDriver::set_divergence(const DivergenceRule& rule) {
  T_max_ = rule.kinetic_limit(E_0_.value_or(0.0));  // checks the rule before taking it
  divergence_ = rule;
  if (!E_0_) T_max_ = std::numeric_limits<double>::infinity();
}

void StepDriver::set_start(const VectorXd& q, const VectorXd& v) {
  validate_state(q, v);
  try {
    E_0_ = kernels_->energy(q, v).total();
  } catch (const NotImplemented&) {
    E_0_ = kinetic_energy(v);
  }
  T_max_ = divergence_.kinetic_limit(*E_0_);
}

void StepDriver::set_linearisation(const VectorXd& q) {
  require_size("linearisation point q", q.size(), m3_.size());
  q_linearised_ = q;
  omega_ = -1;
}

// ---------------------------------------------------------------------------------------------
// The step
// ---------------------------------------------------------------------------------------------

void StepDriver::step(VectorXd& q, VectorXd& v) {
  require_size("state q", q.size(), m3_.size());
  require_size("state v", v.size(), m3_.size());
  if (!E_0_) set_start(q, v);
  if (is_whole_step(scene().integrator))
    kernels_->whole_step(anchors_, q, v);
  else
    implicit_step(q, v);
  ++steps_;
  check_state(q, v);
}

// Assemble, factorise, check, solve (again from the assembly when the kernels changed solver).
// LDL^T solves an indefinite system without complaint, and the step it gives gains energy
// (with the exact Hessian, compressed springs make the matrix indefinite): the signs of D say
// so before the step is taken.
void StepDriver::implicit_step(VectorXd& q, VectorXd& v) {
  const Scene& s = scene();
  for (int attempt = 0; attempt < 2; ++attempt) {
    kernels_->assemble(steps_ + 1, anchors_, q, v);
    const std::optional<StepMatrixPivots> pivots = kernels_->factorise();
    if (pivots && !pivots->positive_definite())
      throw IndefiniteStep(steps_ + 1, s.dt, *pivots,
                           s.pinned.size() > 0 ? "P (M - dt^2 K) P^T" : "M - dt^2 K");
    if (kernels_->solve(q, v)) return;
  }
  throw std::logic_error("StepDriver: the kernels asked for the step again twice");
}

// The divergence rule (wb/core.h). Two vectorised reductions (T, and the sum of q: not finite
// when any q_i is not), so that a small system's step pays little for the test.
void StepDriver::check_state(const VectorXd& q, const VectorXd& v) {
  const bool sized = q.size() == m3_.size() && v.size() == m3_.size();
  const double T = sized ? kinetic_energy(v) : 0.0;
  if (DivergenceRule::diverged(sized && std::isfinite(q.sum()), T, T_max_))
    throw Diverged(name(scene().integrator), steps_, scene().dt, stable_dt_bound());
}

// ---------------------------------------------------------------------------------------------
// The stable step bound
// ---------------------------------------------------------------------------------------------

double StepDriver::max_frequency() const {
  if (omega_ < 0) omega_ = kernels_->max_frequency(q_linearised_);
  return omega_;
}

double StepDriver::stable_dt_bound() const {
  const double infinity = std::numeric_limits<double>::infinity();
  const Scene& s = scene();
  if (!is_explicit(s.integrator)) return infinity;
  const double w = max_frequency();
  if (!(w > 0) || !std::isfinite(w)) return infinity;
  return stable_step_of_mode(s.integrator, Oscillator{w * w, s.damping}, 1e3 / w);
}

}  // namespace wb
