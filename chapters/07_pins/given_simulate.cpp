// Given driver (not an exercise): see simulate.h.
#include "simulate.h"

#include "euler.h"
#include "runge_kutta.h"
#include "springs_3d.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace wb {

VectorXd gravity_forces(const VectorXd& q, const VectorXd& m, const Vector3d& g) {
  VectorXd f(q.size());
  for (Eigen::Index i = 0; i < m.size(); ++i)
    f.segment<3>(3 * i) = -gravity_gradient(q.segment<3>(3 * i), m[i], g);
  return f;
}

VectorXd scene_forces(const Scene& scene, const VectorXd& q) {
  const Mesh& mesh = scene.mesh;
  return assemble_forces(q, mesh.E, mesh.l0, mesh.k) + gravity_forces(q, mesh.m, scene.g);
}

Eigen::SparseMatrix<double> scene_stiffness(const Scene& scene, const VectorXd& q) {
  const Mesh& mesh = scene.mesh;
  return scene.hessian == Hessian::projected ? assemble_projected_stiffness(q, mesh.E, mesh.l0, mesh.k)
                                             : assemble_stiffness(q, mesh.E, mesh.l0, mesh.k);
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
    out = scene_forces(scene, q);
    if (scene.damping != 0) out -= scene.damping * m3.cwiseProduct(v);
    add_anchor_forces(anchors, q, out);
    out.array() *= mask.array();
  };
  const auto K = [scene, anchors, mask](const VectorXd& q, MatrixXd& out) {
    Eigen::SparseMatrix<double> Ks = scene_stiffness(scene, q);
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
// The chapters' functions as the driver's kernels
// ---------------------------------------------------------------------------------------------

namespace {

// The whole-step integrators of chapters 3 and 4, as the scene names them (a workspace of 4
// slopes each, as wb::integrate gives: a step may use any of them).
Method chapter_method(Integrator integrator) {
  switch (integrator) {
    case Integrator::forward_euler: return {"forward Euler", forward_euler_step};
    case Integrator::symplectic_euler: return {"symplectic Euler", symplectic_euler_step};
    case Integrator::heun: return {"Heun", heun_step};
    case Integrator::rk4: return {"RK4", rk4_step};
    case Integrator::backward_euler: return {"backward Euler", backward_euler_step};
    case Integrator::linearly_implicit: break;
  }
  throw std::invalid_argument(std::string(name(integrator)) + " is not a whole-step integrator");
}

bool same_anchors(const std::vector<Anchor>& a, const std::vector<Anchor>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Anchor& x, const Anchor& y) {
    return x.vertex == y.vertex && x.target == y.target && x.k == y.k;
  });
}

bool any_spring_compressed(const Mesh& mesh, const VectorXd& q) {
  for (Eigen::Index j = 0; j < mesh.springs(); ++j)
    if (spring_length(q.segment<3>(3 * mesh.E(j, 0)), q.segment<3>(3 * mesh.E(j, 1))) < mesh.l0[j])
      return true;
  return false;
}

// M, (1 + dt alpha) M and P once; f and K each step; the check's LDL^T with its pattern
// analysed once. A whole-step integrator (explicit, or backward Euler): the scene as equations
// of motion, made again when the anchors change.
class TextbookKernels final : public StepKernels {
 public:
  explicit TextbookKernels(const Scene& scene) : scene_(scene) {
    validate_scene(scene_);
    if (is_whole_step(scene_.integrator)) {  // chapter 3's or 4's step: no M, no P
      method_ = chapter_method(scene_.integrator);
      dynamics_ = std::make_unique<Dynamics>(mesh_dynamics(scene_));
      workspace_ = std::make_unique<Workspace>(3 * scene_.mesh.vertices(), method_.stages);
      return;
    }
    M_ = mass_matrix(scene_.mesh.m);
    // f_d = -alpha M v taken implicitly: ((1 + dt alpha) M - dt^2 K) v+ = M v + dt f is the
    // exercise's step (eq. 6.7) with M_step = (1 + dt alpha) M and f + f_d for f.
    M_step_ = (1 + scene_.dt * scene_.damping) * M_;
    if (scene_.pinned.size() > 0)
      P_ = selection_matrix(static_cast<int>(scene_.mesh.vertices()), scene_.pinned);
  }

  const Scene& scene() const override { return scene_; }

  void whole_step(const std::vector<Anchor>& anchors, VectorXd& q, VectorXd& v) override {
    if (!same_anchors(anchors, anchors_))
      anchors_ = anchors, dynamics_ = std::make_unique<Dynamics>(mesh_dynamics(scene_, anchors_));
    State y(q, v);
    method_.step(*dynamics_, scene_.dt, y, *workspace_);
    q = std::move(y.q), v = std::move(y.v);
  }

