// The reference program's engine: the fast kernels of sim/ behind the step driver, and the
// adaptive pairs of wb::sim::AdaptiveNystrom; chapter 3's dense backward Euler, which the fast
// kernels do not have, on the reference chapters' kernels (engine.h).
#include "engine.h"

#include "wb/sim/adaptive.h"
#include "wb/sim/simulator.h"

#include <map>
#include <string>

namespace wb::simulate {

const char* const kBuild = "reference";

namespace {

// The scene for the fast kernels (or, whatever its integrator, the adaptive pairs).
sim::Setup setup(const SceneFile& file) {
  static const std::map<std::string, sim::Solver> solvers = {
      {"ldlt", sim::Solver::ldlt}, {"cg", sim::Solver::cg}, {"automatic", sim::Solver::automatic}};
  sim::Setup setup(file.scene());
  setup.solver = solvers.at(file.solver);
  setup.preconditioner = sim::PreconditionedCG::Preconditioner::multigrid;
  return setup;
}

// (An indefinite step matrix, the exact Hessian on compressed springs, stops the run with
// wb::IndefiniteStep before the step: the driver checks the kernels' factorisation.)
Run fixed_steps(const SceneFile& file, Progress& progress) {
  StepDriver driver(sim::fast_kernels(setup(file)));
  return run_driver(driver, file, progress);
}

Run adaptive(const SceneFile& file, Progress& progress) {
  const Scene scene = file.scene();
  if (scene.damping != 0)
    throw SceneError("damping", "the adaptive pairs run the Runge-Kutta-Nystrom form, which needs a force "
                                "that ignores v: expected 0 (or no damping field), got " + std::to_string(scene.damping));
  sim::AdaptiveNystrom ode(scene, file.integrator == "rk87" ? sim::prince_dormand_87() : sim::dormand_prince_54(),
                           file.tolerance);
  const sim::SpringSet springs(scene.mesh);
  const Eigen::VectorXd times = file.frame_times();
  Run run;
  for (Eigen::Index f = 0; f < times.size(); ++f) {
    if (f > 0) ode.advance(times[f] - times[f - 1]);
    run.frames.push_back({times[f], ode.q(), sim::energy(scene, springs, ode.q(), ode.v())});
    progress.update(f);
  }
  progress.finish();
  run.method = ode.name() + ", tolerance " + std::to_string(file.tolerance) + " (fast engine, sim/)";
  run.steps = ode.stats().accepted;
  return run;
}

}  // namespace

Run simulate(const SceneFile& file, Progress& progress) {
  if (file.adaptive()) return adaptive(file, progress);
  if (file.fixed_step_integrator() == Integrator::backward_euler) return simulate_textbook(file, progress);
  return fixed_steps(file, progress);
}

}  // namespace wb::simulate
