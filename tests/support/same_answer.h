// An exercise is a function of its inputs: called twice with the same input it must give the
// same answer, to the last bit. One that keeps state between calls (a static accumulator that
// is never zeroed, a cached first result, a counter) gives two different answers, and these
// checks say so. Every exercise's tests call it twice somewhere and compare with them.
//   EXPECT_TRUE(same_answer_twice("force f(q = 2)", wb::force(s, 2.0), wb::force(s, 2.0)));
// One that caches its FIRST answer (a static result, a "computed once" flag) gives the same
// answer to the same input every time, so it passes that check; answers_in_a_row calls it with
// two different inputs one right after the other and checks both answers against the test's
// oracle, which it fails on the second:
//   expect_answers_in_a_row("K = -k", "spring m = 1.5, k = 4.5", -4.5,
//                           [&] { return wb::stiffness(a, 2.0); }, "spring m = 3, k = 0.8", -0.8,
//                           [&] { return wb::stiffness(b, 2.0); }, 1e-12, hint);
#pragma once

#include "compare.h"
#include "observations.h"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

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

inline const char* kFirstAnswerKeptHint =
    "called right after a call with another input, an exercise must give this input's own "
    "answer: one that keeps its first answer in a static (a cached result, a \"computed once\" "
    "flag) gives the first input's answer again; compute everything from the arguments, every "
    "call";

namespace detail {
inline Eigen::MatrixXd as_matrix(double x) { return Eigen::MatrixXd::Constant(1, 1, x); }
template <class T>
Eigen::MatrixXd as_matrix(const T& x) {
  return Eigen::MatrixXd(x);
}
}  // namespace detail

/// Calls first() and then, right after it, second(): the exercise on two DIFFERENT inputs in a
/// row (named `first_input` and `second_input`), and checks each answer against the test's
/// oracle (matrices_near to tol): the first with the test's own `hint`, the second with the
/// hint that an answer kept from the first call is the likely mistake. The two calls are made
/// here, in this order, so that no argument evaluation order can swap them.
template <class First, class Second>
void expect_answers_in_a_row(const std::string& what, const std::string& first_input,
                             const Eigen::MatrixXd& first_expected, First&& first,
                             const std::string& second_input,
                             const Eigen::MatrixXd& second_expected, Second&& second, double tol,
                             const std::string& hint) {
  const Eigen::MatrixXd a = detail::as_matrix(std::forward<First>(first)());
  const Eigen::MatrixXd b = detail::as_matrix(std::forward<Second>(second)());
  const auto equal = [](const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
    return x.rows() == y.rows() && x.cols() == y.cols() && x == y;
  };
  EXPECT_TRUE(matrices_near(what + " for " + first_input + ", the first of two calls in a row",
                            first_expected, a, tol, hint));
  EXPECT_TRUE(matrices_near(what + " for " + second_input + ", called right after the one for " +
                                first_input,
                            second_expected, b, tol, kFirstAnswerKeptHint))
      << (equal(a, b) && !equal(first_expected, second_expected)
              ? "  (it gave the first input's answer again)"
              : "");
}

}  // namespace wb::test
