// MUTANT explicit_rk_step.stops_at_the_first_zero -- a row's stage sum ends at its first zero
// entry (j < i && a(i, j) != 0 as the loop condition) instead of skipping that one term:
// classical RK4's third and fourth stages lose their a(2, 1) kappa_2 and a(3, 2) kappa_3.
#include "runge_kutta.h"

namespace wb {
void explicit_rk_step(const ButcherTableau& tab, const Dynamics& d, double dt, State& y,
                      Workspace& w) {
  const int s = tab.stages();
  for (int i = 0; i < s; ++i) {
    w.ytilde.q = y.q;
    w.ytilde.v = y.v;
    for (int j = 0; j < i && tab.a(i, j) != 0; ++j)
      add_scaled(w.ytilde, dt * tab.a(i, j), w.kappa[j], w.ytilde);
    slope(d, w.ytilde, w.kappa[i]);
  }
  for (int i = 0; i < s; ++i) add_scaled(y, dt * tab.b[i], w.kappa[i], y);
}
}  // namespace wb
