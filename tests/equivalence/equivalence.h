// Random differential testing, for the mutation score of `./workbook verify --repairs`: one
// program per chapter calls one exercise function on `count` random inputs of its valid input
// classes (a fixed seed, so every run draws the same inputs) and prints one line per call:
//   out <every number of the result> | in <the input, for a person>
// The repair search's chunk object (copies of a reference file, each with one generated edit;
// tools/workbook/repair/batch.py) is linked first, so WB_REPAIR_VARIANT=k makes the program call
// copy k. A generated mutant that passes every public test is equivalent to the reference only
// when its lines equal copy 0's on every input (tools/workbook/repair/evaluate.py compares).
//
// The calls of one run follow each other in one process with different inputs, so a copy that
// keeps a value between calls (a static) differs too.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace wb::equivalence {

/// The random inputs: every draw comes from one seeded generator.
class Draw {
 public:
  explicit Draw(unsigned long seed) : gen_(seed) {}

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen_); }
  /// A number of magnitude in [a, b] and either sign (both sides of each sign change).
  double either_sign(double a, double b) { return coin() ? uniform(a, b) : -uniform(a, b); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(gen_); }
  bool coin() { return integer(0, 1) == 1; }

  Eigen::VectorXd vector(Eigen::Index n, double a, double b) {
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i) x[i] = uniform(a, b);
    return x;
  }
  Eigen::Vector3d point(double r) { return Eigen::Vector3d(uniform(-r, r), uniform(-r, r), uniform(-r, r)); }
  /// The items in a random order (Fisher-Yates with this generator: the same on every run).
  template <typename T>
  void shuffle(std::vector<T>& items) {
    for (std::size_t i = items.size(); i > 1; --i)
      std::swap(items[i - 1], items[static_cast<std::size_t>(integer(0, static_cast<int>(i) - 1))]);
  }

 private:
  std::mt19937_64 gen_;
};

/// The numbers of a result, printed to 17 digits (the comparison decides what agrees).
class Numbers {
 public:
  Numbers& operator<<(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, " %.17g", x);
    text_ += buf;
    return *this;
  }
  template <typename Derived>
  Numbers& operator<<(const Eigen::DenseBase<Derived>& a) {
    *this << static_cast<double>(a.rows()) << static_cast<double>(a.cols());
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      for (Eigen::Index i = 0; i < a.rows(); ++i) *this << static_cast<double>(a(i, j));
    return *this;
  }
  Numbers& operator<<(const Eigen::SparseMatrix<double>& A) {
    return *this << Eigen::MatrixXd(A);
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/// One call of an exercise on fresh random inputs: writes what it gave to `in` and the result
/// to `out`.
using Case = std::function<void(Draw& draw, std::ostream& in, Numbers& out)>;

inline std::map<std::string, Case>& registry() {
  static std::map<std::string, Case> cases;
  return cases;
}

struct Register {
  Register(const char* exercise, Case c) { registry()[exercise] = std::move(c); }
};

/// "a b c" of a vector's entries, for the input column.
template <typename Derived>
std::string text(const Eigen::DenseBase<Derived>& a) {
  std::ostringstream s;
  s.precision(6);
  s << "[";
  for (Eigen::Index i = 0; i < a.size(); ++i) s << (i ? " " : "") << a(i);
  s << "]";
  return s.str();
}

/// equivalence_NN --list | --exercise NAME [--seed S] [--count N]
inline int run(int argc, char** argv) {
  std::string exercise;
  unsigned long seed = 1;
  int count = 200;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") {
      for (const auto& [name, c] : registry()) std::cout << name << "\n";
      return 0;
    }
    if (i + 1 < argc && a == "--exercise") exercise = argv[++i];
    else if (i + 1 < argc && a == "--seed") seed = std::strtoul(argv[++i], nullptr, 10);
    else if (i + 1 < argc && a == "--count") count = std::atoi(argv[++i]);
  }
  const auto found = registry().find(exercise);
  if (found == registry().end()) {
    std::cerr << "equivalence: no random inputs for exercise '" << exercise << "' (--list)\n";
    return 2;
  }
  Draw draw(seed);
  for (int call = 0; call < count; ++call) {
    std::ostringstream in;
    Numbers out;
    try {
      found->second(draw, in, out);
      std::cout << "out" << out.text();
    } catch (const std::exception&) {
      std::cout << "out throws";
    }
    std::cout << " | in " << in.str() << "\n";
  }
  return 0;
}

}  // namespace wb::equivalence
