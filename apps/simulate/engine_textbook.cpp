// The textbook engine: the chapters' functions (the build's: the student's or the reference)
// as the kernels of the workbook's step driver (wb::textbook_kernels, chapter 7's), which take
// every integrator of the scene (wb::Integrator), chapter 3's dense backward Euler included;
// and run_driver, the one fixed-step loop of both engines.
#include "engine.h"

#include "simulate.h"

#include <string>

namespace wb::simulate {

Run run_driver(StepDriver& driver, const SceneFile& file, Progress& progress) {
  Recorder rec(file, progress);
  const Scene& scene = driver.scene();
  VectorXd q = flatten(scene.mesh.X), v = VectorXd::Zero(q.size());
  driver.set_start(q, v);
  rec.record(0, q, driver.energy(q, v));
  const long steps = file.steps();
  for (long n = 1; n <= steps; ++n) {
    driver.step(q, v);
    if (rec.due(n)) rec.record(n, q, driver.energy(q, v));
    else rec.tick(n);
  }
  return rec.finish(std::string(name(scene.integrator)) + ", " + driver.kernels_description(), steps);
}

Run simulate_textbook(const SceneFile& file, Progress& progress) {
  if (file.adaptive())
    throw SceneError("integrator", "the adaptive pairs (dopri54, rk87) are the fast engine's (sim/), not "
                                   "a chapter's: run the reference build without --student or --textbook, or "
                                   "choose rk4 with a small dt");
  StepDriver driver(textbook_kernels(file.scene()));
  return run_driver(driver, file, progress);
}

}  // namespace wb::simulate
