// The student program's engine: the textbook path on the student's own chapters (engine.h).
#include "engine.h"

namespace wb::simulate {

const char* const kBuild = "student";

Run simulate(const SceneFile& scene, Progress& progress) {
  return simulate_textbook(scene, progress);
}

}  // namespace wb::simulate
