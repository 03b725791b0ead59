// The fast kernels: sim/'s (wb::sim::fast_kernels) on the demo's scene, the pattern built once,
// CG preconditioned by aggregation multigrid (the fastest of the engine's solvers on this cloth
// in WebAssembly, measured: demo/README.md). The reference build only. See cloth_kernels.h.
#include "cloth_kernels.h"

#include "wb/sim/simulator.h"

namespace demo {

std::unique_ptr<wb::StepKernels> make_fast_kernels(const wb::Scene& scene) {
  wb::sim::Setup setup(scene);
  setup.solver = wb::sim::Solver::cg;
  setup.preconditioner = wb::sim::PreconditionedCG::Preconditioner::multigrid;
  return wb::sim::fast_kernels(setup);
}

}  // namespace demo
