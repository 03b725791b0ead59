// What every benchmark program shares: its options (--quick, --out DIR), timing on a shared,
// noisy machine (cases measured side by side in interleaved rounds, the minimum over rounds
// kept, the median printed beside it), CSV files and Markdown tables.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace wb::bench {

struct Options {
  bool quick = false;
  std::string out = "bench/out";
  int rounds = 5;  ///< repeats of every timing (quick: 2)
};
/// Parses --quick, --out DIR, --rounds N; prints usage and exits on anything else.
Options parse_options(int argc, char** argv, const char* program, const char* what);

using Clock = std::chrono::steady_clock;
inline double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

/// A deadline for the current run (the calibration runs of work-precision set one, so that a
/// method taking far too long gives up instead of stalling the benchmark); none by default.
inline Clock::time_point run_deadline = Clock::time_point::max();
/// True once past run_deadline (checked every 256 calls through `calls`).
inline bool past_deadline(unsigned long& calls) {
  return (++calls & 255) == 0 && run_deadline != Clock::time_point::max() && Clock::now() > run_deadline;
}

/// Runs f once and returns its wall time in seconds.
template <typename F>
double time_once(F&& f) {
  const auto t0 = Clock::now();
  f();
  return seconds(Clock::now() - t0);
}

/// One thing to time. run() does the whole measured work once (it may repeat an inner loop
/// `inner` times to be long enough to time: the times reported are divided by it).
struct Case {
  std::string name;
  std::function<void()> run;
  double inner = 1;
  std::vector<double> samples;  ///< seconds per inner unit, one per round
  double min() const;
  double median() const;
};

/// Interleaved rounds: in each round every case runs once, in an order rotated from round to
/// round, so that a burst of load on the shared machine hits every case alike. Each case
/// first runs once untimed (warm-up: caches, page faults, lazy set-up).
void run_rounds(std::vector<Case>& cases, int rounds, bool warm_up = true);

/// The machine's load average (1 minute) from /proc/loadavg, or -1.
double load_average();
/// "2.31 on 2 cores": the load average and the core count, for a report's text.
std::string machine_load();

/// A CSV file in the output folder: out/<name>.csv, one header line.
class Csv {
 public:
  Csv(const Options& options, const std::string& name, const std::vector<std::string>& header);
  Csv& operator<<(const std::string& field);
  Csv& operator<<(double value);
  Csv& operator<<(long value);
  Csv& operator<<(int value) { return *this << static_cast<long>(value); }
  void end_row();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string line_;
  std::vector<std::string> rows_;
  void flush() const;
};

/// A Markdown table, also printed to the terminal aligned.
class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  std::string markdown() const;
  void print() const;
  bool empty() const { return rows_.empty(); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// A benchmark's section of bench/out/summary.md: out/<name>.md, written by the program and
/// gathered by `./workbook bench`. Text is printed to the terminal too.
class Report {
 public:
  Report(const Options& options, const std::string& name, const std::string& title);
  ~Report();
  void text(const std::string& paragraph);
  void table(const Table& t);

 private:
  std::string path_, body_;
};

/// "1.23e-05", "0.0123", "12.3": `digits` significant digits.
std::string num(double x, int digits = 3);
/// A time in s as "12.3 us", "4.56 ms", "1.23 s".
std::string duration(double seconds);
/// A ratio as "3.2x".
std::string ratio(double x);

}  // namespace wb::bench
