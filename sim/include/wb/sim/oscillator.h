// The 1D spring q'' = -w^2 q - alpha q' (chapters 1-4, with optional mass-proportional
// damping): each integrator's step as a scalar function, its step matrix, and tight loops.
//
// A linear scene needs no integrator at run time: one step of any of these methods is a fixed
// 2x2 matrix S acting on y = (q, v) (the same math, computed once), so N steps are N products
// y <- S y. exact_propagator() is the exact flow over h (chapter 1's q(t) and v(t), eq. 1.7 of
// chapters/01_spring_1d/README.md, as a map). Here y is ordered (q, v); chapter 2 stacks it as
// (v, q).
#pragma once

#include "wb/mode_stability.h"
#include "wb/sim/simulator.h"

#include <Eigen/Core>

#include <cmath>

namespace wb::sim {

/// The oscillator, one integrator's step on it and its step matrix live in wb/mode_stability.h
/// (the drivers' stable step bound uses them too).
using wb::Oscillator;
using wb::oscillator_step;
using wb::step_matrix;

/// The exact flow of the undamped spring over h: q(t+h) = q cos wh + v/w sin wh, ...
inline Eigen::Matrix2d exact_propagator(double w, double h) {
  const double c = std::cos(w * h), s = std::sin(w * h);
  Eigen::Matrix2d S;
  S << c, s / w, -w * s, c;
  return S;
}

/// y <- S^N y: the linear scene's whole step loop (2 multiply-adds per coordinate a step).
inline void apply_step_map(const Eigen::Matrix2d& S, double& q, double& v, long N) {
  const double s00 = S(0, 0), s01 = S(0, 1), s10 = S(1, 0), s11 = S(1, 1);
  double x = q, y = v;
  for (long n = 0; n < N; ++n) {
    const double xn = s00 * x + s01 * y;
    y = s10 * x + s11 * y;
    x = xn;
  }
  q = x, v = y;
}

/// N RK4 steps of the undamped spring, evaluating the force four times a step (the
/// Runge-Kutta-Nystrom form of RK4, identical to the classical one when the force does not
/// depend on v: the velocity stages are skipped, not approximated).
inline void rk4_loop(double w2, double h, double& q, double& v, long N) {
  const double h2 = h / 2, hh4 = h * h / 4, hh2 = h * h / 2, hh6 = h * h / 6, h6 = h / 6;
  double x = q, y = v;
  for (long n = 0; n < N; ++n) {
    const double a1 = -w2 * x;
    const double a2 = -w2 * (x + h2 * y);
    const double a3 = -w2 * (x + h2 * y + hh4 * a1);
    const double a4 = -w2 * (x + h * y + hh2 * a2);
    x += h * y + hh6 * (a1 + a2 + a3);
    y += h6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  q = x, v = y;
}

/// N symplectic Euler steps of the undamped spring (kick, drift).
inline void symplectic_euler_loop(double w2, double h, double& q, double& v, long N) {
  double x = q, y = v;
  const double hw2 = h * w2;
  for (long n = 0; n < N; ++n) {
    y -= hw2 * x;
    x += h * y;
  }
  q = x, v = y;
}

/// Symplectic Euler conserves the modified energy (m = 1 units, per unit mass)
///   E~ = 1/2 (v^2 + w^2 q^2 - h w^2 q v),
/// and the true energy E = 1/2 (v^2 + w^2 q^2) stays in the band
///   E~ / (1 + h w / 2) <= E <= E~ / (1 - h w / 2)   (for h w < 2).
inline double symplectic_modified_energy(double w2, double h, double q, double v) {
  return 0.5 * (v * v + w2 * q * q - h * w2 * q * v);
}

}  // namespace wb::sim
