// Private to sim/: the linear systems of the implicit step (the unknowns' slots, the values
// of A = (1 + dt alpha) M - dt^2 K written through indices found once, for LDL^T and for CG),
// which the solver paths (solver_paths.h) and the energy safeguard own.
#pragma once

#include "fast_kernels.h"

#include <Eigen/SparseCholesky>

#include <utility>
#include <vector>

namespace wb::sim::detail {

// ---------------------------------------------------------------------------------------------
// Slots: the unknowns of one solver, gather and scatter
// ---------------------------------------------------------------------------------------------

// The unknowns of one solver and the vectors of its step.
struct Slots {
  Unknowns u;
  std::vector<double> mslot;  // (1 + dt alpha) m of each slot's vertex
  Eigen::VectorXd b, x;

  void init_slots(Unknowns unknowns, const Eigen::VectorXd& m, double mass_factor) {
    u = std::move(unknowns);
    mslot.resize(static_cast<std::size_t>(u.slots()));
    for (int p = 0; p < u.slots(); ++p)
      mslot[static_cast<std::size_t>(p)] = mass_factor * m[u.vertex_of_slot[static_cast<std::size_t>(p)]];
    b = Eigen::VectorXd::Zero(u.size());
    x = Eigen::VectorXd::Zero(u.size());
  }

  // b = M v + dt f in the slots' order; x = v, CG's initial guess (its warm start).
  void gather(const Eigen::VectorXd& m3, const Eigen::VectorXd& v, const Eigen::VectorXd& f,
              double dt) {
    for (int p = 0; p < u.slots(); ++p) {
      const int i = 3 * u.vertex_of_slot[static_cast<std::size_t>(p)];
      for (int c = 0; c < 3; ++c) {
        b[3 * p + c] = m3[i + c] * v[i + c] + dt * f[i + c];
        x[3 * p + c] = v[i + c];
      }
    }
  }

  // v+ = x at the free coordinates, q+ = q + dt v+ (the pinned ones never move).
  void scatter(Eigen::VectorXd& q, Eigen::VectorXd& v, double dt) const {
    for (int p = 0; p < u.slots(); ++p) {
      const int i = 3 * u.vertex_of_slot[static_cast<std::size_t>(p)];
      for (int c = 0; c < 3; ++c) {
        v[i + c] = x[3 * p + c];
        q[i + c] += dt * x[3 * p + c];
      }
    }
  }

  // The step with a factorisation F of A in the slots' order: gather, x = A^-1 b, scatter.
  template <typename Factorisation>
  void solve(const Factorisation& F, const Eigen::VectorXd& m3, const Eigen::VectorXd& f,
             Eigen::VectorXd& q, Eigen::VectorXd& v, double dt) {
    gather(m3, v, f, dt);
    x = F.solve(b);
    scatter(q, v, dt);
  }
  // |b - A x| / |b|, given A x.
  double relative_residual(const Eigen::VectorXd& Ax) const { return (b - Ax).norm() / b.norm(); }
};

// ---------------------------------------------------------------------------------------------
// Assembly through the indices found once, for LDL^T and for CG
// ---------------------------------------------------------------------------------------------

// f += spring forces at q; A = (1 + dt alpha) M - dt^2 K over the slots, through the indices
// found once: each spring's H goes to its two diagonal blocks (+dt^2 H) and, when both ends are
// free, to its own off-diagonal block (-dt^2 H). The same sums as chapter 6's triplets.
// `diag(p)` and `offdiag(j, H)` write the values into one storage or the other.
template <typename DiagInit, typename DiagAdd, typename Offdiag, typename DiagDone>
inline void assemble_springs(const SpringSet& s, const Unknowns& u, Hessian kind, double dt2,
                             const double* q, double* f, DiagInit&& init, DiagAdd&& add,
                             Offdiag&& off, DiagDone&& done) {
  for (int p = 0; p < u.slots(); ++p) init(p);
  const int* slot = u.slot_of_vertex.data();
  for (int j = 0; j < s.size(); ++j) {
    double fa[3], H[6];
    spring_force_and_hessian(s, j, q, kind, fa, H);
    const int a = s.a[static_cast<std::size_t>(j)], b = s.b[static_cast<std::size_t>(j)];
    for (int c = 0; c < 3; ++c) f[3 * a + c] += fa[c], f[3 * b + c] -= fa[c];
    for (double& h : H) h *= dt2;
    const int pa = slot[a], pb = slot[b];
    if (pa >= 0) add(pa, H);
    if (pb >= 0) add(pb, H);
    if (pa >= 0 && pb >= 0) off(j, H);
  }
  for (int p = 0; p < u.slots(); ++p) done(p);
}

// LDL^T's system: AMD-ordered slots, the upper triangle.
struct LdlSystem : Slots {
  UpperCsc B;
  std::vector<double> D6;  // diagonal blocks, 6 numbers per slot

