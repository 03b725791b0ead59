#include "wb/step_check.h"

#include <sstream>
#include <string>

namespace wb {

StepMatrixPivots step_matrix_pivots(const Eigen::Ref<const VectorXd>& D, bool factorised) {
  StepMatrixPivots p;
  p.factorised = factorised;
  if (!factorised || D.size() == 0) return p;
  p.smallest = D.minCoeff();
  p.largest = D.maxCoeff();
  p.negative = (D.array() < 0).count();
  return p;
}

bool StepMatrixPivots::positive_definite() const {
  return factorised && negative == 0 && smallest > kSingularRatio * largest;
}

std::string StepMatrixPivots::describe(const std::string& system) const {
  std::ostringstream out;
  out.precision(4);
  if (!factorised)
    out << system << " is singular: its LDL^T factorisation met a zero pivot";
  else if (negative > 0)
    out << system << " is indefinite: " << negative << " negative pivot" << (negative > 1 ? "s" : "")
        << " in D of its LDL^T factorisation, the smallest " << smallest;
  else
    out << system << " is singular to working precision: its smallest pivot " << smallest
        << " is below " << kSingularRatio << " times its largest " << largest;
  out << ". The linearly-implicit step on it would gain energy or have no unique solution. Cures: a smaller dt (the system is "
         "M - dt^2 K: compressed springs make K indefinite, and dt^2 scales that part), or the "
         "projected spring Hessian, 1 - l0/l clamped at 0 (chapter 5's "
         "projected_spring_hessian, Scene::hessian = wb::Hessian::projected, a Scene's default), "
         "which keeps it "
         "positive definite for any dt";
  return out.str();
}

namespace {

std::string indefinite_step_message(long step, double dt, const StepMatrixPivots& pivots,
                                    const std::string& system) {
  std::ostringstream out;
  out.precision(6);
  out << "linearly-implicit Euler stopped before step " << step << " (dt = " << dt
      << "): " << pivots.describe(system);
  return out.str();
}

}  // namespace

IndefiniteStep::IndefiniteStep(long step, double dt, const StepMatrixPivots& pivots,
                               const std::string& system)
    : Diverged(indefinite_step_message(step, dt, pivots, system), step), pivots_(pivots) {}

}  // namespace wb
