// Given driver (not an exercise): see simulate.h.
#include "simulate.h"

#include "euler.h"
#include "runge_kutta.h"
#include "springs_3d.h"

#include <algorithm>
#include <cmath>

#include <limits>
#include <stdexcept>
#include <string>

namespace wb {

VectorXd gravity_forces(const VectorXd& q, const VectorXd& m, const Vector3d& g) {
  VectorXd f(q.size());
  for (Eigen::Index i = 0; i < m.size(); ++i)
    f.segment<3>(3 * i) = -gravity_gradient(q.segment<3>(3 * i), m[i], g);
  return f;
}

double mesh_potential_energy(const Scene& scene, const VectorXd& q) {
  const Mesh& mesh = scene.mesh;
  double V = 0;
  for (Eigen::Index j = 0; j < mesh.springs(); ++j)
    V += spring_potential_energy(q.segment<3>(3 * mesh.E(j, 0)), q.segment<3>(3 * mesh.E(j, 1)),
                                 mesh.l0[j], mesh.k[j]);
  for (Eigen::Index i = 0; i < mesh.vertices(); ++i)
    V += gravity_potential_energy(q.segment<3>(3 * i), mesh.m[i], scene.g);
  return V;
}

MeshEnergy mesh_energy(const Scene& scene, const MeshState& s) {
  const Mesh& mesh = scene.mesh;
  MeshEnergy e;
  for (Eigen::Index i = 0; i < mesh.vertices(); ++i) {
    e.T += particle_kinetic_energy(s.v.segment<3>(3 * i), mesh.m[i]);
    e.V_gravity += gravity_potential_energy(s.q.segment<3>(3 * i), mesh.m[i], scene.g);
  }
  e.V_springs = mesh_potential_energy(scene, s.q) - e.V_gravity;
  return e;
}

Dynamics mesh_dynamics(const Scene& scene, const std::vector<Anchor>& anchors) {
  validate_anchors(scene.mesh.vertices(), anchors);
  const long n = scene.mesh.vertices();
  VectorXd m3(3 * n), mask = VectorXd::Ones(3 * n);
  for (Eigen::Index i = 0; i < n; ++i) m3.segment<3>(3 * i).setConstant(scene.mesh.m[i]);
  for (Eigen::Index p = 0; p < scene.pinned.size(); ++p) mask.segment<3>(3 * scene.pinned[p]).setZero();
  const auto f = [scene, anchors, m3, mask](const VectorXd& q, const VectorXd& v, VectorXd& out) {
    const Mesh& mesh = scene.mesh;
    out = assemble_forces(q, mesh.E, mesh.l0, mesh.k) + gravity_forces(q, mesh.m, scene.g);
    if (scene.damping != 0) out -= scene.damping * m3.cwiseProduct(v);
    add_anchor_forces(anchors, q, out);
    out.array() *= mask.array();
  };
  const auto K = [scene, anchors, mask](const VectorXd& q, MatrixXd& out) {
    const Mesh& mesh = scene.mesh;
    Eigen::SparseMatrix<double> Ks = scene.hessian == Hessian::projected
                                         ? assemble_projected_stiffness(q, mesh.E, mesh.l0, mesh.k)
                                         : assemble_stiffness(q, mesh.E, mesh.l0, mesh.k);
    add_anchor_stiffness(anchors, Ks);
    out = mask.asDiagonal() * MatrixXd(Ks);
  };
  return Dynamics(m3, f, K, [scene](const VectorXd& q) { return mesh_potential_energy(scene, q); });
}

MeshState rest_state(const Scene& scene) {
  const VectorXd q = flatten(scene.mesh.X);
  return {q, VectorXd::Zero(q.size())};
}

// ---------------------------------------------------------------------------------------------
// Simulation: M, (1 + dt alpha) M and P once; f, K (and the check of the step matrix) each step
// ---------------------------------------------------------------------------------------------

namespace {

// The explicit integrators of chapters 3 and 4, as the scene names them (a workspace of 4
// slopes each, as wb::integrate gives: a step may use any of them).
Method chapter_method(Integrator integrator) {
  switch (integrator) {
    case Integrator::forward_euler: return {"forward Euler", forward_euler_step};
    case Integrator::symplectic_euler: return {"symplectic Euler", symplectic_euler_step};
    case Integrator::heun: return {"Heun", heun_step};
    case Integrator::rk4: return {"RK4", rk4_step};
    case Integrator::linearly_implicit: break;
  }
  throw std::invalid_argument(std::string(name(integrator)) + " is not an explicit integrator");
}

}  // namespace

Simulation::Simulation(const Scene& scene)
    : scene_(scene), ldlt_(std::make_shared<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>()) {
  validate_scene(scene_);
  if (is_explicit(scene_.integrator)) {  // chapter 3's or 4's step: no M, no P
    method_ = chapter_method(scene_.integrator);
    dynamics_ = std::make_shared<const Dynamics>(mesh_dynamics(scene_));
    workspace_ = std::make_shared<Workspace>(3 * scene_.mesh.vertices(), method_.stages);
    return;
  }
  M_ = mass_matrix(scene_.mesh.m);
  // f_d = -alpha M v taken implicitly: ((1 + dt alpha) M - dt^2 K) v+ = M v + dt f is the
  // exercise's step (eq. 6.7) with M_step = (1 + dt alpha) M and f + f_d for f.
  M_step_ = (1 + scene_.dt * scene_.damping) * M_;
  if (scene_.pinned.size() > 0)
    P_ = selection_matrix(static_cast<int>(scene_.mesh.vertices()), scene_.pinned);
}

VectorXd Simulation::free_force(const VectorXd& q) const {
  const Mesh& mesh = scene_.mesh;
  const VectorXd f =
      assemble_forces(q, mesh.E, mesh.l0, mesh.k) + gravity_forces(q, mesh.m, scene_.g);
  if (scene_.pinned.size() == 0) return f;
  return P_.size() > 0 ? VectorXd(P_ * f)  // (an explicit integrator's driver made no P)
                       : VectorXd(selection_matrix(static_cast<int>(mesh.vertices()), scene_.pinned) * f);
}

Eigen::SparseMatrix<double> Simulation::stiffness(const VectorXd& q) const {
  const Mesh& mesh = scene_.mesh;
  return scene_.hessian == Hessian::projected ? assemble_projected_stiffness(q, mesh.E, mesh.l0, mesh.k)
                                              : assemble_stiffness(q, mesh.E, mesh.l0, mesh.k);
}

// The step's matrix, factorised once more with its pattern analysed once, must be positive
// definite: LDL^T solves an indefinite one without complaint, and that step gains energy. With
// every spring stretched (l >= l0), and always with the projected Hessian, -K is positive
// semi-definite and there is nothing to check.
void Simulation::check_step_matrix(const VectorXd& q, const Eigen::SparseMatrix<double>& K,
                                   long step) {
  if (scene_.hessian == Hessian::projected || !any_spring_compressed(q)) return;
  const double dt = scene_.dt;
  const bool pinned = scene_.pinned.size() > 0;
  const Eigen::SparseMatrix<double> A =
      pinned ? Eigen::SparseMatrix<double>(P_ * (M_step_ - dt * dt * K) * P_.transpose())
             : Eigen::SparseMatrix<double>(M_step_ - dt * dt * K);
  if (A.nonZeros() != analysed_nonzeros_) ldlt_->analyzePattern(A), analysed_nonzeros_ = A.nonZeros();
  ldlt_->factorize(A);
  const StepMatrixPivots pivots = step_matrix_pivots(*ldlt_);
  if (!pivots.positive_definite())
    throw IndefiniteStep(step, dt, pivots, pinned ? "P (M - dt^2 K) P^T" : "M - dt^2 K");
}

void Simulation::set_anchors(const std::vector<Anchor>& anchors) {
  validate_anchors(scene_.mesh.vertices(), anchors);
  anchors_ = anchors;
  if (dynamics_) dynamics_ = std::make_shared<const Dynamics>(mesh_dynamics(scene_, anchors_));
}

bool Simulation::any_spring_compressed(const VectorXd& q) const {
  const Mesh& mesh = scene_.mesh;
  for (Eigen::Index j = 0; j < mesh.springs(); ++j)
    if (spring_length(q.segment<3>(3 * mesh.E(j, 0)), q.segment<3>(3 * mesh.E(j, 1))) < mesh.l0[j])
      return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// Explicit integrators: chapter 3's and 4's steps on the scene's equations of motion
// ---------------------------------------------------------------------------------------------

MeshState Simulation::explicit_step(const MeshState& s) {
  State y(s.q, s.v);
  method_.step(*dynamics_, scene_.dt, y, *workspace_);
  ++steps_taken_;
  if (y.q.size() != s.q.size() || y.v.size() != s.v.size() || !y.q.allFinite() || !y.v.allFinite())
    throw Diverged(method_.name, steps_taken_, scene_.dt, stable_dt_bound());
  return {y.q, y.v};
}

namespace {

// omega_max^2 of the scene at rest: the largest eigenvalue of W^1/2 (-K) W^1/2 (W = M^-1, 0 at
// the pins) by power iteration on chapter 6's K.
double max_frequency(const Scene& scene) {
  const Mesh& mesh = scene.mesh;
  const Eigen::SparseMatrix<double> K = assemble_stiffness(flatten(mesh.X), mesh.E, mesh.l0, mesh.k);
  VectorXd w(3 * mesh.vertices());
  for (Eigen::Index i = 0; i < mesh.vertices(); ++i) w.segment<3>(3 * i).setConstant(1 / std::sqrt(mesh.m[i]));
  for (Eigen::Index p = 0; p < scene.pinned.size(); ++p) w.segment<3>(3 * scene.pinned[p]).setZero();
  VectorXd x = w.unaryExpr([](double wi) { return wi > 0 ? 1.0 : 0.0; });
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] *= 1 + 0.3 * std::sin(1.7 * static_cast<double>(i));
  double lambda = 0;
  for (int it = 0; it < 500 && x.norm() > 0; ++it) {
    x.normalize();
    const VectorXd y = -(w.asDiagonal() * (K * (w.asDiagonal() * x)));
    lambda = x.dot(y);
    x = y;
  }
  return std::sqrt(std::max(lambda, 0.0));
}

}  // namespace

double Simulation::stable_dt_bound() const {
  const double infinity = std::numeric_limits<double>::infinity();
  if (!is_explicit(scene_.integrator) || scene_.damping != 0) return infinity;
  if (scene_.integrator == Integrator::forward_euler || scene_.integrator == Integrator::heun) return 0;
  const double factor = scene_.integrator == Integrator::symplectic_euler ? 2 : 2 * std::sqrt(2.0);
  try {
    return factor / max_frequency(scene_);
  } catch (const NotImplemented&) {  // a student's assemble_stiffness still to write: no bound
    return infinity;
  }
}

// ---------------------------------------------------------------------------------------------
// The step
// ---------------------------------------------------------------------------------------------

MeshState Simulation::step(const MeshState& s) {
  const Mesh& mesh = scene_.mesh;
  require_size("state q", s.q.size(), 3 * mesh.vertices());
  require_size("state v", s.v.size(), 3 * mesh.vertices());
  if (dynamics_) return explicit_step(s);
  VectorXd f = assemble_forces(s.q, mesh.E, mesh.l0, mesh.k) +
               gravity_forces(s.q, mesh.m, scene_.g) - scene_.damping * (M_ * s.v);
  Eigen::SparseMatrix<double> K = stiffness(s.q);
  add_anchor_forces(anchors_, s.q, f);  // outside springs to points (wb/scene.h)
  add_anchor_stiffness(anchors_, K);
  check_step_matrix(s.q, K, steps_taken_ + 1);
  MeshState next = scene_.pinned.size() > 0
                       ? reduced_step(s.q, s.v, M_step_, K, f, P_, scene_.dt)  // (eq. 7.4, 7.5)
                       : linearly_implicit_step(s.q, s.v, M_step_, K, f, scene_.dt);  // (eq. 6.7)
  ++steps_taken_;
  if (next.q.size() != s.q.size() || next.v.size() != s.v.size() || !next.q.allFinite() ||
      !next.v.allFinite())
    throw Diverged("linearly-implicit Euler", steps_taken_, scene_.dt,
                   std::numeric_limits<double>::infinity());
  return next;
}

std::vector<MeshState> Simulation::run(const MeshState& start, int steps, int every) {
  if (steps < 0) throw std::invalid_argument("steps must be >= 0 (got " + std::to_string(steps) + ")");
  if (every < 1) throw std::invalid_argument("every must be >= 1 (got " + std::to_string(every) + ")");
  std::vector<MeshState> frames{start};
  MeshState s = start;
  for (int n = 1; n <= steps; ++n) {
    s = step(s);
    if (n % every == 0) frames.push_back(s);
  }
  return frames;
}

}  // namespace wb
