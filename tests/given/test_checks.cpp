// Tests of the given code (not graded): bad input raises std::invalid_argument with a message
// that names the argument, and a skeleton's error names the function and the file to edit.
#include "spring_1d.h"
#include "wb/core.h"

#include <gtest/gtest.h>

#include <string>

#include <cmath>
#include <limits>

namespace {
template <class F>
std::string message_of(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument thrown)";
}
}  // namespace

TEST(Spring1D, RejectsNonPositiveOrNonFiniteParameters) {
  EXPECT_EQ(message_of([] { wb::Spring1D(-1.0, 1.0); }), "mass m must be > 0 (got -1)");
  EXPECT_EQ(message_of([] { wb::Spring1D(1.0, 0.0); }), "stiffness k must be > 0 (got 0)");
  EXPECT_EQ(message_of([] { wb::Spring1D(std::nan(""), 1.0); }),
            "mass m must be a finite number (got nan)");
  EXPECT_NO_THROW(wb::Spring1D(1e-9, 1e9));
}

TEST(Checks, IndexAndSizeMessagesSayWhatWasExpected) {
  EXPECT_EQ(message_of([] { wb::require_index("pinned vertex", 7, 4); }),
            "pinned vertex must be an index in [0, 4) (got 7)");
  EXPECT_EQ(message_of([] { wb::require_size("q", 5, 6); }), "q must have size 6 (got 5)");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(3);
  v[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message_of([&] { wb::require_finite("q", v); }),
            "q must be finite everywhere (got entry 1 = inf)");
}

TEST(NotImplemented, NamesTheFunctionAndTheFileToEdit) {
  const wb::NotImplemented e("force", "/home/student/wb/chapters/01_spring_1d/force.cpp");
  EXPECT_STREQ(e.what(),
               "force is not implemented yet: write it in chapters/01_spring_1d/force.cpp");
}

TEST(Diverged, SaysTheStepAndTheStableBound) {
  const wb::Diverged e("forward Euler", 42, 0.5, 0.25);
  EXPECT_STREQ(e.what(),
               "forward Euler diverged at step 42 with dt = 0.5; its stable step bound for this "
               "problem is dt < 0.25");
}

TEST(Diverged, SaysNoStepIsStableForABoundOfZero) {
  // forward Euler on an undamped oscillation: every dt gains energy (not "dt < 0")
  const wb::Diverged e("forward Euler", 7, 0.01, 0.0);
  const std::string what = e.what();
  EXPECT_NE(what.find("no time step is stable for this method"), std::string::npos) << what;
  EXPECT_EQ(what.find("dt < 0"), std::string::npos) << what;
  EXPECT_EQ(e.stable_dt_bound(), 0.0);
}
