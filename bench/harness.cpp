#include "harness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace wb::bench {

Options parse_options(int argc, char** argv, const char* program, const char* what) {
  Options o;
  bool rounds_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      o.quick = true;
    } else if (a == "--out" && i + 1 < argc) {
      o.out = argv[++i];
    } else if (a == "--rounds" && i + 1 < argc) {
      o.rounds = std::max(1, std::atoi(argv[++i]));
      rounds_given = true;
    } else {
      std::cerr << "usage: " << program << " [--quick] [--out DIR] [--rounds N]\n  " << what << "\n";
      std::exit(a == "--help" || a == "-h" ? 0 : 2);
    }
  }
  if (o.quick && !rounds_given) o.rounds = 2;
  std::filesystem::create_directories(o.out);
  return o;
}

double Case::min() const {
  return samples.empty() ? std::numeric_limits<double>::quiet_NaN()
                         : *std::min_element(samples.begin(), samples.end());
}

double Case::median() const {
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> s = samples;
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  return n % 2 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
}

void run_rounds(std::vector<Case>& cases, int rounds, bool warm_up) {
  if (warm_up)
    for (Case& c : cases) c.run();
  const std::size_t n = cases.size();
  for (int r = 0; r < rounds; ++r)
    for (std::size_t i = 0; i < n; ++i) {
      Case& c = cases[(i + static_cast<std::size_t>(r)) % n];
      c.samples.push_back(time_once(c.run) / c.inner);
    }
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double x = -1;
  if (in) in >> x;
  return x;
}

std::string machine_load() {
  return num(load_average()) + " on " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

Csv::Csv(const Options& options, const std::string& name, const std::vector<std::string>& header)
    : path_((std::filesystem::path(options.out) / (name + ".csv")).string()) {
  for (std::size_t i = 0; i < header.size(); ++i) line_ += (i ? "," : "") + header[i];
  end_row();
}

Csv& Csv::operator<<(const std::string& field) {
  if (!line_.empty()) line_ += ",";
  const bool quote = field.find_first_of(",\"") != std::string::npos;
  if (!quote) {
    line_ += field;
  } else {
    line_ += '"';
    for (char c : field) line_ += c == '"' ? std::string("\"\"") : std::string(1, c);
    line_ += '"';
  }
  return *this;
}

Csv& Csv::operator<<(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", value);
  if (!line_.empty()) line_ += ",";
  line_ += buf;
  return *this;
}

Csv& Csv::operator<<(long value) {
  if (!line_.empty()) line_ += ",";
  line_ += std::to_string(value);
  return *this;
}

void Csv::end_row() {
  rows_.push_back(line_);
  line_.clear();
  flush();  // rewritten whole each row: a crash leaves a valid file
}

void Csv::flush() const {
  std::ofstream out(path_);
  if (!out) throw std::runtime_error("cannot write " + path_);
  for (const auto& r : rows_) out << r << '\n';
}

std::string Table::markdown() const {
  std::ostringstream out;
  const auto line = [&](const std::vector<std::string>& cells) {
    out << "|";
    for (const auto& c : cells) out << " " << c << " |";
    out << "\n";
  };
  line(header_);
  out << "|";
  for (std::size_t i = 0; i < header_.size(); ++i) out << (i ? "---:|" : "---|");
  out << "\n";
  for (const auto& r : rows_) line(r);
  return out.str();
}

void Table::print() const {
  std::vector<std::size_t> width(header_.size(), 0);
  const auto measure = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size() && i < width.size(); ++i)
      width[i] = std::max(width[i], cells[i].size());
  };
  measure(header_);
  for (const auto& r : rows_) measure(r);
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string s;
    for (std::size_t i = 0; i < width.size(); ++i) {
      const std::string c = i < cells.size() ? cells[i] : "";
      const std::string pad(width[i] - c.size(), ' ');
      s += (i ? "  " : "") + (i ? pad + c : c + pad);
    }
    std::cout << s << "\n";
  };
  line(header_);
  std::size_t total = 0;
  for (auto w : width) total += w + 2;
  std::cout << std::string(total, '-') << "\n";
  for (const auto& r : rows_) line(r);
  std::cout << std::endl;
}

Report::Report(const Options& options, const std::string& name, const std::string& title)
    : path_((std::filesystem::path(options.out) / (name + ".md")).string()) {
  body_ = "## " + title + "\n\n";
  std::cout << "\n=== " << title << " ===\n\n";
}

Report::~Report() {
  std::ofstream out(path_);
  if (out) out << body_;
}

void Report::text(const std::string& paragraph) {
  body_ += paragraph + "\n\n";
  std::cout << paragraph << "\n\n";
}

void Report::table(const Table& t) {
  body_ += t.markdown() + "\n";
  t.print();
}

std::string num(double x, int digits) {
  if (std::isnan(x)) return "-";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const double ax = std::abs(x);
  if (ax != 0 && (ax < 1e-3 || ax >= 1e6))
    std::snprintf(buf, sizeof buf, "%.*e", std::max(0, digits - 1), x);
  else
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string duration(double s) {
  if (std::isnan(s)) return "-";
  if (s < 1e-6) return num(s * 1e9) + " ns";
  if (s < 1e-3) return num(s * 1e6) + " us";
  if (s < 1) return num(s * 1e3) + " ms";
  return num(s) + " s";
}

std::string ratio(double x) { return std::isnan(x) ? "-" : num(x, 3) + "x"; }

}  // namespace wb::bench
