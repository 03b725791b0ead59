// Private to sim/: the implicit step's solver paths, one small class each, behind the driver's
// three stages (wb/step_driver.h: assemble, factorise, solve). A path owns its system (the
// unknowns' slots, A's storage) and its solver; FastKernels picks one per scene (solver_path)
// and only times and forwards the stages. The paths:
//
//   PatternLdlt     A's values refilled through indices found once, LDL^T on an AMD order
//                   whose symbolic analysis was done once (path_ldlt.cpp)
//   GenericLdlt     what course code does (Skips::pattern off): chapter 6's triplets,
//                   chapter 7's P (M - dt^2 K) P^T and a full SimplicialLDLT every step
//   PatternCg       CG on 3x3 blocks, with block-Jacobi, Jacobi or multigrid (path_cg.cpp)
//   GenericCg       the same CG with its block pattern rebuilt every step
//   FactorisedOnce  a linear scene (zero rest lengths: K constant) around either pattern
//                   path: A assembled and factorised once, each step then f and the solve
//   AutomaticChoice Solver::automatic: an LDL^T, a CG and the other CG, chosen by the policy
//                   of solver_trial.h; a CG that fails hands the step to LDL^T (path_choice.cpp)
//
// Adding a solver is one class here and one line in solver_path.
#pragma once

#include "fast_kernels.h"

#include <Eigen/Core>

#include <array>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wb::sim::detail {

/// What every path reads of its scene. The referenced objects are FastKernels' own, which
/// outlive its paths (FastKernels is never copied or moved: the driver holds it by pointer).
struct PathScene {
  const Setup& setup;
  const SpringSet& springs;
  const Eigen::VectorXd& m3;  ///< per coordinate, the mass (3n)
  double mass_factor;         ///< 1 + dt alpha: A's mass term is mass_factor M

  int vertices() const { return static_cast<int>(setup.mesh.vertices()); }
  double dt2() const { return setup.dt * setup.dt; }
};

/// CG refused the step: A is not positive definite (with the exact Hessian, a compressed spring
/// makes it so), or CG did not converge. FastKernels adds the step's number; the automatic
/// choice catches it and takes the step again with LDL^T.
struct CgFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One way to solve the implicit step (eq. 6.6 with chapter 7's reduction):
/// A v+ = M v + dt f at the free coordinates, A = (1 + dt alpha) M - dt^2 K, q+ = q + dt v+.
class SolverPath {
 public:
  virtual ~SolverPath() = default;

  /// Stage 1: f += the springs' and the anchors' forces at q (3n); A's values at q with each
  /// anchor's dt^2 k I on its vertex's diagonal block.
  virtual void assemble(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                        Eigen::VectorXd& f) = 0;
  /// Stage 2: LDL^T's factorisation and its pivots (for the driver's check of A), or CG's
  /// preconditioner (no pivots).
  virtual std::optional<StepMatrixPivots> factorise() = 0;
  /// Stage 3: v+ and q+ in place (3n each; the pinned coordinates are left alone). False: take
  /// the step again, q and v unchanged (the automatic choice changed its solver). Throws
  /// CgFailed. A non-finite f or v gives a non-finite v+, for the driver's divergence rule.
  virtual bool solve(const Eigen::VectorXd& f, Eigen::VectorXd& q, Eigen::VectorXd& v) = 0;

  /// Before the first step of a solver trial: what depends on the first matrix and is kept
  /// (multigrid's aggregates), built from A at q as a scene that names the solver would.
  virtual void prepare(const Eigen::VectorXd& /*q*/) {}

  /// |b - A x| / |b| of the last solve.
  virtual double residual() const = 0;
  /// CG's iterations in the last solve (0 for LDL^T).
  virtual int iterations() const { return 0; }
  virtual Solver solver() const = 0;
  /// "LDLT", "CG, block-Jacobi", "CG, Jacobi", "CG, multigrid": what the steps now use.
  virtual std::string name() const = 0;
  /// The lines of Simulator::stages() that say how A is built and solved.
  virtual void describe(std::ostream& out) const = 0;
  /// True while the automatic choice is still trying its candidates.
  virtual bool choosing() const { return false; }
};

using Preconditioner = PreconditionedCG::Preconditioner;

std::unique_ptr<SolverPath> pattern_ldlt(const PathScene& scene);
std::unique_ptr<SolverPath> generic_ldlt(const PathScene& scene);
std::unique_ptr<SolverPath> pattern_cg(const PathScene& scene, Preconditioner kind);
std::unique_ptr<SolverPath> generic_cg(const PathScene& scene, Preconditioner kind);
/// `path` (a pattern path of a linear scene) assembled and factorised once, at the mesh's X.
std::unique_ptr<SolverPath> factorised_once(std::unique_ptr<SolverPath> path, const PathScene& scene);
/// Candidates in SolverTrial::Candidate's order: LDL^T, CG, CG with the other preconditioner.
std::unique_ptr<SolverPath> automatic_choice(std::array<std::unique_ptr<SolverPath>, 3> candidates);

/// The path the scene's settings name (Setup::solver, preconditioner, skips).
std::unique_ptr<SolverPath> solver_path(const PathScene& scene);

/// The lines describe() shares: how A's pattern is made.
extern const char* const kPatternOnce;
extern const char* const kPatternEveryStep;

}  // namespace wb::sim::detail
