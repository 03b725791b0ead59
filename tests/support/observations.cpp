#include "observations.h"

#include <cmath>
#include <cstdio>
#include <map>

namespace wb::test {
namespace {

struct Stream {
  std::FILE* file = nullptr;
  bool withhold = false;
  std::string test;
  std::map<std::string, int> seen;  // label -> how many times this test used it
};

Stream& stream() {
  static Stream s;
  return s;
}

void put_string(std::FILE* f, const std::string& s) {
  std::fputc('"', f);
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') std::fprintf(f, "\\%c", c);
    else if (c < 0x20) std::fprintf(f, "\\u%04x", c);
    else std::fputc(c, f);
  }
  std::fputc('"', f);
}

void put_number(std::FILE* f, double x) {
  if (std::isnan(x)) std::fputs("NaN", f);
  else if (std::isinf(x)) std::fputs(x > 0 ? "Infinity" : "-Infinity", f);
  else std::fprintf(f, "%.17g", x);
}

void put_matrix(std::FILE* f, const Eigen::MatrixXd& m) {
  std::fputc('[', f);
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    if (i) std::fputc(',', f);
    put_number(f, m.data()[i]);
  }
  std::fputc(']', f);
}

const char* name_of(Predicate p) {
  switch (p) {
    case Predicate::absolute: return "abs";
    case Predicate::relative: return "rel";
    case Predicate::matrix: return "matrix";
    case Predicate::less: return "<";
    case Predicate::less_equal: return "<=";
    case Predicate::greater: return ">";
    case Predicate::greater_equal: return ">=";
  }
  return "?";
}

}  // namespace

bool open_observations(const std::string& path) {
  Stream& s = stream();
  if (s.file) std::fclose(s.file);
  s.file = std::fopen(path.c_str(), "w");
  return s.file != nullptr;
}

void withhold_expected(bool on) { stream().withhold = on; }
bool expected_withheld() { return stream().withhold; }

void start_observed_test(const std::string& name) {
  stream().test = name;
  stream().seen.clear();
}

void observe(const Observation& o) {
  Stream& s = stream();
  if (!s.file) return;
  std::FILE* f = s.file;
  std::fputs("{\"test\": ", f);
  put_string(f, s.test);
  std::fputs(", \"check\": ", f);
  put_string(f, o.check);
  std::fprintf(f, ", \"n\": %d, \"predicate\": \"%s\", \"rows\": %ld, \"cols\": %ld",
               ++s.seen[o.check], name_of(o.predicate), static_cast<long>(o.got.rows()),
               static_cast<long>(o.got.cols()));
  std::fputs(", \"expected\": ", f);
  if (s.withhold && !o.relation) std::fputs("[]", f);
  else put_matrix(f, o.expected);
  std::fprintf(f, ", \"expected_rows\": %ld, \"got\": ", static_cast<long>(o.expected.rows()));
  put_matrix(f, o.got);
  std::fputs(", \"tol\": ", f);
  put_number(f, o.tol);
  std::fputs(", \"floor\": ", f);
  put_number(f, o.floor);
  std::fputs(", \"hint\": ", f);
  put_string(f, o.hint);
  std::fprintf(f, ", \"passed\": %s, \"relation\": %s}\n", o.passed ? "true" : "false",
               o.relation ? "true" : "false");
  std::fflush(f);  // a crash later in the test must not lose what was observed
}

}  // namespace wb::test
