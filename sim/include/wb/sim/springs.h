// The inner loops of a mass-spring system on raw arrays: spring forces, spring energy and the
// 3x3 block of a spring's Hessian. The same math as chapter 5 (eq. 5.4-5.6) and chapter 6
// (eq. 6.4, 6.5), written once so that every integrator of the benchmarks (the workbook's fast
// path, GSL, Boost.Odeint) calls the SAME force code: a ratio of run times then compares
// integrators, not force kernels.
//
// Positions are q = (x_0, y_0, z_0, x_1, ...) as in chapter 6; spring j joins a[j] and b[j].
#pragma once

#include "wb/mesh.h"
#include "wb/scene.h"

#include <Eigen/Core>

#include <cmath>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace wb::sim {

/// The springs of a mesh as plain arrays (structure of arrays). Rest lengths may be 0 here
/// (a zero-rest-length spring is linear: f = -k (x_a - x_b)), as in wb::Mesh.
struct SpringSet {
  std::vector<int> a, b;     ///< end points
  std::vector<double> l0;    ///< rest lengths, >= 0
  std::vector<double> k;     ///< stiffnesses, > 0

  SpringSet() = default;
  explicit SpringSet(const Mesh& mesh);
  int size() const { return static_cast<int>(a.size()); }
  /// True when every rest length is 0: then the forces are linear in q and K is constant.
  bool linear() const;
};

/// Which Hessian a spring contributes to K (chapter 5's H = k (u u^T + (1 - l0/l)(I - u u^T))):
/// the scene's own option (wb/scene.h), exact or projected (1 - l0/l clamped at 0).
using wb::Hessian;

/// f += the spring forces at q (eq. 6.4): f_a -= k (l - l0) u, f_b += k (l - l0) u.
///
/// Two passes over blocks of springs, the same arithmetic as the one-loop form
///   d = x_b - x_a, l = |d|, c = k (l - l0) / l, f_a += c d, f_b -= c d
/// (bit for bit: each spring's c d is computed with the same operations, and the second pass
/// adds them in spring order). The first pass computes c d of two springs at once (SSE2, part of
/// every x86-64 CPU: the square root and the division, the slowest operations, on two lanes);
/// it only reads q, so it has no dependency between springs. The second pass adds the forces
/// to the end points, one spring after the other, as the one-loop form does.
inline void add_spring_forces(const SpringSet& s, const double* q, double* f) {
  constexpr int block = 32;
  alignas(16) double Fx[block], Fy[block], Fz[block];  // c d of the block's springs
  const int n = s.size();
  const int* A = s.a.data();
  const int* B = s.b.data();
  const double* K = s.k.data();
  const double* L0 = s.l0.data();
  for (int j0 = 0; j0 < n; j0 += block) {
    const int m = n - j0 < block ? n - j0 : block;
    int i = 0;
#if defined(__SSE2__)
    const auto pair = [](const double* p0, const double* p1) { return _mm_loadh_pd(_mm_load_sd(p0), p1); };
    for (; i + 2 <= m; i += 2) {
      const int j = j0 + i;
      const double *a0 = q + 3 * A[j], *a1 = q + 3 * A[j + 1];
      const double *b0 = q + 3 * B[j], *b1 = q + 3 * B[j + 1];
      const __m128d dx = _mm_sub_pd(pair(b0, b1), pair(a0, a1));
      const __m128d dy = _mm_sub_pd(pair(b0 + 1, b1 + 1), pair(a0 + 1, a1 + 1));
      const __m128d dz = _mm_sub_pd(pair(b0 + 2, b1 + 2), pair(a0 + 2, a1 + 2));
      const __m128d l = _mm_sqrt_pd(
          _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz)));
      const __m128d c = _mm_div_pd(_mm_mul_pd(_mm_loadu_pd(K + j), _mm_sub_pd(l, _mm_loadu_pd(L0 + j))), l);
      _mm_store_pd(Fx + i, _mm_mul_pd(c, dx));
      _mm_store_pd(Fy + i, _mm_mul_pd(c, dy));
      _mm_store_pd(Fz + i, _mm_mul_pd(c, dz));
    }
