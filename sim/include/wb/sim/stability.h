// Linear stability of the integrators: the theory a measurement is compared with, and the
// bisection that measures a largest stable step.
#pragma once

#include "wb/mode_stability.h"
#include "wb/sim/oscillator.h"
#include "wb/sim/simulator.h"

#include <functional>

namespace wb::sim {

/// The theory (spectral radius, the largest stable step of a mode) and the bisection that
/// measures one live in wb/mode_stability.h, beside the drivers that use them.
using wb::bisect_largest_stable;
using wb::spectral_radius;
using wb::stable_step_of_mode;

}  // namespace wb::sim
