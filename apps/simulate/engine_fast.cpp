// The reference program's engine: the fast simulator of sim/ (wb::sim::Simulator, and the
// adaptive pairs of wb::sim::AdaptiveNystrom); chapter 3's dense backward Euler, which the fast
// engine does not have, on the reference chapters (engine.h).
#include "engine.h"

#include "wb/sim/adaptive.h"
#include "wb/sim/simulator.h"

#include <cmath>
#include <map>
#include <string>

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

// The fast engine's LDL^T factors an indefinite M - dt^2 K (the exact Hessian of compressed
// springs) without a word, and the steps then pump energy in without bound (a stiff cloth: from
// 0 to 1e7 J in 4 s). The step's linearisation may gain a little on stiff springs even when the
// system is positive definite (a rotating spring is stretched), so the alarm is a gain past the
// start of more than 10 (1 + m |g| L), m the total mass, L the rest shape's diagonal: the energy
// of lifting the whole mesh ten times its size.
class EnergyGain : public Diverged {
 public:
  EnergyGain(long step, double E0, double E)
      : Diverged("linearly-implicit Euler gained energy: the total rose from " + std::to_string(E0) + " J to " +
                     std::to_string(E) + " J by step " + std::to_string(step) + ", far more than the linearised step gains while " +
                     "M - dt^2 K is positive definite; with the exact spring Hessian, compressed springs make it " +
                     "indefinite (this engine's LDL^T does not check)",
                 step) {}
};

double energy_alarm(const sim::SceneDesc& scene) {
  const double L = (scene.X.colwise().maxCoeff() - scene.X.colwise().minCoeff()).norm();
  return 10 * (1 + scene.m.sum() * scene.g.norm() * L);
}

Run fixed_steps(const SceneFile& file, Recorder& rec) {
  sim::Simulator sim(scene_desc(file, fixed_step_integrator(file.integrator)));
  const Energies E0 = energies(sim.energy());
  const double alarm = sim::is_explicit(sim.scene().integrator) ? INFINITY : energy_alarm(sim.scene());
  rec.record(0, sim.q(), E0);
  const long steps = file.steps();
  for (long n = 1; n <= steps; ++n) {
    sim.step();
    if (!rec.due(n)) {
      rec.tick(n);
      continue;
    }
    const Energies E = energies(sim.energy());
    if (E.total() > E0.total() + alarm) throw EnergyGain(n, E0.total(), E.total());
    rec.record(n, sim.q(), E);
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
