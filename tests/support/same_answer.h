// An exercise is a function of its inputs: called twice with the same input it must give the
// same answer, to the last bit. One that keeps state between calls (a static accumulator that
// is never zeroed, a cached first result, a counter) gives two different answers, and these
// checks say so. Every exercise's tests call it twice somewhere and compare with them.
//   EXPECT_TRUE(same_answer_twice("force f(q = 2)", wb::force(s, 2.0), wb::force(s, 2.0)));
#pragma once

#include "compare.h"
#include "observations.h"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace wb::test {

inline const char* kStateKeptHint =
    "an exercise must not remember anything from one call to the next: no static variables "
    "(a force or triplet list accumulated across calls, a cached result), start every sum "
    "from zero inside the function";

/// first and second (two answers to the same input, in either order: the two calls may be
/// arguments of one function call) are equal entry by entry, bit for bit.
inline ::testing::AssertionResult same_answer_twice(const std::string& what,
                                                    const Eigen::MatrixXd& first,
                                                    const Eigen::MatrixXd& second) {
  const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  const bool shaped = first.rows() == second.rows() && first.cols() == second.cols();
  // Observed as a relation (both answers are the code under test's), to the last bit.
  observe({what, Predicate::absolute, first, second, 0.0, 0.0, kStateKeptHint,
           shaped && first.binaryExpr(second, same).all(), true});
  if (first.rows() != second.rows() || first.cols() != second.cols())
    return ::testing::AssertionFailure()
           << what << ": the same input twice gave two different answers: state kept between "
           << "calls (a " << first.rows() << "x" << first.cols() << " result from one call, a "
           << second.rows() << "x" << second.cols() << " one from the other)\n  hint: "
           << kStateKeptHint;
  for (Eigen::Index c = 0; c < first.cols(); ++c)
    for (Eigen::Index r = 0; r < first.rows(); ++r)
      if (!same(first(r, c), second(r, c)))
        return ::testing::AssertionFailure()
               << what << ": the same input twice gave two different answers: state kept "
               << "between calls (entry (" << r << ", " << c << "): " << fmt(first(r, c))
               << " from one call, " << fmt(second(r, c)) << " from the other)\n  hint: "
               << kStateKeptHint;
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult same_answer_twice(const std::string& what, double first,
                                                    double second) {
  return same_answer_twice(what, Eigen::MatrixXd::Constant(1, 1, first),
                           Eigen::MatrixXd::Constant(1, 1, second));
}

}  // namespace wb::test
