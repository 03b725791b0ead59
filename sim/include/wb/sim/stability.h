// Linear stability of the integrators: the theory a measurement is compared with, and the
// bisection that measures a largest stable step.
#pragma once

#include "wb/sim/oscillator.h"
#include "wb/sim/simulator.h"

#include <functional>

namespace wb::sim {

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

}  // namespace wb::sim
