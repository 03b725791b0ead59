// main() of every test program. Beyond GoogleTest's own flags it understands
//   --wb-manifest   print the graded tests as JSON lines {"name","points","exercise","hidden"}
//                   and exit without running any test.
//   --wb-observations=PATH   write what every check observed to PATH (observations.h).
//   --wb-withhold-expected   no expected value in that stream or in failure messages.
// While tests run, a listener records each graded test's points and exercise as properties.
#include "graded.h"
#include "observations.h"

#include <cstring>
#include <iostream>

namespace {

class RecordPoints : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo& info) override {
    const std::string name = std::string(info.test_suite_name()) + "." + info.name();
    wb::test::start_observed_test(name);
    const auto* graded = wb::test::find_graded(name);
    if (!graded) return;
    ::testing::Test::RecordProperty("points", graded->points);
    ::testing::Test::RecordProperty("exercise", graded->exercise);
  }
};

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--wb-manifest") == 0) {
      for (const auto& t : wb::test::graded_tests())
        std::cout << "{\"name\": " << quoted(t.name) << ", \"points\": " << t.points
                  << ", \"exercise\": " << quoted(t.exercise)
                  << ", \"hidden\": " << (t.hidden ? "true" : "false") << "}\n";
      return 0;
    }
  const char* const observe_flag = "--wb-observations=";
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], observe_flag, std::strlen(observe_flag)) == 0 &&
        !wb::test::open_observations(argv[i] + std::strlen(observe_flag))) {
      std::cerr << "cannot write the observations to " << argv[i] + std::strlen(observe_flag)
                << "\n";
      return 2;
    }
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--wb-withhold-expected") == 0) wb::test::withhold_expected(true);
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::UnitTest::GetInstance()->listeners().Append(new RecordPoints);
  return RUN_ALL_TESTS();
}
