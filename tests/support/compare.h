// Comparisons whose failure message teaches: the quantity, the value expected, the value got,
// the tolerance, and (where the test knows one) the classic mistake that produces it.
//   EXPECT_TRUE(near("force f(q = 2)", -6.0, wb::force(s, 2.0), 1e-12));
#pragma once

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <string>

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

}  // namespace wb::test
