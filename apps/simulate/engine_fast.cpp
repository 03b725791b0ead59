// The reference program's engine: the fast simulator of sim/ (wb::sim::Simulator, and the
// adaptive pairs of wb::sim::AdaptiveNystrom); chapter 3's dense backward Euler, which the fast
// engine does not have, on the reference chapters (engine.h).
#include "engine.h"

#include "wb/sim/adaptive.h"
#include "wb/sim/simulator.h"

#include <map>

namespace wb::simulate {

const char* const kBuild = "reference";

namespace {

Energies energies(const sim::Energy& e) { return {e.T, e.V_springs, e.V_gravity}; }

sim::Integrator fixed_step_integrator(const std::string& integrator) {
  static const std::map<std::string, sim::Integrator> integrators = {
      {"forward_euler", sim::Integrator::forward_euler}, {"symplectic_euler", sim::Integrator::symplectic_euler},
      {"heun", sim::Integrator::heun}, {"rk4", sim::Integrator::rk4},
      {"linearly_implicit", sim::Integrator::linearly_implicit}};
  return integrators.at(integrator);
}

// The scene for the Simulator (or, whatever its integrator, the adaptive pairs).
sim::SceneDesc scene_desc(const SceneFile& file, sim::Integrator integrator) {
  static const std::map<std::string, sim::Solver> solvers = {
      {"ldlt", sim::Solver::ldlt}, {"cg", sim::Solver::cg}, {"automatic", sim::Solver::automatic}};
  sim::SceneDesc desc(file.scene(), integrator);
  desc.solver = solvers.at(file.solver);
  desc.preconditioner = sim::PreconditionedCG::Preconditioner::multigrid;
  return desc;
}

Run fixed_steps(const SceneFile& file, Recorder& rec) {
  sim::Simulator sim(scene_desc(file, fixed_step_integrator(file.integrator)));
  rec.record(0, sim.q(), energies(sim.energy()));
  const long steps = file.steps();
  for (long n = 1; n <= steps; ++n) {
    sim.step();
    if (rec.due(n)) rec.record(n, sim.q(), energies(sim.energy()));
    else rec.tick(n);
  }
  std::string method = sim::name(sim.scene().integrator);
  if (!sim::is_explicit(sim.scene().integrator)) method += ", " + sim.solver_description();
  return rec.finish(method + " (fast engine, sim/)", steps);
}

Run adaptive(const SceneFile& file, Progress& progress) {
  const sim::SceneDesc desc = scene_desc(file, sim::Integrator::rk4);
  if (desc.damping != 0)
    throw SceneError("damping", "the adaptive pairs run the Runge-Kutta-Nystrom form, which needs a force "
                                "that ignores v: expected 0 (or no damping field), got " + std::to_string(desc.damping));
  sim::AdaptiveNystrom ode(desc, file.integrator == "rk87" ? sim::prince_dormand_87() : sim::dormand_prince_54(),
                           file.tolerance);
  ode.set_state(flatten(desc.X), Eigen::VectorXd::Zero(3 * desc.m.size()));
  const Eigen::VectorXd times = file.frame_times();
  Run run;
  for (Eigen::Index f = 0; f < times.size(); ++f) {
    if (f > 0) ode.advance(times[f] - times[f - 1]);
    run.frames.push_back({times[f], ode.q(), energies(sim::energy(desc, ode.q(), ode.v()))});
    progress.update(f);
  }
  progress.finish();
  run.method = ode.name() + ", tolerance " + std::to_string(file.tolerance) + " (fast engine, sim/)";
  run.steps = ode.stats().accepted;
  return run;
}

}  // namespace

Run simulate(const SceneFile& file, Progress& progress) {
  if (file.integrator == "backward_euler") return simulate_textbook(file, progress);
  if (file.adaptive()) return adaptive(file, progress);
  Recorder rec(file, progress);
  return fixed_steps(file, rec);
}

}  // namespace wb::simulate