  // f: the springs (eq. 6.4), gravity, the damping and the anchors; K (eq. 6.5) with the anchors.
  void assemble(long, const std::vector<Anchor>& anchors, const VectorXd& q,
                const VectorXd& v) override {
    f_ = scene_forces(scene_, q) - scene_.damping * (M_ * v);
    K_ = scene_stiffness(scene_, q);
    add_anchor_forces(anchors, q, f_);  // outside springs to points (wb/scene.h)
    add_anchor_stiffness(anchors, K_);
    compressed_ = scene_.hessian == Hessian::exact && any_spring_compressed(scene_.mesh, q);
  }

  // With every spring stretched (l >= l0), and always with the projected Hessian, -K is
  // positive semi-definite and there is nothing to check; else the step's matrix is factorised
  // once more (the exercise solves what it is given) for the signs of D.
  std::optional<StepMatrixPivots> factorise() override {
    if (!compressed_) return std::nullopt;
    const double dt = scene_.dt;
    const Eigen::SparseMatrix<double> A =
        P_.size() > 0 ? Eigen::SparseMatrix<double>(P_ * (M_step_ - dt * dt * K_) * P_.transpose())
                      : Eigen::SparseMatrix<double>(M_step_ - dt * dt * K_);
    if (A.nonZeros() != analysed_nonzeros_) ldlt_.analyzePattern(A), analysed_nonzeros_ = A.nonZeros();
    ldlt_.factorize(A);
    return step_matrix_pivots(ldlt_);
  }

  bool solve(VectorXd& q, VectorXd& v) override {
    MeshState next = P_.size() > 0 ? reduced_step(q, v, M_step_, K_, f_, P_, scene_.dt)  // (eq. 7.4, 7.5)
                                   : linearly_implicit_step(q, v, M_step_, K_, f_, scene_.dt);  // (eq. 6.7)
    q = std::move(next.q), v = std::move(next.v);
    return true;
  }

  MeshEnergy energy(const VectorXd& q, const VectorXd& v) const override {
    return mesh_energy(scene_, {q, v});
  }
  std::string description() const override { return "the chapters' functions (wb::Simulation)"; }

  // omega_max^2 at q: the largest eigenvalue of W^1/2 (-K) W^1/2 (W = M^-1, 0 at the pins) by
  // power iteration on chapter 6's K. 0 (no bound) while the student's stiffness is to write.
  double max_frequency(const VectorXd& q) const override {
    const Mesh& mesh = scene_.mesh;
    Eigen::SparseMatrix<double> K;
    try {
      K = scene_stiffness(scene_, q);
    } catch (const NotImplemented&) {
      return 0;
    }
    VectorXd w(3 * mesh.vertices());
    for (Eigen::Index i = 0; i < mesh.vertices(); ++i) w.segment<3>(3 * i).setConstant(1 / std::sqrt(mesh.m[i]));
    for (Eigen::Index p = 0; p < scene_.pinned.size(); ++p) w.segment<3>(3 * scene_.pinned[p]).setZero();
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

 private:
  Scene scene_;
  Eigen::SparseMatrix<double> M_, M_step_, P_;  ///< M, (1 + dt alpha) M, P (empty: nothing pinned)
  VectorXd f_;
  Eigen::SparseMatrix<double> K_;
  bool compressed_ = false;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  Eigen::Index analysed_nonzeros_ = -1;
  // an explicit integrator's: the scene as equations of motion (with these anchors), the method
  std::vector<Anchor> anchors_;
  std::unique_ptr<Dynamics> dynamics_;
  Method method_;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace

std::unique_ptr<StepKernels> textbook_kernels(const Scene& scene) {
  return std::make_unique<TextbookKernels>(scene);
}

// ---------------------------------------------------------------------------------------------
// Simulation: the driver on the chapters' kernels
// ---------------------------------------------------------------------------------------------

Simulation::Simulation(const Scene& scene) : StepDriver(textbook_kernels(scene)) {}

MeshState Simulation::step(const MeshState& s) {
  MeshState next = s;
  StepDriver::step(next.q, next.v);
  return next;
}

VectorXd Simulation::free_force(const VectorXd& q) const {
  const Scene& s = scene();
  const VectorXd f = scene_forces(s, q);
  if (s.pinned.size() == 0) return f;
  return selection_matrix(static_cast<int>(s.mesh.vertices()), s.pinned) * f;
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
