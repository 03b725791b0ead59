#include "wb/mode_stability.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wb {

double spectral_radius(Integrator integrator, const Oscillator& o, double h) {
  const Eigen::Matrix2d S = step_matrix(integrator, o, h);
  const double tr = S.trace(), det = S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0);
  const double disc = tr * tr - 4 * det;
  if (disc < 0) return std::sqrt(std::abs(det));  // complex pair: |lambda|^2 = det
  const double r = std::sqrt(disc);
  return std::max(std::abs(tr + r), std::abs(tr - r)) / 2;
}

double stable_step_of_mode(Integrator integrator, const Oscillator& o, double h_max) {
  // Undamped, forward Euler and Heun grow at every h > 0 (|R(iz)|^2 = 1 + z^2, 1 + z^4/4):
  // exactly, though below h ~ 1e-8 / w the growth is lost in rounding.
  if (o.alpha == 0 && (integrator == Integrator::forward_euler || integrator == Integrator::heun))
    return 0;
  const auto stable = [&](double h) { return spectral_radius(integrator, o, h) <= 1 + 1e-12; };
  if (stable(h_max)) return h_max;
  // The smallest step worth testing: far below any stability limit of the mode.
  const double h_min = 1e-9 / std::sqrt(o.w2);
  if (!stable(h_min)) return 0;
  return bisect_largest_stable(stable, h_min, h_max, 1e-12);
}

double bisect_largest_stable(const std::function<bool(double)>& stable, double lo, double hi,
                             double rel_tol) {
  if (!(0 < lo && lo < hi) || !stable(lo) || stable(hi))
    throw std::invalid_argument("bisect_largest_stable: [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "] does not bracket the stability limit "
                                "(it needs 0 < lo < hi, stable at lo and unstable at hi)");
  while (hi - lo > rel_tol * lo) {
    const double mid = std::sqrt(lo * hi) > lo && std::sqrt(lo * hi) < hi && hi > 4 * lo
                           ? std::sqrt(lo * hi)  // geometric steps while the bracket is wide
                           : (lo + hi) / 2;
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace wb
