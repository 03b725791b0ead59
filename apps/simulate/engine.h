// The engines behind `./workbook simulate`: a run records the frames of a scene file.
//   simulate()           the build's engine: the fast one (sim/, wb::sim::Simulator) in the
//                        reference program, the chapters' textbook path in the student's
//                        (engine_fast.cpp, engine_student.cpp: each program links one of them)
//   simulate_textbook()  the chapters' functions through chapter 7's given driver
//                        wb::Simulation (every integrator the scene can name), and chapter 3's
//                        dense backward Euler through wb::integrate
#pragma once

#include "progress.h"
#include "scene_file.h"

#include "wb/scene.h"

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

Run simulate(const SceneFile& scene, Progress& progress);
/// Throws SceneError for the adaptive pairs, which no chapter has.
Run simulate_textbook(const SceneFile& scene, Progress& progress);

/// "build" says which kernels a program runs: "reference" or "student".
extern const char* const kBuild;

}  // namespace wb::simulate
