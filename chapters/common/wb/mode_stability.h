// The linear stability of one mode, shared by every driver (wb/step_driver.h) and by the
// stress tests: the 1D spring q'' = -w^2 q - alpha q' (chapters 1-4, with optional
// mass-proportional damping), each integrator's step on it as a scalar function, its 2x2 step
// matrix, and the largest stable step that follows. Given code.
#pragma once

#include "wb/scene.h"

#include <Eigen/Core>

#include <functional>

namespace wb {

struct Oscillator {
  double w2;          ///< w^2 = k/m > 0
  double alpha = 0;   ///< damping rate >= 0
  double accel(double q, double v) const { return -w2 * q - alpha * v; }
};

/// One step of `integrator` on the oscillator, y = (q, v) in place. linearly_implicit is
/// backward Euler here (the force is linear, so the linearisation is exact; chapter 3 eq. 3.8).
inline void oscillator_step(Integrator integrator, const Oscillator& o, double h, double& q,
                            double& v) {
  switch (integrator) {
    case Integrator::forward_euler: {
      const double a = o.accel(q, v);
      q += h * v;
      v += h * a;
      return;
    }
    case Integrator::symplectic_euler:
      v += h * o.accel(q, v);
      q += h * v;
      return;
    case Integrator::linearly_implicit:
    case Integrator::backward_euler:
      v = (v - h * o.w2 * q) / (1 + h * o.alpha + h * h * o.w2);
      q += h * v;
      return;
    case Integrator::heun: {
      const double a1 = o.accel(q, v);
      const double qt = q + h * v, vt = v + h * a1;
      const double a2 = o.accel(qt, vt);
      q += h / 2 * (v + vt);
      v += h / 2 * (a1 + a2);
      return;
    }
    case Integrator::rk4: {
      const double a1 = o.accel(q, v);
      const double q2 = q + h / 2 * v, v2 = v + h / 2 * a1;
      const double a2 = o.accel(q2, v2);
      const double q3 = q + h / 2 * v2, v3 = v + h / 2 * a2;
      const double a3 = o.accel(q3, v3);
      const double q4 = q + h * v3, v4 = v + h * a3;
      const double a4 = o.accel(q4, v4);
      q += h / 6 * (v + 2 * v2 + 2 * v3 + v4);
      v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      return;
    }
  }
}

/// The step matrix S of `integrator` at step h: y+ = S y, y = (q, v). Found by stepping the
/// two unit vectors once, so it is exactly the scalar step's map.
inline Eigen::Matrix2d step_matrix(Integrator integrator, const Oscillator& o, double h) {
  Eigen::Matrix2d S;
  for (int c = 0; c < 2; ++c) {
    double q = c == 0 ? 1 : 0, v = c == 1 ? 1 : 0;
    oscillator_step(integrator, o, h, q, v);
    S(0, c) = q;
    S(1, c) = v;
  }
  return S;
}

/// The spectral radius of the integrator's step matrix on q'' = -w^2 q - alpha q' at step h
/// (from the 2x2 matrix's trace and determinant).
double spectral_radius(Integrator integrator, const Oscillator& o, double h);

/// Theory: the largest h with spectral radius <= 1 on the oscillator (bisection on the
/// closed-form radius to relative 1e-12), searched in (0, h_max]. 0 when no h > 0 is stable
/// (forward Euler and Heun without damping), h_max when every h up to h_max is.
double stable_step_of_mode(Integrator integrator, const Oscillator& o, double h_max);

/// Measurement: the largest x in [lo, hi] with stable(x) true, assuming a single switch from
/// stable to unstable in between, by bisection until hi - lo <= rel_tol * lo. Throws
/// std::invalid_argument unless stable(lo) is true and stable(hi) false (a bracket that misses
/// the limit would otherwise read as lo or hi).
double bisect_largest_stable(const std::function<bool(double)>& stable, double lo, double hi,
                             double rel_tol);

}  // namespace wb
