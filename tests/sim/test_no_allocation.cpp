// "No allocation inside the step loop": malloc, calloc and realloc are counted (this program
// interposes them over glibc's, which every operator new and Eigen allocation goes through)
// while a Simulator takes steps. Its own executable, so that nothing else is affected.
#include "wb/sim/adaptive.h"
#include "wb/sim/simulator.h"

#include <gtest/gtest.h>

#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
long allocations = 0;
bool counting = false;
}  // namespace

extern "C" void* malloc(std::size_t n) {
  if (counting) ++allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  if (counting) ++allocations;
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t n) {
  if (counting) ++allocations;
  return __libc_realloc(p, n);
}

namespace {

namespace sim = wb::sim;

long allocations_in(sim::Simulator& s, int steps) {
  s.run(2);  // warm-up: the first steps may size what is lazily sized
  allocations = 0;
  counting = true;
  s.run(steps);
  counting = false;
  return allocations;
}

sim::Setup cloth(wb::Integrator I, bool pins, double dt) {
  const int N = 16;  // 762 unknowns: Eigen's factorisation keeps its scratch on the stack
  return sim::Setup(wb::grid_cloth(N, N, 1.0, 1.0, {500.0, 50.0, 0.0}, 0.5),
                        pins ? wb::top_corners(N, N) : Eigen::VectorXi(0), Eigen::Vector3d(0, 0, -9.81), dt, I);
}

TEST(NoAllocation, ExplicitIntegrators) {
  for (wb::Integrator I : {wb::Integrator::forward_euler, wb::Integrator::symplectic_euler,
                            wb::Integrator::heun, wb::Integrator::rk4})
    for (double damping : {0.0, 0.5}) {
      sim::Setup d = cloth(I, true, 1e-4);
      d.damping = damping;
      sim::Simulator s(d);
      EXPECT_EQ(allocations_in(s, 20), 0) << sim::name(I) << ", damping " << damping;
    }
}

TEST(NoAllocation, ImplicitStepWithLdltAndCg) {
  using P = sim::PreconditionedCG::Preconditioner;
  for (sim::Solver solver : {sim::Solver::ldlt, sim::Solver::cg})
    for (P pre : {P::block_jacobi, P::multigrid})
      for (bool pins : {true, false}) {
        sim::Setup d = cloth(wb::Integrator::linearly_implicit, pins, 1.0 / 60);
        d.solver = solver;
        d.preconditioner = pre;
        d.hessian = sim::Hessian::projected;
        sim::Simulator s(d);  // the multigrid hierarchy is built at the first step (warm-up)
        EXPECT_EQ(allocations_in(s, 10), 0)
            << sim::name(solver) << ", preconditioner " << static_cast<int>(pre) << (pins ? ", pinned" : ", free");
      }
}

TEST(NoAllocation, LinearSceneAndEnergySafeguard) {
  sim::Setup linear = cloth(wb::Integrator::linearly_implicit, true, 1.0 / 60);
  linear.mesh.l0.setZero();
  sim::Simulator a(linear);
  EXPECT_EQ(allocations_in(a, 10), 0) << "linear scene, factorised once";
  sim::Setup stiff = cloth(wb::Integrator::linearly_implicit, true, 1.0 / 30);
  stiff.mesh.k.setConstant(1e6);
  stiff.hessian = sim::Hessian::projected;
  stiff.max_newton_iterations = 10;
  sim::Simulator b(stiff);
  EXPECT_EQ(allocations_in(b, 10), 0) << "energy safeguard";
  EXPECT_GT(b.times().newton, 0) << "the safeguard should have iterated on this stiff cloth";
}

TEST(NoAllocation, TheCounterCountsThePatternRebuiltEveryStep) {
  sim::Setup d = cloth(wb::Integrator::linearly_implicit, true, 1.0 / 60);
  d.skips.pattern = false;
  sim::Simulator s(d);
  EXPECT_GT(allocations_in(s, 3), 0) << "the generic path builds triplets: the counter must see them";
}

TEST(NoAllocation, AdaptivePairs) {
  for (const sim::EmbeddedPair& pair : {sim::dormand_prince_54(), sim::prince_dormand_87()}) {
    sim::Setup d = cloth(wb::Integrator::rk4, true, 1e-3);
    sim::AdaptiveNystrom a(d, pair, 1e-6);
    const Eigen::VectorXd q0 = a.q(), v0 = a.v();
    a.advance(0.01);  // warm-up
    allocations = 0;
    counting = true;
    a.advance(0.02);                   // the controller's steps
    a.set_state(q0, v0), a.advance(0.01);  // and a fresh start (the first step's estimate)
    counting = false;
    EXPECT_EQ(allocations, 0) << pair.name;
    EXPECT_GT(a.stats().accepted, 1) << pair.name;
  }
}

}  // namespace
