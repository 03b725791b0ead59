// RK4 in its Runge-Kutta-Nystrom form, fused into four passes over the coordinates, compiled
// for SSE2 and for AVX (chosen at run time).
#include "fast_kernels.h"

#include <type_traits>

namespace wb::sim {

namespace {

// ---------------------------------------------------------------------------------------------
// The four passes
// ---------------------------------------------------------------------------------------------
// The four passes of rk4_nystrom_step over the n coordinates, each after a force evaluation f:
// a = w f (+ g), f = 0, then that stage's own update. Restrict parameters (the arrays are
// separate) let GCC vectorise them; gravity is a template parameter so that Skips::zero_gravity
// leaves out its term without a test per coordinate.
#if defined(__GNUC__)
// always inlined, so that the AVX variant below compiles them for AVX
#define WB_PASS_INLINE [[gnu::always_inline]] inline
#else
#define WB_PASS_INLINE inline
#endif

template <bool gravity>
inline double acceleration(const double* w, const double* g, const double* f, Eigen::Index i) {
  if constexpr (gravity) return w[i] * f[i] + g[i];
  return w[i] * f[i];
}

// a1 = M^-1 f(q) (+ g); qt = q + h/2 v
template <bool gravity>
WB_PASS_INLINE void nystrom_pass1(Eigen::Index n, double h, const double* __restrict w,
                                  const double* __restrict g, double* __restrict f,
                                  const double* __restrict q, const double* __restrict v,
                                  double* __restrict a1, double* __restrict qt) {
  for (Eigen::Index i = 0; i < n; ++i) {
    a1[i] = acceleration<gravity>(w, g, f, i);
    f[i] = 0;
    qt[i] = q[i] + (h / 2) * v[i];
  }
}

// a2 = M^-1 f(qt) (+ g); qt = q + h/2 v + h^2/4 a1
template <bool gravity>
WB_PASS_INLINE void nystrom_pass2(Eigen::Index n, double h, const double* __restrict w,
                                  const double* __restrict g, double* __restrict f,
                                  const double* __restrict a1, double* __restrict a2,
                                  double* __restrict qt) {
  const double hh4 = h * h / 4;
  for (Eigen::Index i = 0; i < n; ++i) {
    a2[i] = acceleration<gravity>(w, g, f, i);
    f[i] = 0;
    qt[i] += hh4 * a1[i];
  }
}

// a3 = M^-1 f(qt) (+ g); qt = q + h v + h^2/2 a2
template <bool gravity>
WB_PASS_INLINE void nystrom_pass3(Eigen::Index n, double h, const double* __restrict w,
                                  const double* __restrict g, double* __restrict f,
                                  const double* __restrict q, const double* __restrict v,
                                  const double* __restrict a2, double* __restrict a3,
                                  double* __restrict qt) {
  const double hh2 = h * h / 2;
  for (Eigen::Index i = 0; i < n; ++i) {
    a3[i] = acceleration<gravity>(w, g, f, i);
    f[i] = 0;
    qt[i] = q[i] + h * v[i] + hh2 * a2[i];
  }
}

// a4 = M^-1 f(qt) (+ g); q += h v + h^2/6 (a1 + a2 + a3); v += h/6 (a1 + 2 a2 + 2 a3 + a4)
template <bool gravity>
WB_PASS_INLINE void nystrom_pass4(Eigen::Index n, double h, const double* __restrict w,
                                  const double* __restrict g, double* __restrict f,
                                  const double* __restrict a1, const double* __restrict a2,
                                  const double* __restrict a3, double* __restrict q,
                                  double* __restrict v) {
  const double hh6 = h * h / 6;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a4 = acceleration<gravity>(w, g, f, i);
    f[i] = 0;
    q[i] += h * v[i] + hh6 * (a1[i] + a2[i] + a3[i]);
    v[i] += (h / 6) * (a1[i] + 2 * a2[i] + 2 * a3[i] + a4);
  }
}

// ---------------------------------------------------------------------------------------------
// The whole step, and its AVX variant
// ---------------------------------------------------------------------------------------------

// The whole step: 4 force evaluations, each followed by its pass.
#define WB_RK4_NYSTROM_BODY                                              \
  forces(q, f);                                                          \
  nystrom_pass1<gravity>(n, h, w, g, f, q, v, a1, qt);                   \
  forces(qt, f);                                                         \
  nystrom_pass2<gravity>(n, h, w, g, f, a1, a2, qt);                     \
  forces(qt, f);                                                         \
  nystrom_pass3<gravity>(n, h, w, g, f, q, v, a2, a3, qt);               \
  forces(qt, f);                                                         \
  nystrom_pass4<gravity>(n, h, w, g, f, a1, a2, a3, q, v);

template <bool gravity, typename Forces>
void rk4_nystrom(Eigen::Index n, double h, const double* w, const double* g, double* f, double* q,
                 double* v, double* qt, double* a1, double* a2, double* a3, Forces&& forces) {
  WB_RK4_NYSTROM_BODY
}

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX__)
// The same step compiled for AVX too (4 doubles per instruction instead of SSE2's 2), chosen at
// run time when the CPU has it, so the build stays for any x86-64 (no -march flag). The
// operations are the same IEEE ones in the same order (no FMA: a * b + c stays two roundings),
// so both versions give the same numbers. The force kernel it calls is the same SSE2 code as
// everyone's (add_spring_forces, measured equally fast compiled either way): only the passes,
// the integrator's own arithmetic, gain from the wider vectors.
#define WB_SIM_AVX_DISPATCH 1
template <bool gravity, typename Forces>
__attribute__((target("avx"))) void rk4_nystrom_avx(Eigen::Index n, double h, const double* w,
                                                    const double* g, double* f, double* q,
                                                    double* v, double* qt, double* a1, double* a2,
                                                    double* a3, Forces&& forces) {
  WB_RK4_NYSTROM_BODY
}
bool cpu_has_avx() {
  static const bool avx = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx") != 0;
  }();
  return avx;
}
#endif
#undef WB_RK4_NYSTROM_BODY

}  // namespace

