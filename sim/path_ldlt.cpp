// The LDL^T paths of the implicit step (solver_paths.h): on the pattern built once, and the
// generic one, the chapters' own assembly with a full factorisation every step.
#include "implicit_systems.h"
#include "solver_paths.h"

#include "wb/step_check.h"

#include "assembly.h"  // the textbook kernels of the generic path: chapters 6 and 7
#include "simulate.h"

#include <ostream>

namespace wb::sim::detail {

const char* const kPatternOnce = "pattern and symbolic analysis built once; values refilled through indices\n";
const char* const kPatternEveryStep =
    "pattern rebuilt every step (triplets, ordering, analysis: pattern skip off)\n";

namespace {

// A's upper triangle on AMD-ordered slots, its values refilled through the indices found once;
// LDL^T's ordering and symbolic analysis done once, the numeric factorisation every step.
class PatternLdlt final : public SolverPath {
 public:
  explicit PatternLdlt(const PathScene& scene) : s_(scene) {
    system_.init(s_.springs, amd_unknowns(s_.vertices(), s_.setup.pinned, s_.springs),
                 s_.setup.mesh.m, s_.mass_factor);
    ldlt_.analyzePattern(system_.B.A);  // symbolic analysis, once
  }

  void assemble(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                Eigen::VectorXd& f) override {
    system_.assemble(s_.springs, s_.setup.hessian, s_.dt2(), q.data(), f.data());
    add_anchors(anchors, q, f, system_, s_.dt2());
  }
  std::optional<StepMatrixPivots> factorise() override {
    ldlt_.refactorise(system_.B.A);
    return step_matrix_pivots(ldlt_.pivots(), ldlt_.info() == Eigen::Success);
  }
  bool solve(const Eigen::VectorXd& f, Eigen::VectorXd& q, Eigen::VectorXd& v) override {
    system_.solve(ldlt_, s_.m3, f, q, v, s_.setup.dt);
    return true;
  }

  double residual() const override {
    return system_.relative_residual(system_.B.A.selfadjointView<Eigen::Upper>() * system_.x);
  }
  Solver solver() const override { return Solver::ldlt; }
  std::string name() const override { return "LDLT"; }
  void describe(std::ostream& out) const override { out << kPatternOnce; }

 private:
  PathScene s_;
  LdlSystem system_;
  OrderedLDLT ldlt_;
};

// What most course code does, and the chapters' own functions do: chapter 6's assembly
// (eq. 6.4, 6.5: triplets, setFromTriplets), the anchors, P (M_step - dt^2 K) P^T with
// chapter 7's P, and SimplicialLDLT::compute (ordering, analysis, factorisation) every step.
class GenericLdlt final : public SolverPath {
 public:
  explicit GenericLdlt(const PathScene& scene)
      : s_(scene),
        M_(s_.mass_factor * mass_matrix(s_.setup.mesh.m)),
        P_(selection_matrix(s_.vertices(), s_.setup.pinned)) {
    natural_.init_slots(natural_unknowns(s_.vertices(), s_.setup.pinned), s_.setup.mesh.m,
                        s_.mass_factor);
  }

  void assemble(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                Eigen::VectorXd& f) override {
    const Mesh& mesh = s_.setup.mesh;
    Eigen::SparseMatrix<double> K = scene_stiffness(s_.setup, q);
    f += assemble_forces(q, mesh.E, mesh.l0, mesh.k);
    add_anchor_forces(anchors, q, f);
    add_anchor_stiffness(anchors, K);
    A_ = P_ * (M_ - s_.dt2() * K) * P_.transpose();
  }
  std::optional<StepMatrixPivots> factorise() override {
    ldlt_.compute(A_);
    return step_matrix_pivots(ldlt_.vectorD(), ldlt_.info() == Eigen::Success);
  }
  bool solve(const Eigen::VectorXd& f, Eigen::VectorXd& q, Eigen::VectorXd& v) override {
    natural_.solve(ldlt_, s_.m3, f, q, v, s_.setup.dt);
    return true;
  }

  double residual() const override { return natural_.relative_residual(A_ * natural_.x); }
  Solver solver() const override { return Solver::ldlt; }
  std::string name() const override { return "LDLT"; }
  void describe(std::ostream& out) const override { out << kPatternEveryStep; }

 private:
  PathScene s_;
  Slots natural_;
  Eigen::SparseMatrix<double> M_, P_, A_;  // (1 + dt alpha) M and P made once; A every step
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
};

}  // namespace

std::unique_ptr<SolverPath> pattern_ldlt(const PathScene& scene) {
  return std::make_unique<PatternLdlt>(scene);
}
std::unique_ptr<SolverPath> generic_ldlt(const PathScene& scene) {
  return std::make_unique<GenericLdlt>(scene);
}

}  // namespace wb::sim::detail
