// The fast simulator's view of a scene: the solver's name, the spring arrays, the checks of
// a setup, the per-coordinate masses and the energy (see simulator.h).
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

const char* name(Solver solver) {
  switch (solver) {
    case Solver::ldlt: return "LDLT";
    case Solver::cg: return "CG";
    case Solver::automatic: return "automatic";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// SpringSet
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

// ---------------------------------------------------------------------------------------------
// Validation
// ---------------------------------------------------------------------------------------------

namespace {

// The scene's own checks (validate_scene: the mesh, pins, g, dt, damping) and the engine's.
void validate(const Setup& s) {
  validate_scene(s);
  require_positive("CG tolerance", s.cg_tolerance);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Per-coordinate masses and the energy
// ---------------------------------------------------------------------------------------------

CoordinateMasses::CoordinateMasses(const Setup& scene) {
  validate(scene);
  const Eigen::VectorXd& mass = scene.mesh.m;
  const Eigen::Index n = mass.size();
  m.resize(3 * n), w.resize(3 * n), g.resize(3 * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) m[3 * i + c] = mass[i], w[3 * i + c] = 1 / mass[i], g[3 * i + c] = scene.g[c];
  for (Eigen::Index p = 0; p < scene.pinned.size(); ++p)
    w.segment<3>(3 * scene.pinned[p]).setZero(), g.segment<3>(3 * scene.pinned[p]).setZero();
}

MeshEnergy energy(const Scene& scene, const SpringSet& springs, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& v) {
  const Eigen::VectorXd& m = scene.mesh.m;
  MeshEnergy e;
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    e.T += 0.5 * m[i] * v.segment<3>(3 * i).squaredNorm();
    e.V_gravity -= m[i] * scene.g.dot(q.segment<3>(3 * i));
  }
  e.V_springs = spring_energy(springs, q.data());
  return e;
}

}  // namespace wb::sim
