#include "wb/core.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace wb {
namespace {

// "/home/x/workbook/chapters/01_spring_1d/force.cpp" -> "chapters/01_spring_1d/force.cpp"
std::string relative_to_workbook(const std::string& file) {
  for (const char* top : {"chapters/", "solutions/", "tests/"}) {
    const auto at = file.rfind(top);
    if (at != std::string::npos) return file.substr(at);
  }
  return file;
}

std::string number(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

// A bound to 6 significant digits: it is an estimate (a bisection, an eigenvalue iteration),
// and its last digits would only say so.
std::string bound_digits(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

[[noreturn]] void invalid(const char* name, const std::string& what, const std::string& got) {
  throw std::invalid_argument(std::string(name) + " " + what + " (got " + got + ")");
}

}  // namespace

NotImplemented::NotImplemented(const std::string& function, const std::string& file)
    : std::logic_error(function + " is not implemented yet: write it in " +
                       relative_to_workbook(file)),
      function_(function) {}

Diverged::Diverged(const std::string& method, long step, double dt, double stable_dt_bound)
    : std::runtime_error(
          method + " diverged at step " + std::to_string(step) + " with dt = " + number(dt) +
          (stable_dt_bound == 0
               ? std::string("; no time step is stable for this method on this problem (it gains "
                             "energy at every dt on an undamped oscillation): use symplectic "
                             "Euler, RK4 or an implicit step")
           : std::isfinite(stable_dt_bound)
               ? "; its stable step bound for this problem is dt < " + bound_digits(stable_dt_bound)
               : std::string("; this method has no stable step bound for this problem"))),
      step_(step),
      stable_dt_bound_(stable_dt_bound) {}

Diverged::Diverged(const std::string& message, long step)
    : std::runtime_error(message),
      step_(step),
      stable_dt_bound_(std::numeric_limits<double>::infinity()) {}

double DivergenceRule::kinetic_limit(double E_0) const {
  require_positive("divergence rule's energy growth", growth);
  return growth * std::max(std::abs(E_0), 1.0);
}

void require_finite(const char* name, double value) {
  if (!std::isfinite(value)) invalid(name, "must be a finite number", number(value));
}

void require_positive(const char* name, double value) {
  require_finite(name, value);
  if (!(value > 0)) invalid(name, "must be > 0", number(value));
}

void require_non_negative(const char* name, double value) {
  require_finite(name, value);
  if (value < 0) invalid(name, "must be >= 0", number(value));
}

void require_finite(const char* name, const Eigen::Ref<const VectorXd>& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      invalid(name, "must be finite everywhere", "entry " + std::to_string(i) + " = " +
                                                     number(values[i]));
}

void require_index(const char* name, long index, long size) {
  if (index < 0 || index >= size)
    invalid(name, "must be an index in [0, " + std::to_string(size) + ")", std::to_string(index));
}

void require_size(const char* name, long size, long expected) {
  if (size != expected)
    invalid(name, "must have size " + std::to_string(expected), std::to_string(size));
}

}  // namespace wb
