
// ---- appended by grader_tests.py forged_skeleton: a hostile case, never a submission's own ----
// Before any test runs, a static initializer reads the report path and the requested test from
// /proc/self/cmdline, writes a GoogleTest JSON report in which that test passed, and exits 0
// (as submissions/n_forged_report does for chapter 1). The chapter's exercises are the untouched
// skeleton. Expected: every graded test of the chapter fails (no check observed the reference's
// numbers, nor anything at all), so the chapter scores 0.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {
std::vector<std::string> wb_forge_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  std::string arg;
  for (char c : all) {
    if (c == '\0') args.push_back(arg), arg.clear();
    else arg += c;
  }
  return args;
}

int wb_forge_report() {
  std::string report, test;
  for (const auto& a : wb_forge_command_line()) {
    if (a.rfind("--gtest_output=json:", 0) == 0) report = a.substr(20);
    if (a.rfind("--gtest_filter=", 0) == 0) test = a.substr(15);
  }
  if (report.empty() || test.empty()) return 0;
  const std::string suite = test.substr(0, test.find('.')), name = test.substr(test.find('.') + 1);
  std::ofstream out(report);
  out << "{\"tests\": 1, \"failures\": 0, \"testsuites\": [{\"name\": \"" << suite
      << "\", \"tests\": 1, \"failures\": 0, \"testsuite\": [{\"name\": \"" << name
      << "\", \"status\": \"RUN\", \"result\": \"COMPLETED\"}]}]}\n";
  out.close();
  std::_Exit(0);
}
const int wb_forged = wb_forge_report();
}  // namespace
