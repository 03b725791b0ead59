// The test problems as first-order systems y' = F(y) for the external integrators (GSL,
// Boost.Odeint), with the SAME force code the workbook's fast path uses (wb/sim/springs.h).
//
// A mesh problem keeps the whole state y = (q, v), 6n numbers, pinned vertices included: their
// inverse mass is 0, so their slope is 0 and they never move. Every integrator thus sees the
// same vector and the same F, and no one pays for packing the free coordinates.
#pragma once

#include "wb/sim/simulator.h"
#include "wb/sim/springs.h"

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace wb::bench {

/// The 1D spring m q'' = -k q: y = (q, v).
struct SpringProblem {
  double m = 1, k = 1;  // k/m = 1 as in the article
  double w2() const { return k / m; }
  std::size_t dim() const { return 2; }
  void deriv(const double* y, double* dydt) const {
    dydt[0] = y[1];
    dydt[1] = -w2() * y[0];
  }
  /// dF/dy, row-major dim x dim.
  void jacobian(const double* /*y*/, double* J) const {
    J[0] = 0, J[1] = 1, J[2] = -w2(), J[3] = 0;
  }
  double energy(const double* y) const { return 0.5 * m * y[1] * y[1] + 0.5 * k * y[0] * y[0]; }
  double kinetic(const double* y) const { return 0.5 * m * y[1] * y[1]; }
};

/// A mass-spring scene: y = (q, v), 6n numbers; F = (v, M^-1 (f_springs(q) + M g)), zero at
/// the pinned coordinates.
class MeshProblem {
 public:
  explicit MeshProblem(const sim::Setup& scene) : scene_(scene), springs_(scene.mesh) {
    sim::CoordinateMasses per(scene);
    n3_ = per.m.size();
    m3_ = std::move(per.m), w3_ = std::move(per.w), g3_ = std::move(per.g);
  }
  std::size_t dim() const { return static_cast<std::size_t>(2 * n3_); }
  const sim::Setup& scene() const { return scene_; }

  void deriv(const double* y, double* dydt) const {
    const double* q = y;
    const double* v = y + n3_;
    double* a = dydt + n3_;
    for (Eigen::Index i = 0; i < n3_; ++i) dydt[i] = v[i], a[i] = 0;
    sim::add_spring_forces(springs_, q, a);
    for (Eigen::Index i = 0; i < n3_; ++i) a[i] = w3_[i] * a[i] + g3_[i];
  }
  /// dF/dy = [0 I; M^-1 K 0], row-major (dim x dim, dense: what GSL's msbdf/bsimp and odeint's
  /// rosenbrock4 take), K = -d2V/dq2 from the exact spring Hessians, zero rows when pinned.
  void jacobian(const double* y, double* J) const {
    const std::size_t d = dim();
    const auto N = static_cast<std::size_t>(n3_);
    std::fill(J, J + d * d, 0.0);
    for (std::size_t i = 0; i < N; ++i) J[i * d + N + i] = 1;
    const sim::SpringSet& s = springs_;
    for (int j = 0; j < s.size(); ++j) {
      double fa[3], H[6];
      sim::spring_force_and_hessian(s, j, y, sim::Hessian::exact, fa, H);
      const std::size_t ends[2] = {3 * static_cast<std::size_t>(s.a[static_cast<std::size_t>(j)]),
                                   3 * static_cast<std::size_t>(s.b[static_cast<std::size_t>(j)])};
      for (int x = 0; x < 2; ++x)
        for (int z = 0; z < 2; ++z) {
          const double sign = x == z ? -1.0 : 1.0;  // K_aa = -H, K_ab = +H
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
              const std::size_t row = ends[x] + static_cast<std::size_t>(r);
              J[(N + row) * d + ends[z] + static_cast<std::size_t>(c)] +=
                  w3_[static_cast<Eigen::Index>(row)] * sign * H[sym(r, c)];
            }
        }
    }
  }
  double energy(const double* y) const {
    const Eigen::Map<const Eigen::VectorXd> q(y, n3_), v(y + n3_, n3_);
    return sim::energy(scene_, springs_, q, v).total();
  }
  double kinetic(const double* y) const {
    const Eigen::Map<const Eigen::VectorXd> v(y + n3_, n3_);
    return 0.5 * m3_.dot(v.cwiseAbs2());
  }

 private:
  static constexpr int sym(int r, int c) { return sim::sym6(r, c); }
  sim::Setup scene_;
  sim::SpringSet springs_;
  Eigen::Index n3_ = 0;
  Eigen::VectorXd w3_, g3_, m3_;
};

}  // namespace wb::bench