#endif
    for (; i < m; ++i) {
      const int j = j0 + i, a = 3 * A[j], b = 3 * B[j];
      const double dx = q[b] - q[a], dy = q[b + 1] - q[a + 1], dz = q[b + 2] - q[a + 2];
      const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double c = K[j] * (l - L0[j]) / l;  // k (l - l0) / l: the force along dx
      Fx[i] = c * dx, Fy[i] = c * dy, Fz[i] = c * dz;
    }
    for (i = 0; i < m; ++i) {
      double* fa = f + 3 * A[j0 + i];
      double* fb = f + 3 * B[j0 + i];
      fa[0] += Fx[i], fa[1] += Fy[i], fa[2] += Fz[i];
      fb[0] -= Fx[i], fb[1] -= Fy[i], fb[2] -= Fz[i];
    }
  }
}

/// f += the forces of zero-rest-length springs: f_a += k (x_b - x_a). No square root: the
/// same value as add_spring_forces with l0 = 0 (k (l - 0) / l = k), without the division.
inline void add_linear_spring_forces(const SpringSet& s, const double* q, double* f) {
  const int n = s.size();
  for (int j = 0; j < n; ++j) {
    const int a = 3 * s.a[j], b = 3 * s.b[j];
    const double k = s.k[j];
    for (int c = 0; c < 3; ++c) {
      const double fc = k * (q[b + c] - q[a + c]);
      f[a + c] += fc;
      f[b + c] -= fc;
    }
  }
}

/// sum_j k_j/2 (l_j - l0_j)^2                                                     (eq. 5.4)
inline double spring_energy(const SpringSet& s, const double* q) {
  double V = 0;
  for (int j = 0; j < s.size(); ++j) {
    const int a = 3 * s.a[j], b = 3 * s.b[j];
    const double dx = q[b] - q[a], dy = q[b + 1] - q[a + 1], dz = q[b + 2] - q[a + 2];
    const double e = std::sqrt(dx * dx + dy * dy + dz * dz) - s.l0[j];
    V += 0.5 * s.k[j] * e * e;
  }
  return V;
}

/// Spring j's force on its end a (its end b gets minus it), and the 3x3 block H of its
/// Hessian d2V/dq2 = [H -H; -H H] (eq. 5.6), in one pass: K_aa = K_bb = -H, K_ab = K_ba = H.
/// H is symmetric; it is written as 6 numbers (xx, xy, xz, yy, yz, zz).
inline void spring_force_and_hessian(const SpringSet& s, int j, const double* q, Hessian kind,
                                     double force_a[3], double H[6]) {
  const int a = 3 * s.a[j], b = 3 * s.b[j];
  const double d[3] = {q[b] - q[a], q[b + 1] - q[a + 1], q[b + 2] - q[a + 2]};
  const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double k = s.k[j], l0 = s.l0[j];
  const double c = k * (l - l0) / l;
  for (int i = 0; i < 3; ++i) force_a[i] = c * d[i];
  double t = 1 - l0 / l;                   // the transverse factor (1 - l0/l)
  if (kind == Hessian::projected && t < 0) t = 0;
  // H = k (u u^T + t (I - u u^T)) = k t I + k (1 - t) d d^T / l^2
  const double kt = k * t, kl = k * (1 - t) / (l * l);
  H[0] = kt + kl * d[0] * d[0];
  H[1] = kl * d[0] * d[1];
  H[2] = kl * d[0] * d[2];
  H[3] = kt + kl * d[1] * d[1];
  H[4] = kl * d[1] * d[2];
  H[5] = kt + kl * d[2] * d[2];
}

}  // namespace wb::sim
