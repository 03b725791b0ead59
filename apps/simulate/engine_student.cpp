// The student program's engine: the textbook path on the student's own chapters (engine.h).
#include "engine.h"

namespace wb::simulate {

const char* const kBuild = "student";

Run simulate(const SceneFile& scene, Progress& progress) {
  if (scene.adaptive())
    throw SceneError("integrator", "the adaptive pairs (dopri54, rk87) are the fast engine's (sim/), not "
                                   "a chapter's: run without --student, or choose rk4 with a small dt");
  return simulate_textbook(scene, progress);
}

}  // namespace wb::simulate
