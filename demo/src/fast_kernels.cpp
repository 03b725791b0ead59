// The fast kernels: the engine of sim/ (wb::sim::Simulator) on the demo's scene, its pattern
// built once, CG preconditioned by aggregation multigrid (the fastest of the engine's solvers
// on this cloth in WebAssembly, measured: demo/README.md). See cloth_kernels.h.
#include "cloth_kernels.h"

#include "wb/sim/simulator.h"

namespace demo {
namespace {

namespace sim = wb::sim;

sim::Setup engine_scene(const wb::Scene& scene) {
  sim::Setup d(scene);
  d.solver = sim::Solver::cg;
  d.preconditioner = sim::PreconditionedCG::Preconditioner::multigrid;
  return d;
}

class FastKernels final : public ClothKernels {
 public:
  explicit FastKernels(const wb::Scene& scene) : simulator_(engine_scene(scene)) {}

  void step() override { simulator_.step(); }
  const Eigen::VectorXd& q() const override { return simulator_.q(); }
  const Eigen::VectorXd& v() const override { return simulator_.v(); }
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) override { simulator_.set_state(q, v); }
  void set_anchors(const std::vector<wb::Anchor>& anchors) override { simulator_.set_anchors(anchors); }
  double energy() const override { return simulator_.energy().total(); }
  const wb::Scene& scene() const override { return simulator_.scene(); }
  std::string description() const override {
    return "fast engine (sim/, " + simulator_.solver_description() + ")";  // describe(), and the solver
  }

 private:
  sim::Simulator simulator_;
};

}  // namespace

std::unique_ptr<ClothKernels> make_fast_kernels(const wb::Scene& scene) {
  return std::make_unique<FastKernels>(scene);
}

}  // namespace demo
