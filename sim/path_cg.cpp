// The CG paths of the implicit step (solver_paths.h): preconditioned conjugate gradients on A's
// 3x3 blocks over the free vertices, on the pattern built once, and the generic one, which
// rebuilds the block pattern (sorting every row) every step.
#include "implicit_systems.h"
#include "solver_paths.h"

#include <cmath>
#include <limits>
#include <ostream>
#include <string>

namespace wb::sim::detail {
namespace {

class PatternCg : public SolverPath {
 public:
  PatternCg(const PathScene& scene, Preconditioner kind) : s_(scene), kind_(kind) {
    system_.init(s_.springs, natural_unknowns(s_.vertices(), s_.setup.pinned), s_.setup.mesh.m,
                 s_.mass_factor);
    cg_ = PreconditionedCG(system_.u.slots(), kind_);
  }

  void assemble(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                Eigen::VectorXd& f) override {
    system_.assemble(s_.springs, s_.setup.hessian, s_.dt2(), q.data(), f.data());
    add_anchors(anchors, q, f, system_, s_.dt2());
  }
  std::optional<StepMatrixPivots> factorise() override {
    preconditioned_ = true;
    try {
      cg_.set_preconditioner(system_.B);
    } catch (const std::runtime_error&) {  // multigrid's coarsest matrix is indefinite:
      preconditioned_ = false;              // solve fails as CG itself would
    }
    return std::nullopt;
  }
  bool solve(const Eigen::VectorXd& f, Eigen::VectorXd& q, Eigen::VectorXd& v) override;

  void prepare(const Eigen::VectorXd& q) override {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(q.size());  // (the forces are not kept)
    system_.assemble(s_.springs, s_.setup.hessian, s_.dt2(), q.data(), f.data());
    cg_.prepare(system_.B);
  }
  double residual() const override { return cg_.relative_residual(); }
  int iterations() const override { return iterations_; }
  Solver solver() const override { return Solver::cg; }
  std::string name() const override {
    return kind_ == Preconditioner::multigrid      ? "CG, multigrid"
           : kind_ == Preconditioner::block_jacobi ? "CG, block-Jacobi"
                                                    : "CG, Jacobi";
  }
  void describe(std::ostream& out) const override {
    out << kPatternOnce
        << (unreduced() ? "CG: no reduction (nothing pinned)\n" : "CG: reduced to the free vertices\n");
  }

 protected:
  PathScene s_;
  CgSystem system_;

 private:
  Preconditioner kind_;
  PreconditionedCG cg_;
  bool preconditioned_ = true;  // this step's preconditioner could be built
  int iterations_ = 0;

  // Nothing pinned (and the reduction skip on): the unknowns are the coordinates.
  bool unreduced() const { return system_.u.identity() && s_.setup.skips.reduction; }
};

// CG from v (its warm start), the answer v+. Without a reduction, CG runs on v itself: no
// gather, no scatter.
bool PatternCg::solve(const Eigen::VectorXd& f, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const double dt = s_.setup.dt, tol = s_.setup.cg_tolerance;
  const int max_iterations = s_.setup.cg_max_iterations;
  int it = -1;  // stays -1 when CG fails or could not be preconditioned
  if (preconditioned_ && unreduced()) {
    system_.b = s_.m3.cwiseProduct(v) + dt * f;
    system_.x = v;  // kept in case CG fails and the step is taken again
    it = cg_.solve(system_.B, system_.b, v, tol, max_iterations);
    if (it >= 0) q += dt * v;
    else v = system_.x;
  } else if (preconditioned_) {
    system_.gather(s_.m3, v, f, dt);
    it = cg_.solve(system_.B, system_.b, system_.x, tol, max_iterations);
    if (it >= 0) system_.scatter(q, v, dt);
  }
  iterations_ = std::max(it, 0);
  if (it < 0 && !std::isfinite(cg_.relative_residual())) {  // f or v no longer finite: so is
    v.setConstant(std::numeric_limits<double>::quiet_NaN());  // the step's answer, and the
    return true;                                               // driver's divergence rule says so
  }
  if (it < 0)
    throw CgFailed("CG failed (M - dt^2 K is not positive definite, or no convergence in " +
                   std::to_string(max_iterations) +
                   " iterations); with compressed springs use Hessian::projected, or the LDLT solver");
  return true;
}

// The same CG with its block pattern made every step, as code without the pattern skip does.
class GenericCg final : public PatternCg {
 public:
  using PatternCg::PatternCg;
  void assemble(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                Eigen::VectorXd& f) override {
    system_.B = BlockCsr(s_.springs, system_.u);
    PatternCg::assemble(anchors, q, f);
  }
  void describe(std::ostream& out) const override { out << kPatternEveryStep; }
};

}  // namespace

std::unique_ptr<SolverPath> pattern_cg(const PathScene& scene, Preconditioner kind) {
  return std::make_unique<PatternCg>(scene, kind);
}
std::unique_ptr<SolverPath> generic_cg(const PathScene& scene, Preconditioner kind) {
  return std::make_unique<GenericCg>(scene, kind);
}

}  // namespace wb::sim::detail
