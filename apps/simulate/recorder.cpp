// The Recorder of a fixed-step run (see engine.h).
#include "engine.h"

#include <cmath>

namespace wb::simulate {

Recorder::Recorder(const SceneFile& scene, Progress& progress)
    : times_(scene.frame_times()), progress_(progress) {
  for (Eigen::Index f = 0; f < times_.size(); ++f)
    frame_steps_.push_back(std::lround(times_[f] / scene.dt));
}

bool Recorder::due(long n) const { return next_ < frame_steps_.size() && frame_steps_[next_] == n; }

void Recorder::record(long n, const Eigen::VectorXd& q, const MeshEnergy& E) {
  for (; due(n); ++next_) run_.frames.push_back({times_[static_cast<Eigen::Index>(next_)], q, E});
  tick(n);
}

Run Recorder::finish(std::string method, long steps) {
  progress_.finish();
  run_.method = std::move(method);
  run_.steps = steps;
  return std::move(run_);
}

}  // namespace wb::simulate
