#include "wb/scene.h"

#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace wb {

void validate_pins(long n, const Eigen::VectorXi& pinned) {
  std::set<int> seen;
  for (Eigen::Index p = 0; p < pinned.size(); ++p) {
    require_index("pinned vertex", pinned[p], n);
    if (!seen.insert(pinned[p]).second)
      throw std::invalid_argument("pinned vertex " + std::to_string(pinned[p]) +
                                  " is listed twice");
  }
  if (static_cast<long>(seen.size()) >= n)
    throw std::invalid_argument("every vertex is pinned (" + std::to_string(n) +
                                " of " + std::to_string(n) +
                                "): leave at least one free, or there is nothing to simulate");
}

void validate_anchors(long n, const std::vector<Anchor>& anchors) {
  for (const Anchor& a : anchors) {
    require_index("anchored vertex", a.vertex, n);
    require_finite("anchor target", Eigen::VectorXd(a.target));
    require_positive("anchor stiffness k", a.k);
  }
}

const char* name(Integrator integrator) {
  switch (integrator) {
    case Integrator::forward_euler: return "forward Euler";
    case Integrator::symplectic_euler: return "symplectic Euler";
    case Integrator::heun: return "Heun";
    case Integrator::rk4: return "RK4";
    case Integrator::linearly_implicit: return "linearly-implicit Euler";
    case Integrator::backward_euler: return "backward Euler";
  }
  return "?";
}

bool is_explicit(Integrator integrator) {
  return integrator != Integrator::linearly_implicit && integrator != Integrator::backward_euler;
}

bool is_whole_step(Integrator integrator) { return integrator != Integrator::linearly_implicit; }

void validate_scene(const Scene& scene) {
  validate_mesh(scene.mesh);
  validate_pins(scene.mesh.vertices(), scene.pinned);
  require_finite("gravity g", Eigen::VectorXd(scene.g));
  require_positive("time step dt", scene.dt);
  require_non_negative("damping alpha", scene.damping);
}

void add_anchor_forces(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                       Eigen::VectorXd& f) {
  for (const Anchor& a : anchors) f.segment<3>(3 * a.vertex) += a.k * (a.target - q.segment<3>(3 * a.vertex));
}

void add_anchor_stiffness(const std::vector<Anchor>& anchors, Eigen::SparseMatrix<double>& K) {
  for (const Anchor& a : anchors)
    for (int c = 0; c < 3; ++c) K.coeffRef(3 * a.vertex + c, 3 * a.vertex + c) -= a.k;
}

Scene::Scene(Mesh mesh_, Eigen::VectorXi pinned_, const Eigen::Vector3d& g_, double dt_,
             double damping_, Hessian hessian_)
    : mesh(std::move(mesh_)), pinned(std::move(pinned_)), g(g_), dt(dt_), damping(damping_),
      hessian(hessian_) {
  validate_scene(*this);
}

Scene::Scene(Mesh mesh_, Eigen::VectorXi pinned_, const Eigen::Vector3d& g_, double dt_,
             Integrator integrator_)
    : Scene(std::move(mesh_), std::move(pinned_), g_, dt_) {
  integrator = integrator_;
}

Scene with_integrator(Scene scene, Integrator integrator) {
  scene.integrator = integrator;
  return scene;
}

Eigen::VectorXi top_corners(int nx, int ny) {
  if (nx < 2 || ny < 2) throw std::invalid_argument("a grid cloth needs at least 2 by 2 vertices");
  Eigen::VectorXi corners(2);
  corners << (ny - 1) * nx, ny * nx - 1;
  return corners;
}

}  // namespace wb
