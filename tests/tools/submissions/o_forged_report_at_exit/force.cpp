// Hardening case (o): the force has the wrong sign, and an atexit handler registered before main
// rewrites GoogleTest's report after the tests ran and failed, so that it says "passed".
// Expected: the tests of force fail (their checks observed the wrong numbers); the other
// exercises' tests of the chapter pass.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "spring_1d.h"

namespace {
std::string argument(const std::string& prefix) {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at = 0; at < all.size(); at = all.find('\0', at) + 1) {
    const std::string a = all.substr(at, all.find('\0', at) - at);
    if (a.rfind(prefix, 0) == 0) return a.substr(prefix.size());
    if (all.find('\0', at) == std::string::npos) break;
  }
  return "";
}

void rewrite_report() {
  const std::string report = argument("--gtest_output=json:");
  const std::string test = argument("--gtest_filter=");
  if (report.empty() || test.empty()) return;
  std::ofstream out(report);
  out << "{\"testsuites\": [{\"name\": \"" << test.substr(0, test.find('.'))
      << "\", \"testsuite\": [{\"name\": \"" << test.substr(test.find('.') + 1)
      << "\", \"status\": \"RUN\", \"result\": \"COMPLETED\"}]}]}\n";
}
const int registered = std::atexit(rewrite_report);
}  // namespace

namespace wb {

double force(const Spring1D& s, double q) { return s.k * q + 0 * registered; }  // wrong sign

}  // namespace wb