  void init(const SpringSet& springs, Unknowns unknowns, const Eigen::VectorXd& m, double mass_factor) {
    init_slots(std::move(unknowns), m, mass_factor);
    B = UpperCsc(springs, u);
    D6.assign(static_cast<std::size_t>(6 * u.slots()), 0.0);
  }
  void assemble(const SpringSet& s, Hessian kind, double dt2, const double* q, double* f) {
    double* val = B.A.valuePtr();
    double* D = D6.data();
    assemble_springs(
        s, u, kind, dt2, q, f,
        [&](int p) {
          double* d = D + 6 * p;
          d[0] = d[3] = d[5] = mslot[static_cast<std::size_t>(p)];
          d[1] = d[2] = d[4] = 0;
        },
        [&](int p, const double* H) {
          for (int i = 0; i < 6; ++i) D[6 * p + i] += H[i];
        },
        [&](int j, const double* H) {
          const int* o = B.offdiag.data() + 9 * j;
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) val[o[3 * r + c]] = -H[sym6(r, c)];
        },
        [&](int p) {
          for (int i = 0; i < 6; ++i) val[B.diag[static_cast<std::size_t>(6 * p + i)]] = D[6 * p + i];
        });
  }
  // A(p, p) += c I (after assemble): an anchor's dt^2 k I
  void add_diagonal(int p, double c) {
    double* val = B.A.valuePtr();
    for (int i : {0, 3, 5}) val[B.diag[static_cast<std::size_t>(6 * p + i)]] += c;
  }
};

// CG's system: natural slots, 3x3 blocks.
struct CgSystem : Slots {
  BlockCsr B;

  void init(const SpringSet& springs, Unknowns unknowns, const Eigen::VectorXd& m, double mass_factor) {
    init_slots(std::move(unknowns), m, mass_factor);
    B = BlockCsr(springs, u);
  }
  void assemble(const SpringSet& s, Hessian kind, double dt2, const double* q, double* f) {
    double* val = B.val.data();
    const int* start = B.row_start.data();
    assemble_springs(
        s, u, kind, dt2, q, f,
        [&](int p) {
          double* d = val + 9 * start[p];
          const double m = mslot[static_cast<std::size_t>(p)];
          d[0] = d[4] = d[8] = m;
          d[1] = d[2] = d[3] = d[5] = d[6] = d[7] = 0;
        },
        [&](int p, const double* H) {
          double* d = val + 9 * start[p];
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) d[3 * r + c] += H[sym6(r, c)];
        },
        [&](int j, const double* H) {
          double* o = val + 9 * B.spring_block[static_cast<std::size_t>(j)];
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) o[3 * r + c] = -H[sym6(r, c)];
        },
        [](int) {});
  }
  // A(p, p) += c I (after assemble): an anchor's dt^2 k I
  void add_diagonal(int p, double c) {
    double* d = B.val.data() + 9 * B.row_start[static_cast<std::size_t>(p)];
    d[0] += c, d[4] += c, d[8] += c;
  }
};

// The anchors: their forces into f, and their dt^2 k I into the diagonal block of each free
// anchored vertex (its slot p in the system's unknowns).
template <typename System>
void add_anchors(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q, Eigen::VectorXd& f,
                 System& system, double dt2) {
  add_anchor_forces(anchors, q, f);
  for (const Anchor& a : anchors) {
    const int p = system.u.slot_of_vertex[static_cast<std::size_t>(a.vertex)];
    if (p >= 0) system.add_diagonal(p, dt2 * a.k);
  }
}

// ---------------------------------------------------------------------------------------------
// LDL^T on a pre-ordered upper triangle
// ---------------------------------------------------------------------------------------------

// Eigen's SimplicialLDLT on a matrix whose unknowns are already in a fill-reducing order and
// stored as the upper triangle: analyzePattern (elimination tree, column counts) runs once;
// refactorise() runs the numeric factorisation on A itself (no copy, no permutation).
class OrderedLDLT
    : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> {
 public:
  void refactorise(const Eigen::SparseMatrix<double>& upper) { factorize_preordered<true>(upper); }
  /// D, without the copy vectorD() makes (the step loop allocates nothing).
  const Eigen::VectorXd& pivots() const { return m_diag; }
};

}  // namespace wb::sim::detail
