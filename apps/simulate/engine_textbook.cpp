// The textbook engine: the chapters' functions (the build's: the student's or the reference)
// through their given drivers, chapter 7's wb::Simulation for the linearly-implicit step and
// chapter 3's wb::integrate on wb::mesh_dynamics for the steps of chapters 3 and 4.
#include "engine.h"

#include "euler.h"
#include "runge_kutta.h"
#include "simulate.h"

#include <cmath>
#include <limits>
#include <map>

namespace wb::simulate {

namespace {

Method chapter_method(const std::string& integrator) {
  static const std::map<std::string, Method> methods = {
      {"forward_euler", {"forward Euler", forward_euler_step}},
      {"backward_euler", {"backward Euler", backward_euler_step}},
      {"symplectic_euler", {"symplectic Euler", symplectic_euler_step}},
      {"heun", {"Heun", heun_step}},
      {"rk4", {"RK4", rk4_step}}};
  return methods.at(integrator);
}

// omega_max^2 of the rest state, the largest eigenvalue of W^1/2 (-K) W^1/2 (W = M^-1, 0 at
// the pins), by power iteration on the build's chapter 6 stiffness.
double max_frequency(const Scene& scene) {
  const Mesh& mesh = scene.mesh;
  const Eigen::SparseMatrix<double> K = assemble_stiffness(flatten(mesh.X), mesh.E, mesh.l0, mesh.k);
  Eigen::VectorXd s(3 * mesh.vertices());
  for (Eigen::Index i = 0; i < mesh.vertices(); ++i) s.segment<3>(3 * i).setConstant(1 / std::sqrt(mesh.m[i]));
  for (Eigen::Index p = 0; p < scene.pinned.size(); ++p) s.segment<3>(3 * scene.pinned[p]).setZero();
  Eigen::VectorXd x = s.unaryExpr([](double w) { return w > 0 ? 1.0 : 0.0; });
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] *= 1 + 0.3 * std::sin(1.7 * static_cast<double>(i));
  double lambda = 0;
  for (int it = 0; it < 500 && x.norm() > 0; ++it) {
    x.normalize();
    const Eigen::VectorXd y = -(s.asDiagonal() * (K * (s.asDiagonal() * x)));
    lambda = x.dot(y);
    x = y;
  }
  return std::sqrt(std::max(lambda, 0.0));
}

// The stable step bound of an explicit method on the undamped scene linearised at rest:
// 2 / omega_max (symplectic Euler), 2 sqrt 2 / omega_max (RK4), none (forward Euler, Heun).
double stable_dt_bound(const Scene& scene, const std::string& integrator) {
  const double factor = integrator == "symplectic_euler" ? 2 : integrator == "rk4" ? 2 * std::sqrt(2.0) : 0;
  if (factor == 0) return std::numeric_limits<double>::infinity();
  try {
    return factor / max_frequency(scene);
  } catch (const NotImplemented&) {  // the student's stiffness is not written yet: no bound
    return std::numeric_limits<double>::infinity();
  }
}

Run linearly_implicit(const Scene& scene, Recorder& rec, long steps) {
  Simulation sim(scene);
  MeshState s = rest_state(scene);
  rec.record(0, s.q, mesh_energy(scene, s));
  for (long n = 1; n <= steps; ++n) {
    s = sim.step(s);
    if (rec.due(n)) rec.record(n, s.q, mesh_energy(scene, s));
    else rec.tick(n);
  }
  return rec.finish("linearly-implicit Euler (chapter 7's wb::Simulation)", steps);
}

Run chapter_steps(const Scene& scene, const std::string& integrator, Recorder& rec, long steps) {
  const Method method = chapter_method(integrator);
  if (integrator == "backward_euler" && scene.mesh.vertices() > 1000)
    throw SceneError("integrator", "backward_euler is chapter 3's dense 6n x 6n solve: at most 1000 vertices (this mesh has " +
                                       std::to_string(scene.mesh.vertices()) + "); use linearly_implicit");
  IntegrateOptions options;
  options.observe = [&](long n, double, const State& y) {
    if (rec.due(n)) rec.record(n, y.q, mesh_energy(scene, {y.q, y.v}));
    else rec.tick(n);
  };
  const MeshState start = rest_state(scene);
  try {
    integrate(method, mesh_dynamics(scene), State(start.q, start.v), scene.dt, steps, options);
  } catch (const Diverged& e) {  // the bound, computed only when it is needed
    throw Diverged(method.name, e.step(), scene.dt, stable_dt_bound(scene, integrator));
  }
  return rec.finish(method.name + " (chapter " + (integrator == "heun" || integrator == "rk4" ? "4" : "3") +
                        "'s step through wb::integrate)", steps);
}

}  // namespace

Run simulate_textbook(const SceneFile& file, Progress& progress) {
  if (file.adaptive())
    throw SceneError("integrator", "the adaptive pairs (dopri54, rk87) are the fast engine's (sim/), not "
                                   "a chapter's: run the reference build without --student or --textbook, or "
                                   "choose rk4 with a small dt");
  const Scene scene = file.scene();
  Recorder rec(file, progress);
  return file.integrator == "linearly_implicit" ? linearly_implicit(scene, rec, file.steps())
                                                : chapter_steps(scene, file.integrator, rec, file.steps());
}

}  // namespace wb::simulate
