// The engines behind `./workbook simulate`: a run records the frames of a scene file. Every
// fixed-step run is one loop, run_driver, over the workbook's step driver (wb/step_driver.h)
// on one of its kernel sets:
//   simulate()           the build's engine: the fast kernels (sim/) in the reference program
//                        (the chapters' for backward Euler, which the fast kernels do not
//                        have, and the fast engine's adaptive pairs), the chapters' textbook
//                        kernels in the student's (engine_fast.cpp, engine_student.cpp: each
//                        program links one of them)
//   simulate_textbook()  the chapters' functions as the driver's kernels
//                        (wb::textbook_kernels: every integrator the scene can name)
#pragma once

#include "progress.h"
#include "scene_file.h"

#include "wb/scene.h"
#include "wb/step_driver.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wb::simulate {

struct Frame {
  double t = 0;
  Eigen::VectorXd q;  ///< 3#V positions
  MeshEnergy E;
};

struct Run {
  std::vector<Frame> frames;  ///< at the scene's frame times
  std::string method;         ///< e.g. "linearly-implicit Euler, LDLT (fast engine)"
  long steps = 0;             ///< time steps taken (the adaptive pairs: accepted steps)
};

/// Collects the frames of a fixed-step run: frame f is taken after step round(t_f / dt).
class Recorder {
 public:
  Recorder(const SceneFile& scene, Progress& progress);
  /// After step n (0: the start state): true when a frame is due at this step.
  bool due(long n) const;
  /// Records the state after step n as every frame due then, and reports the progress.
  void record(long n, const Eigen::VectorXd& q, const MeshEnergy& E);
  /// Reports the progress after step n without recording.
  void tick(long n) { progress_.update(n); }
  Run finish(std::string method, long steps);

 private:
  Eigen::VectorXd times_;
  std::vector<long> frame_steps_;
  std::size_t next_ = 0;
  Progress& progress_;
  Run run_;
};

/// The scene's steps from rest on `driver` (built for file.scene()), the frames recorded with
/// the kernels' energies; the run's method names the integrator and the kernels.
Run run_driver(StepDriver& driver, const SceneFile& file, Progress& progress);

Run simulate(const SceneFile& scene, Progress& progress);
/// Throws SceneError for the adaptive pairs, which no chapter has.
Run simulate_textbook(const SceneFile& scene, Progress& progress);

/// "build" says which kernels a program runs: "reference" or "student".
extern const char* const kBuild;

}  // namespace wb::simulate
