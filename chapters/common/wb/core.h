// The workbook's shared vocabulary: Eigen types, the "not implemented" signal of a skeleton,
// argument checks, and the error a diverging simulation raises.
// Students are given this file whole; nothing here is an exercise.
#pragma once

#include <Eigen/Core>

#include <stdexcept>
#include <string>

namespace wb {

using Eigen::Matrix2d;
using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Thrown by every skeleton function until the student writes it. The message names the
/// function and the file to edit, e.g.
///   "spring_force is not implemented yet: write it in chapters/01_spring_1d/spring_force.cpp"
class NotImplemented : public std::logic_error {
 public:
  NotImplemented(const std::string& function, const std::string& file);
  const std::string& function() const { return function_; }

 private:
  std::string function_;
};

/// A simulation whose state became non-finite or grew past a bound. It says at which step it
/// happened and, where the caller knows one, the largest stable time step (0: none is stable,
/// as for forward Euler without damping; infinity: no bound is known).
class Diverged : public std::runtime_error {
 public:
  Diverged(const std::string& method, long step, double dt, double stable_dt_bound);
  long step() const { return step_; }
  double stable_dt_bound() const { return stable_dt_bound_; }

 protected:
  /// A divergence its thrower explains in its own words (no stable step bound).
  Diverged(const std::string& message, long step);

 private:
  long step_;
  double stable_dt_bound_;
};

/// The workbook's one divergence rule, wb::StepDriver's (every kernel set) and wb::integrate's:
/// a run has diverged after a step whose state is not finite, or whose kinetic energy
/// T = 1/2 v^T M v passes T_max = growth * max(|E_0|, 1 J), E_0 the total energy of the state
/// the run started from.
struct DivergenceRule {
  static constexpr double kDefaultGrowth = 1e12;
  double growth = kDefaultGrowth;  ///< > 0 and finite (checked by kinetic_limit)

  /// T_max of a run that started with total energy E_0. Throws std::invalid_argument unless
  /// growth is > 0 and finite.
  double kinetic_limit(double E_0) const;
  /// Whether a step that left a state (finite or not) with kinetic energy T has diverged.
  static bool diverged(bool finite, double T, double T_max) { return !finite || !(T <= T_max); }
};

// Argument checks. Each throws std::invalid_argument with a message naming the argument,
// the value received and what was expected, e.g. "mass m must be > 0 (got -1)".
void require_positive(const char* name, double value);
void require_non_negative(const char* name, double value);
void require_finite(const char* name, double value);
void require_finite(const char* name, const Eigen::Ref<const VectorXd>& values);
void require_index(const char* name, long index, long size);
void require_size(const char* name, long size, long expected);

}  // namespace wb

/// The body of an exercise the student has not written yet.
#define WB_NOT_IMPLEMENTED() throw ::wb::NotImplemented(__func__, __FILE__)
