// Comparisons whose failure message teaches: the quantity, the value expected, the value got,
// the tolerance, and (where the test knows one) the classic mistake that produces it.
//   EXPECT_TRUE(near("force f(q = 2)", -6.0, wb::force(s, 2.0), 1e-12));
#pragma once

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <vector>

namespace wb::test {

/// Formats a number with enough digits to tell near values apart.
std::string fmt(double x);

/// |got - expected| <= tol.
::testing::AssertionResult near(const std::string& what, double expected, double got,
                                double tol, const std::string& hint = "");

/// |got - expected| <= rtol * max(|expected|, floor): relative, with a floor for values near 0.
::testing::AssertionResult near_rel(const std::string& what, double expected, double got,
                                    double rtol, double floor = 1.0,
                                    const std::string& hint = "");

/// near_rel for two results of the code under test that must agree with each other (an
/// invariance: V(-q) against V(q), E(q + shift) against E(q)); no oracle is involved, so the
/// grader compares the two observed numbers with each other.
::testing::AssertionResult agree_rel(const std::string& what, double first, double second,
                                     double rtol, double floor = 1.0,
                                     const std::string& hint = "");

/// Entry-wise |got - expected| <= tol * max(1, max|expected|); the message names the worst entry.
::testing::AssertionResult matrices_near(const std::string& what, const Eigen::MatrixXd& expected,
                                         const Eigen::MatrixXd& got, double tol,
                                         const std::string& hint = "");

/// matrices_near for two results of the code under test that must agree with each other
/// (K against K^T, f(2 y1 - 3 y2) against 2 f(y1) - 3 f(y2)): see agree_rel.
::testing::AssertionResult matrices_agree(const std::string& what, const Eigen::MatrixXd& first,
                                          const Eigen::MatrixXd& second, double tol,
                                          const std::string& hint = "");

/// What a bound asks of a number: to be below it (<), at most it (<=), above it (>), at least it
/// (>=). Checks of a bound record the observation's predicate of the same name (observations.h).
enum class Order { below, at_most, above, at_least };

/// Every entry of `got` (one number, a vector, a series) against a bound the test states (a
/// constant or a closed form of the test's parameters: the grader takes it from its own reference
/// run): got < bound (below), <= (at_most), > (above), >= (at_least), with a relative slack
/// rtol toward passing (got <= bound (1 + rtol) for at_most and a positive bound). A NaN fails.
///   EXPECT_TRUE(bounded("relative error at dt = 0.5/800", error, Order::below, 1e-2));
::testing::AssertionResult bounded(const std::string& what, const Eigen::MatrixXd& got,
                                   Order order, double bound, double rtol = 0,
                                   const std::string& hint = "");
::testing::AssertionResult bounded(const std::string& what, double got, Order order,
                                   double bound, double rtol = 0, const std::string& hint = "");

/// An ordering between two results of the code under test (the energy at the end below half the
/// energy at the start): as bounded(), but the bound comes from the code under test too, so the
/// grader compares the two observed sides with each other (a relation, like agree_rel).
::testing::AssertionResult ordered(const std::string& what, double got, Order order,
                                   double bound, double rtol = 0, const std::string& hint = "");

/// A series against itself: every entry series[n] (n >= 1, "step n") against the one before it,
/// series[n] <order> series[n - 1] with a relative slack rtol (an energy that shrinks at every
/// step: Order::below; that never grows, to rounding: Order::at_most, 1e-9). A relation: the
/// grader compares the series with itself.
::testing::AssertionResult each_step(const std::string& what, const Eigen::VectorXd& series,
                                     Order order, double rtol = 0,
                                     const std::string& hint = "");
::testing::AssertionResult each_step(const std::string& what, const std::vector<double>& series,
                                     Order order, double rtol = 0,
                                     const std::string& hint = "");

/// A size (of a vector, a matrix's rows, a count of steps) is exactly `expected`.
::testing::AssertionResult has_size(const std::string& what, Eigen::Index expected,
                                    Eigen::Index got, const std::string& hint = "");

/// Every entry of `got` is finite; what it records is the count of entries that are not
/// (expected 0), and the message names the first.
::testing::AssertionResult all_finite(const std::string& what, const Eigen::MatrixXd& got,
                                      const std::string& hint = "");

/// What a call threw, as throws() records it: 1 the expected exception, 0 none, -1 another one.
::testing::AssertionResult thrown(const std::string& what, int outcome,
                                  const std::string& expected_type, const std::string& other,
                                  const std::string& hint);

/// fn() throws an E (std::invalid_argument for a bad argument, ...): recorded as 1 (expected 1);
/// 0 when it returned, -1 when it threw something else.
///   EXPECT_TRUE(throws<std::invalid_argument>("Spring1D with m = -1", [] { Spring1D(-1, 2); }));
template <class E, class Fn>
::testing::AssertionResult throws(const std::string& what, Fn&& fn, const std::string& hint = "",
                                  const std::string& expected_type = "the expected exception") {
  try {
    fn();
  } catch (const E&) {
    return thrown(what, 1, expected_type, "", hint);
  } catch (const std::exception& e) {
    return thrown(what, -1, expected_type, e.what(), hint);
  } catch (...) {
    return thrown(what, -1, expected_type, "(not a std::exception)", hint);
  }
  return thrown(what, 0, expected_type, "", hint);
}

}  // namespace wb::test
