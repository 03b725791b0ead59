// A student's heun_step written entry by entry, whose loop runs one past the end (i <= n). In a
// Release build it passes most tests; the sanitizer build must name the line (15).
#include "runge_kutta.h"

namespace wb {

void heun_step(const Dynamics& d, double dt, State& y, Workspace& w) {
  State& first = w.kappa[0];
  State& second = w.kappa[1];
  slope(d, y, first);
  add_scaled(y, dt, first, w.ytilde);
  slope(d, w.ytilde, second);
  const Eigen::Index n = y.q.size();
  for (Eigen::Index i = 0; i <= n; ++i) {
    y.q(i) = y.q(i) + 0.5 * dt * (first.q(i) + second.q(i));
    y.v(i) = y.v(i) + 0.5 * dt * (first.v(i) + second.v(i));
  }
}

}  // namespace wb
