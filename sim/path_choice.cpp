// The paths made of other paths (solver_paths.h): a linear scene's matrix factorised once,
// Solver::automatic's choice, and solver_path, which puts a scene's path together.
#include "implicit_systems.h"
#include "solver_paths.h"
#include "solver_trial.h"

#include <ostream>
#include <utility>

namespace wb::sim::detail {
namespace {

// Zero rest lengths make every spring's H = k I, so K and A are constant: A is assembled and
// factorised once, and a step computes f and solves. An anchored step changes A: it is
// assembled and factorised as any scene's, and so is the first step after the last anchored
// one (which brings back the scene's own A, whose pivots were kept).
class FactorisedOnce final : public SolverPath {
 public:
  FactorisedOnce(std::unique_ptr<SolverPath> path, const PathScene& scene)
      : path_(std::move(path)), s_(scene) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * s_.vertices());  // (the forces are not kept)
    path_->assemble({}, flatten(s_.setup.mesh.X), f);
    pivots_ = path_->factorise();  // checked by the driver before the first step
  }

  void assemble(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                Eigen::VectorXd& f) override {
    reuse_ = anchors.empty() && !stale_;
    stale_ = !anchors.empty();
    if (reuse_) add_linear_spring_forces(s_.springs, q.data(), f.data());
    else path_->assemble(anchors, q, f);
  }
  std::optional<StepMatrixPivots> factorise() override { return reuse_ ? pivots_ : path_->factorise(); }
  bool solve(const Eigen::VectorXd& f, Eigen::VectorXd& q, Eigen::VectorXd& v) override {
    return path_->solve(f, q, v);
  }

  double residual() const override { return path_->residual(); }
  int iterations() const override { return path_->iterations(); }
  Solver solver() const override { return path_->solver(); }
  std::string name() const override { return path_->name(); }
  void describe(std::ostream& out) const override {
    path_->describe(out);
    out << "constant matrix: factorised once\n";
  }

 private:
  std::unique_ptr<SolverPath> path_;
  PathScene s_;
  std::optional<StepMatrixPivots> pivots_;  // of the scene's own A
  bool reuse_ = false;  // this step solves with the A factorised at construction
  bool stale_ = false;  // the last step's anchors changed A
};

// Solver::automatic: the candidates tried and one kept by SolverTrial (which times them); a
// CG candidate that fails hands the step, and the rest of the run, to LDL^T.
class AutomaticChoice final : public SolverPath {
 public:
  explicit AutomaticChoice(std::array<std::unique_ptr<SolverPath>, 3> candidates)
      : candidates_(std::move(candidates)), trial_(true) {}

  void assemble(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                Eigen::VectorXd& f) override {
    if (trial_.running()) {
      if (trial_.at_first_step())
        for (auto& candidate : candidates_) candidate->prepare(q);
      trial_.start_step();
    }
    current().assemble(anchors, q, f);
  }
  std::optional<StepMatrixPivots> factorise() override { return current().factorise(); }
  bool solve(const Eigen::VectorXd& f, Eigen::VectorXd& q, Eigen::VectorXd& v) override {
    try {
      if (!current().solve(f, q, v)) return false;
    } catch (const CgFailed&) {
      if (current().solver() == Solver::ldlt) throw;
      trial_.cg_failed();
      return false;
    }
    if (trial_.running()) trial_.finish_step();
    return true;
  }

  double residual() const override { return current().residual(); }
  int iterations() const override { return current().iterations(); }
  Solver solver() const override { return current().solver(); }
  std::string name() const override { return current().name(); }
  // The CG candidate's lines say how A is built (once or every step, factorised once or not)
  // and CG's reduction; LDL^T's would repeat the first.
  void describe(std::ostream& out) const override { candidates_[1]->describe(out); }
  bool choosing() const override { return trial_.running(); }

 private:
  std::array<std::unique_ptr<SolverPath>, 3> candidates_;
  SolverTrial trial_;

  SolverPath& current() const { return *candidates_[static_cast<std::size_t>(trial_.candidate())]; }
};

Preconditioner other_than(Preconditioner kind) {
  return kind == Preconditioner::multigrid ? Preconditioner::block_jacobi : Preconditioner::multigrid;
}

}  // namespace

std::unique_ptr<SolverPath> factorised_once(std::unique_ptr<SolverPath> path, const PathScene& scene) {
  return std::make_unique<FactorisedOnce>(std::move(path), scene);
}

std::unique_ptr<SolverPath> automatic_choice(std::array<std::unique_ptr<SolverPath>, 3> candidates) {
  return std::make_unique<AutomaticChoice>(std::move(candidates));
}

std::unique_ptr<SolverPath> solver_path(const PathScene& scene) {
  const Setup& setup = scene.setup;
  const Skips& skip = setup.skips;
  const auto one = [&](Solver solver, Preconditioner kind) {
    std::unique_ptr<SolverPath> path =
        solver == Solver::ldlt ? (skip.pattern ? pattern_ldlt(scene) : generic_ldlt(scene))
                               : (skip.pattern ? pattern_cg(scene, kind) : generic_cg(scene, kind));
    if (skip.pattern && skip.constant_matrix && scene.springs.linear())
      path = factorised_once(std::move(path), scene);
    return path;
  };
  if (setup.solver != Solver::automatic) return one(setup.solver, setup.preconditioner);
  return automatic_choice({one(Solver::ldlt, setup.preconditioner), one(Solver::cg, setup.preconditioner),
                           one(Solver::cg, other_than(setup.preconditioner))});
}

}  // namespace wb::sim::detail