// ---------------------------------------------------------------------------------------------
// FastKernels::rk4_nystrom_step: the dispatch
// ---------------------------------------------------------------------------------------------

// RK4 in its Runge-Kutta-Nystrom form (eq. 4.3 with a force independent of v, as the branch of
// whole_step below), each stage's vector arithmetic in ONE pass over the coordinates: the
// pass after a force evaluation turns f into a_i = M^-1 f + g, zeroes f for the next
// evaluation and writes the next stage position; the last one updates q and v from a_1..a_4.
// No temporaries, no separate zeroing, inverse-mass or gravity passes: 12 arrays written per
// step (the driver's divergence test then reads v once). f_ is zero on entry and on exit.
void FastKernels::rk4_nystrom_step(Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const SpringSet& springs = springs_;
  const auto linear = [&springs](const double* x, double* f) { add_linear_spring_forces(springs, x, f); };
  const auto nonlinear = [&springs](const double* x, double* f) { add_spring_forces(springs, x, f); };
  const auto run = [&](auto gravity, const auto& forces) {
    constexpr bool G = decltype(gravity)::value;
#ifdef WB_SIM_AVX_DISPATCH
    if (cpu_has_avx())
      return rk4_nystrom_avx<G>(q.size(), setup_.dt, w3_.data(), g3_.data(), f_.data(),
                                q.data(), v.data(), qt_.data(), a1_.data(), a2_.data(), a3_.data(),
                                forces);
#endif
    return rk4_nystrom<G>(q.size(), setup_.dt, w3_.data(), g3_.data(), f_.data(),
                          q.data(), v.data(), qt_.data(), a1_.data(), a2_.data(), a3_.data(), forces);
  };
  if (gravity_term_ && linear_) run(std::true_type{}, linear);
  else if (gravity_term_) run(std::true_type{}, nonlinear);
  else if (linear_) run(std::false_type{}, linear);
  else run(std::false_type{}, nonlinear);
}

}  // namespace wb::sim
