// The textbook engine: the chapters' functions (the build's: the student's or the reference)
// through chapter 7's given driver wb::Simulation, which takes every integrator of the scene
// (wb::Integrator); chapter 3's dense backward Euler through wb::integrate.
#include "engine.h"

#include "euler.h"
#include "runge_kutta.h"
#include "simulate.h"

#include <string>

namespace wb::simulate {

namespace {

// Every integrator of wb::Integrator through chapter 7's driver (the linearly-implicit step,
// or chapter 3's or 4's step on the scene as a wb::Dynamics).
Run through_driver(const Scene& scene, Recorder& rec, long steps) {
  Simulation sim(scene);
  MeshState s = rest_state(scene);
  rec.record(0, s.q, mesh_energy(scene, s));
  for (long n = 1; n <= steps; ++n) {
    s = sim.step(s);
    if (rec.due(n)) rec.record(n, s.q, mesh_energy(scene, s));
    else rec.tick(n);
  }
  const Integrator I = scene.integrator;
  const std::string chapter = I == Integrator::linearly_implicit ? "" :
                              I == Integrator::heun || I == Integrator::rk4 ? "chapter 4's step through " : "chapter 3's step through ";
  return rec.finish(std::string(name(I)) + " (" + chapter + "chapter 7's wb::Simulation)", steps);
}

// Chapter 3's backward Euler, a dense 6n x 6n solve: through wb::integrate on the scene as a
// wb::Dynamics (the mesh's implicit step is the linearly-implicit one).
Run backward_euler(const Scene& scene, Recorder& rec, long steps) {
  if (scene.mesh.vertices() > 1000)
    throw SceneError("integrator", "backward_euler is chapter 3's dense 6n x 6n solve: at most 1000 vertices (this mesh has " +
                                       std::to_string(scene.mesh.vertices()) + "); use linearly_implicit");
  IntegrateOptions options;
  options.observe = [&](long n, double, const State& y) {
    if (rec.due(n)) rec.record(n, y.q, mesh_energy(scene, {y.q, y.v}));
    else rec.tick(n);
  };
  const MeshState start = rest_state(scene);
  integrate({"backward Euler", backward_euler_step}, mesh_dynamics(scene), State(start.q, start.v), scene.dt, steps, options);
  return rec.finish("backward Euler (chapter 3's step through wb::integrate)", steps);
}

}  // namespace

Run simulate_textbook(const SceneFile& file, Progress& progress) {
  if (file.adaptive())
    throw SceneError("integrator", "the adaptive pairs (dopri54, rk87) are the fast engine's (sim/), not "
                                   "a chapter's: run the reference build without --student or --textbook, or "
                                   "choose rk4 with a small dt");
  const Scene scene = file.scene();
  Recorder rec(file, progress);
  return file.integrator == "backward_euler" ? backward_euler(scene, rec, file.steps())
                                             : through_driver(scene, rec, file.steps());
}

}  // namespace wb::simulate
