// The scene of the fast simulator: names, the spring arrays, the scene description, its
// validation, the per-coordinate masses and the energy (see simulator.h).
#include "wb/sim/simulator.h"

#include "wb/core.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace wb::sim {

// ---------------------------------------------------------------------------------------------
// Names
// ---------------------------------------------------------------------------------------------

const char* name(Integrator integrator) {
  switch (integrator) {
    case Integrator::forward_euler: return "forward Euler";
    case Integrator::symplectic_euler: return "symplectic Euler";
    case Integrator::heun: return "Heun";
    case Integrator::rk4: return "RK4";
    case Integrator::linearly_implicit: return "linearly-implicit Euler";
  }
  return "?";
}

bool is_explicit(Integrator integrator) { return integrator != Integrator::linearly_implicit; }

const char* name(Solver solver) {
  switch (solver) {
    case Solver::ldlt: return "LDLT";
    case Solver::cg: return "CG";
    case Solver::automatic: return "automatic";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// SpringSet and SceneDesc
// ---------------------------------------------------------------------------------------------

SpringSet::SpringSet(const Mesh& mesh) {
  const auto n = static_cast<std::size_t>(mesh.springs());
  a.resize(n), b.resize(n), l0.resize(n), k.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto e = static_cast<Eigen::Index>(j);
    a[j] = mesh.E(e, 0), b[j] = mesh.E(e, 1), l0[j] = mesh.l0[e], k[j] = mesh.k[e];
  }
}

bool SpringSet::linear() const {
  return !l0.empty() && std::all_of(l0.begin(), l0.end(), [](double x) { return x == 0; });
}

SceneDesc::SceneDesc(const Mesh& mesh, const Eigen::VectorXi& pinned_, const Eigen::Vector3d& g_,
                     double dt_, Integrator integrator_)
    : springs(mesh), m(mesh.m), X(mesh.X), pinned(pinned_), g(g_), dt(dt_),
      integrator(integrator_) {}

SceneDesc::SceneDesc(const Scene& scene, Integrator integrator_)
    : SceneDesc(scene.mesh, scene.pinned, scene.g, scene.dt, integrator_) {
  damping = scene.damping;
  hessian = scene.hessian;
}

// ---------------------------------------------------------------------------------------------
// Validation
// ---------------------------------------------------------------------------------------------

namespace {

void validate(const SceneDesc& s) {
  const long n = static_cast<long>(s.m.size());
  if (s.X.rows() != n || s.X.cols() != 3)
    throw std::invalid_argument("scene: X must be #V x 3 with #V = m.size() (got " +
                                std::to_string(s.X.rows()) + " x " + std::to_string(s.X.cols()) +
                                " for " + std::to_string(n) + " masses)");
  require_finite("scene positions X", Eigen::Map<const Eigen::VectorXd>(s.X.data(), s.X.size()));
  for (long i = 0; i < n; ++i) require_positive("every vertex mass m[i]", s.m[i]);
  const SpringSet& sp = s.springs;
  if (sp.size() == 0) throw std::invalid_argument("scene: there are no springs");
  if (sp.b.size() != sp.a.size() || sp.l0.size() != sp.a.size() || sp.k.size() != sp.a.size())
    throw std::invalid_argument("scene: springs a, b, l0 and k must have the same length");
  for (int j = 0; j < sp.size(); ++j) {
    require_index("spring end a", sp.a[static_cast<std::size_t>(j)], n);
    require_index("spring end b", sp.b[static_cast<std::size_t>(j)], n);
    if (sp.a[static_cast<std::size_t>(j)] == sp.b[static_cast<std::size_t>(j)])
      throw std::invalid_argument("scene: spring " + std::to_string(j) + " joins a vertex to itself");
    require_non_negative("spring rest length l0", sp.l0[static_cast<std::size_t>(j)]);
    require_positive("spring stiffness k", sp.k[static_cast<std::size_t>(j)]);
  }
  // Two springs on one pair would share one entry of the LDL^T pattern (CG's blocks would not).
  std::vector<std::pair<int, int>> pairs;
  for (int j = 0; j < sp.size(); ++j)
    pairs.emplace_back(std::minmax(sp.a[static_cast<std::size_t>(j)], sp.b[static_cast<std::size_t>(j)]));
  std::sort(pairs.begin(), pairs.end());
  const auto twice = std::adjacent_find(pairs.begin(), pairs.end());
  if (twice != pairs.end())
    throw std::invalid_argument("scene: the spring between vertices " + std::to_string(twice->first) +
                                " and " + std::to_string(twice->second) + " is listed twice");
  validate_pins(n, s.pinned);
  require_finite("gravity g", Eigen::VectorXd(s.g));
  require_positive("time step dt", s.dt);
  require_non_negative("damping alpha", s.damping);
  require_positive("CG tolerance", s.cg_tolerance);
  require_positive("energy growth bound", s.energy_growth);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Per-coordinate masses and the energy
// ---------------------------------------------------------------------------------------------

CoordinateMasses::CoordinateMasses(const SceneDesc& scene) {
  validate(scene);
  const Eigen::Index n = scene.m.size();
  m.resize(3 * n), w.resize(3 * n), g.resize(3 * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) m[3 * i + c] = scene.m[i], w[3 * i + c] = 1 / scene.m[i], g[3 * i + c] = scene.g[c];
  for (Eigen::Index p = 0; p < scene.pinned.size(); ++p)
    w.segment<3>(3 * scene.pinned[p]).setZero(), g.segment<3>(3 * scene.pinned[p]).setZero();
}

Energy energy(const SceneDesc& scene, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  Energy e;
  for (Eigen::Index i = 0; i < scene.m.size(); ++i) {
    e.T += 0.5 * scene.m[i] * v.segment<3>(3 * i).squaredNorm();
    e.V_gravity -= scene.m[i] * scene.g.dot(q.segment<3>(3 * i));
  }
  e.V_springs = spring_energy(scene.springs, q.data());
  return e;
}

}  // namespace wb::sim
