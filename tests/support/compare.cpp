#include "compare.h"

#include "observations.h"

#include <algorithm>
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

namespace {
Predicate predicate_of(Order order) {
  switch (order) {
    case Order::below: return Predicate::less;
    case Order::at_most: return Predicate::less_equal;
    case Order::above: return Predicate::greater;
    case Order::at_least: return Predicate::greater_equal;
  }
  return Predicate::less;
}

const char* words(Order order) {
  switch (order) {
    case Order::below: return "below";
    case Order::at_most: return "at most";
    case Order::above: return "above";
    case Order::at_least: return "at least";
  }
  return "?";
}

/// got <order> bound, with the slack rtol |bound| toward passing; false for a NaN on either side.
bool holds(double got, Order order, double bound, double rtol) {
  const double slack = rtol * std::abs(bound);
  switch (order) {
    case Order::below: return got < bound + slack;
    case Order::at_most: return got <= bound + slack;
    case Order::above: return got > bound - slack;
    case Order::at_least: return got >= bound - slack;
  }
  return false;
}

std::string slack_text(double rtol) {
  return rtol > 0 ? " (relative slack " + fmt(rtol) + ")" : "";
}

/// The first entry (column-major) of got that fails its bound, or -1.
Eigen::Index first_failing(const Eigen::MatrixXd& got, Order order, const Eigen::MatrixXd& bound,
                           double rtol) {
  for (Eigen::Index i = 0; i < got.size(); ++i)
    if (!holds(got.data()[i], order, bound.data()[i], rtol)) return i;
  return -1;
}

::testing::AssertionResult bound_check(const std::string& what, const Eigen::MatrixXd& got,
                                       Order order, const Eigen::MatrixXd& bound, double rtol,
                                       const std::string& hint, bool relation) {
  const Eigen::Index bad = first_failing(got, order, bound, rtol);
  observe({what, predicate_of(order), bound, got, rtol, 0.0, hint, bad < 0, relation});
  if (bad < 0) return ::testing::AssertionSuccess();
  const double expected = bound.data()[bad];
  const std::string shown = relation ? fmt(expected) : withheld_or(fmt(expected));
  const std::string label =
      got.size() == 1 ? what
                      : what + ", entry (" + std::to_string(bad % got.rows()) + ", " +
                            std::to_string(bad / got.rows()) + ")";
  auto result = ::testing::AssertionFailure();
  result << label << ": expected ";
  if (shown == kWithheld) result << kWithheld;   // a graded run: the grader puts the bound back
  else result << words(order) << " " << shown << slack_text(rtol);
  result << ", got " << fmt(got.data()[bad]);
  if (!hint.empty()) result << "\n  hint: " << hint;
  return result;
}
}  // namespace

::testing::AssertionResult bounded(const std::string& what, const Eigen::MatrixXd& got,
                                   Order order, double bound, double rtol,
                                   const std::string& hint) {
  return bound_check(what, got, order, Eigen::MatrixXd::Constant(got.rows(), got.cols(), bound),
                     rtol, hint, false);
}

::testing::AssertionResult bounded(const std::string& what, double got, Order order,
                                   double bound, double rtol, const std::string& hint) {
  return bound_check(what, scalar(got), order, scalar(bound), rtol, hint, false);
}

::testing::AssertionResult ordered(const std::string& what, double got, Order order,
                                   double bound, double rtol, const std::string& hint) {
  return bound_check(what, scalar(got), order, scalar(bound), rtol, hint, true);
}

::testing::AssertionResult each_step(const std::string& what, const Eigen::VectorXd& series,
                                     Order order, double rtol, const std::string& hint) {
  const Eigen::Index n = std::max<Eigen::Index>(series.size() - 1, 0);
  const Eigen::VectorXd before = series.head(n), after = series.tail(n);
  const Eigen::Index bad = first_failing(after, order, before, rtol);
  observe({what, predicate_of(order), before, after, rtol, 0.0, hint, bad < 0, true});
  if (bad < 0) return ::testing::AssertionSuccess();
  auto result = ::testing::AssertionFailure();
  result << what << ": expected every step's value " << words(order) << " the one before"
         << slack_text(rtol) << ", got " << fmt(after[bad]) << " at step " << bad + 1 << " after "
         << fmt(before[bad]) << " at step " << bad;
  if (!hint.empty()) result << "\n  hint: " << hint;
  return result;
}

::testing::AssertionResult each_step(const std::string& what, const std::vector<double>& series,
                                     Order order, double rtol, const std::string& hint) {
  return each_step(what,
                   Eigen::Map<const Eigen::VectorXd>(series.data(),
                                                     static_cast<Eigen::Index>(series.size())),
                   order, rtol, hint);
}

::testing::AssertionResult has_size(const std::string& what, Eigen::Index expected,
                                    Eigen::Index got, const std::string& hint) {
  const auto e = static_cast<double>(expected), g = static_cast<double>(got);
  observe({what, Predicate::absolute, scalar(e), scalar(g), 0.0, 0.0, hint, expected == got});
  if (expected == got) return ::testing::AssertionSuccess();
  return failure(what, withheld_or(std::to_string(expected)), std::to_string(got),
                 "a size must be exact", hint);
}

::testing::AssertionResult all_finite(const std::string& what, const Eigen::MatrixXd& got,
                                      const std::string& hint) {
  Eigen::Index count = 0, first = -1;
  for (Eigen::Index i = 0; i < got.size(); ++i)
    if (!std::isfinite(got.data()[i])) {
      if (first < 0) first = i;
      ++count;
    }
  observe({what + ", entries that are not finite", Predicate::absolute, scalar(0),
           scalar(static_cast<double>(count)), 0.0, 0.0, hint, count == 0});
  if (count == 0) return ::testing::AssertionSuccess();
  auto result = ::testing::AssertionFailure();
  result << what << ": expected every entry finite, got " << count << " of " << got.size()
         << " that are not (the first is entry " << first << ", " << fmt(got.data()[first])
         << ")";
  if (!hint.empty()) result << "\n  hint: " << hint;
  return result;
}

::testing::AssertionResult thrown(const std::string& what, int outcome,
                                  const std::string& expected_type, const std::string& other,
                                  const std::string& hint) {
  observe({what, Predicate::absolute, scalar(1), scalar(outcome), 0.0, 0.0, hint, outcome == 1});
  if (outcome == 1) return ::testing::AssertionSuccess();
  auto result = ::testing::AssertionFailure();
  result << what << ": expected " << expected_type << " to be thrown, got "
         << (outcome == 0 ? std::string("no exception") : "another exception: " + other);
  if (!hint.empty()) result << "\n  hint: " << hint;
  return result;
}

}  // namespace wb::test
