// MUTANT explicit_rk_step.first_mass_for_all -- the slopes written by hand with the
// acceleration f / d.m[0]: every force divided by the first mass (right on one degree of
// freedom, wrong as soon as the masses differ).
#include "runge_kutta.h"

namespace wb {
void explicit_rk_step(const ButcherTableau& tab, const Dynamics& d, double dt, State& y,
                      Workspace& w) {
  const int s = tab.stages();
  for (int i = 0; i < s; ++i) {
    w.ytilde.q = y.q;
    w.ytilde.v = y.v;
    for (int j = 0; j < i; ++j) add_scaled(w.ytilde, dt * tab.a(i, j), w.kappa[j], w.ytilde);
    d.f(w.ytilde.q, w.ytilde.v, w.f);
    w.kappa[i].q = w.ytilde.v;
    w.kappa[i].v = w.f / d.m[0];
  }
  for (int i = 0; i < s; ++i) add_scaled(y, dt * tab.b[i], w.kappa[i], y);
}
}  // namespace wb
