// Observations: what each check saw, written for readers outside the test process.
//
// Every comparison helper (compare.h) records one line per call: the test, the check's label
// (with a count when the same label repeats in a test), the predicate, the expected and the
// observed numbers, the tolerance and the hint. The stream serves two readers:
//   - the grader, which decides pass/fail of a student's test by comparing the student run's
//     observed numbers with the trusted reference run's expected numbers (so code in the
//     student's process cannot declare a test passed: it would have to produce the numbers);
//   - the diagnosis, which matches a failed check's numbers against the signatures of the
//     catalogued mistakes (tests/mutants/) and against simple facts (got/expected = 2, ...).
// Format: JSON lines, on the file named by --wb-observations=PATH (none: nothing is written).
//   {"test": "Suite.Name", "check": "label", "n": 1, "predicate": "abs|rel|matrix|<|<=|>|>=",
//    "rows": R, "cols": C, "expected": [...], "got": [...], "tol": t, "floor": f,
//    "hint": "...", "passed": true, "relation": false}
// Matrices are stored column-major; NaN and infinities as JSON's NaN / Infinity tokens.
// With --wb-withhold-expected (the grader's runs of a student's code) no expected value leaves
// the process: "expected" is written as [] and failure messages say "(withheld)", so code in
// the process finds no right answer to copy; the grader takes them from the trusted run.
#pragma once

#include <Eigen/Core>

#include <string>

namespace wb::test {

enum class Predicate {
  absolute,  ///< |got - expected| <= tol, entry-wise
  relative,  ///< |got - expected| <= tol * max(|expected|, floor), entry-wise
  matrix,    ///< same shape, finite, max |got - expected| <= tol * max(1, max |expected|)
  // Bounds and orderings, entry-wise, with a relative slack tol toward passing (0: as written):
  less,           ///< got < expected + tol |expected|
  less_equal,     ///< got <= expected + tol |expected|
  greater,        ///< got > expected - tol |expected|
  greater_equal,  ///< got >= expected - tol |expected|
};

struct Observation {
  std::string check;          ///< the quantity, as the failure message names it
  Predicate predicate;
  Eigen::MatrixXd expected;   ///< what the oracle says
  Eigen::MatrixXd got;        ///< what the code under test gave
  double tol = 0;
  double floor = 0;           ///< for Predicate::relative
  std::string hint;           ///< the classic mistake the check's author had in mind
  bool passed = false;
  /// Both sides come from the code under test (an invariance such as V(-q) = V(q)): the
  /// grader compares them with each other, and "expected" is never withheld.
  bool relation = false;
};

/// Appends `o` to the open stream (nothing when none is open).
void observe(const Observation& o);

/// Opens the stream (truncating PATH); false when it cannot be written.
bool open_observations(const std::string& path);

/// Withholds the expected values from the stream and from failure messages (graded runs).
void withhold_expected(bool on);
bool expected_withheld();

/// Sets the test whose checks follow ("Suite.Name") and restarts the label counts.
void start_observed_test(const std::string& name);

}  // namespace wb::test
