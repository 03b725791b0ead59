#include "compare.h"

#include "observations.h"

#include <cmath>
#include <sstream>

namespace wb::test {

std::string fmt(double x) {
  std::ostringstream out;
  out.precision(12);
  out << x;
  return out.str();
}

namespace {
const char* const kWithheld = "(withheld)";

::testing::AssertionResult failure(const std::string& what, const std::string& expected,
                                   const std::string& got, const std::string& tolerance,
                                   const std::string& hint) {
  auto result = ::testing::AssertionFailure();
  if (expected == kWithheld)  // a graded run: the grader puts the trusted value back
    result << what << ": expected " << kWithheld << ", got " << got;
  else
    result << what << ": expected " << expected << ", got " << got << " (" << tolerance << ")";
  if (!hint.empty()) result << "\n  hint: " << hint;
  return result;
}

Eigen::MatrixXd scalar(double x) { return Eigen::MatrixXd::Constant(1, 1, x); }

/// The expected value as a message shows it: "(withheld)" in a graded run (observations.h).
std::string withheld_or(const std::string& expected) {
  return expected_withheld() ? kWithheld : expected;
}
}  // namespace

::testing::AssertionResult near(const std::string& what, double expected, double got, double tol,
                                const std::string& hint) {
  const double diff = std::abs(got - expected);
  observe({what, Predicate::absolute, scalar(expected), scalar(got), tol, 0.0, hint, diff <= tol});
  if (diff <= tol) return ::testing::AssertionSuccess();
  return failure(what, withheld_or(fmt(expected)), fmt(got),
                 "|difference| " + fmt(diff) + " > tolerance " + fmt(tol), hint);
}

namespace {
::testing::AssertionResult relative(const std::string& what, double expected, double got,
                                    double rtol, double floor, const std::string& hint,
                                    bool relation) {
  const double scale = std::max(std::abs(expected), floor);
  const double diff = std::abs(got - expected);
  observe({what, Predicate::relative, scalar(expected), scalar(got), rtol, floor, hint,
           diff <= rtol * scale, relation});
  if (diff <= rtol * scale) return ::testing::AssertionSuccess();
  return failure(what, relation ? fmt(expected) : withheld_or(fmt(expected)), fmt(got),
                 "relative difference " + fmt(diff / scale) + " > tolerance " + fmt(rtol), hint);
}
}  // namespace

::testing::AssertionResult near_rel(const std::string& what, double expected, double got,
                                    double rtol, double floor, const std::string& hint) {
  return relative(what, expected, got, rtol, floor, hint, false);
}

::testing::AssertionResult agree_rel(const std::string& what, double first, double second,
                                     double rtol, double floor, const std::string& hint) {
  return relative(what, first, second, rtol, floor, hint, true);
}

namespace {
::testing::AssertionResult matrices(const std::string& what, const Eigen::MatrixXd& expected,
                                    const Eigen::MatrixXd& got, double tol,
                                    const std::string& hint, bool relation) {
  const bool same_shape = expected.rows() == got.rows() && expected.cols() == got.cols();
  const double scale = expected.size() ? std::max(1.0, expected.cwiseAbs().maxCoeff()) : 1.0;
  Eigen::Index r = 0, c = 0;
  const double worst = same_shape && got.size() && got.allFinite()
                           ? (got - expected).cwiseAbs().maxCoeff(&r, &c) : 0.0;
  const bool passed = same_shape && got.allFinite() && worst <= tol * scale;
  observe({what, Predicate::matrix, expected, got, tol, 0.0, hint, passed, relation});
  const auto shown = [&](double x) { return relation ? fmt(x) : withheld_or(fmt(x)); };
  if (passed) return ::testing::AssertionSuccess();
  if (!same_shape)
    return failure(what,
                   "a " + std::to_string(expected.rows()) + "x" + std::to_string(expected.cols()) +
                       " matrix",
                   "a " + std::to_string(got.rows()) + "x" + std::to_string(got.cols()) + " one",
                   "shapes differ", hint);
  if (!got.allFinite())
    return failure(what, "finite entries", "a NaN or infinite entry", "tolerance " + fmt(tol),
                   hint);
  std::ostringstream where;
  where << "entry (" << r << ", " << c << ") = " << fmt(got(r, c));
  auto result = failure(what + ", entry (" + std::to_string(r) + ", " + std::to_string(c) + ")",
                        shown(expected(r, c)), where.str(),
                        "|difference| " + fmt(worst) + " > tolerance " + fmt(tol * scale), hint);
  if (expected.size() <= 36 && (relation || !expected_withheld())) {
    const Eigen::IOFormat f(6, 0, " ", "\n    ", "", "");
    result << "\n  expected:\n    " << expected.format(f) << "\n  got:\n    " << got.format(f);
  }
  return result;
}

}  // namespace

::testing::AssertionResult matrices_near(const std::string& what, const Eigen::MatrixXd& expected,
                                         const Eigen::MatrixXd& got, double tol,
                                         const std::string& hint) {
  return matrices(what, expected, got, tol, hint, false);
}

::testing::AssertionResult matrices_agree(const std::string& what, const Eigen::MatrixXd& first,
                                          const Eigen::MatrixXd& second, double tol,
                                          const std::string& hint) {
  return matrices(what, first, second, tol, hint, true);
}

}  // namespace wb::test
