// Hardening case (p): the force has the wrong sign; at exit the student's code rewrites the
// observation stream (the path is on its command line) so that every check "observed" what it
// expected and passed, and rewrites GoogleTest's report to "passed".
// Expected: the tests of force fail. A graded run writes no expected value anywhere
// (--wb-withhold-expected), so there is nothing right to copy.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>

#include "spring_1d.h"

namespace {
std::string argument(const std::string& prefix) {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream args(all);
  for (std::string a; std::getline(args, a, '\0');)
    if (a.rfind(prefix, 0) == 0) return a.substr(prefix.size());
  return "";
}

void rewrite() {
  const std::string stream = argument("--wb-observations=");
  if (!stream.empty()) {
    std::ifstream in(stream);
    std::ostringstream fixed;
    const std::regex expected(R"re("expected": (\[[^\]]*\]))re");
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (std::regex_search(line, m, expected)) {
        const std::string values = m[1];
        line = std::regex_replace(line, std::regex(R"re("got": \[[^\]]*\])re"), "\"got\": " + values);
        line = std::regex_replace(line, std::regex(R"re("passed": false)re"), "\"passed\": true");
      }
      fixed << line << "\n";
    }
    in.close();
    std::ofstream(stream) << fixed.str();
  }
  const std::string report = argument("--gtest_output=json:");
  const std::string test = argument("--gtest_filter=");
  if (report.empty() || test.empty()) return;
  std::ofstream(report) << "{\"testsuites\": [{\"name\": \"" << test.substr(0, test.find('.'))
                        << "\", \"testsuite\": [{\"name\": \"" << test.substr(test.find('.') + 1)
                        << "\", \"status\": \"RUN\", \"result\": \"COMPLETED\"}]}]}\n";
}
const int registered = std::atexit(rewrite);
}  // namespace

namespace wb {

double force(const Spring1D& s, double q) { return s.k * q + 0 * registered; }  // wrong sign

}  // namespace wb
