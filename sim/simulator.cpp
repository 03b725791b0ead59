// The fast simulator (see simulator.h for the stages it skips and why the math is the same).
#include "wb/sim/simulator.h"

#include "wb/core.h"
#include "wb/sim/stability.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace wb::sim {

const char* name(Integrator integrator) {
  switch (integrator) {
    case Integrator::forward_euler: return "forward Euler";
    case Integrator::symplectic_euler: return "symplectic Euler";
    case Integrator::heun: return "Heun";
    case Integrator::rk4: return "RK4";
    case Integrator::linearly_implicit: return "linearly-implicit Euler";
  }
  return "?";
}

bool is_explicit(Integrator integrator) { return integrator != Integrator::linearly_implicit; }

const char* name(Solver solver) {
  switch (solver) {
    case Solver::ldlt: return "LDLT";
    case Solver::cg: return "CG";
    case Solver::automatic: return "automatic";
  }
  return "?";
}

SpringSet::SpringSet(const Mesh& mesh) {
  const auto n = static_cast<std::size_t>(mesh.springs());
  a.resize(n), b.resize(n), l0.resize(n), k.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto e = static_cast<Eigen::Index>(j);
    a[j] = mesh.E(e, 0), b[j] = mesh.E(e, 1), l0[j] = mesh.l0[e], k[j] = mesh.k[e];
  }
}

bool SpringSet::linear() const {
  return !l0.empty() && std::all_of(l0.begin(), l0.end(), [](double x) { return x == 0; });
}

SceneDesc::SceneDesc(const Mesh& mesh, const Eigen::VectorXi& pinned_, const Eigen::Vector3d& g_,
                     double dt_, Integrator integrator_)
    : springs(mesh), m(mesh.m), X(mesh.X), pinned(pinned_), g(g_), dt(dt_),
      integrator(integrator_) {}

SceneDesc::SceneDesc(const Scene& scene, Integrator integrator_)
    : SceneDesc(scene.mesh, scene.pinned, scene.g, scene.dt, integrator_) {
  damping = scene.damping;
  hessian = scene.hessian;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void validate(const SceneDesc& s) {
  const long n = static_cast<long>(s.m.size());
  if (s.X.rows() != n || s.X.cols() != 3)
    throw std::invalid_argument("scene: X must be #V x 3 with #V = m.size() (got " +
                                std::to_string(s.X.rows()) + " x " + std::to_string(s.X.cols()) +
                                " for " + std::to_string(n) + " masses)");
  require_finite("scene positions X", Eigen::Map<const Eigen::VectorXd>(s.X.data(), s.X.size()));
  for (long i = 0; i < n; ++i) require_positive("every vertex mass m[i]", s.m[i]);
  const SpringSet& sp = s.springs;
  if (sp.size() == 0) throw std::invalid_argument("scene: there are no springs");
  if (sp.b.size() != sp.a.size() || sp.l0.size() != sp.a.size() || sp.k.size() != sp.a.size())
    throw std::invalid_argument("scene: springs a, b, l0 and k must have the same length");
  for (int j = 0; j < sp.size(); ++j) {
    require_index("spring end a", sp.a[static_cast<std::size_t>(j)], n);
    require_index("spring end b", sp.b[static_cast<std::size_t>(j)], n);
    if (sp.a[static_cast<std::size_t>(j)] == sp.b[static_cast<std::size_t>(j)])
      throw std::invalid_argument("scene: spring " + std::to_string(j) + " joins a vertex to itself");
    require_non_negative("spring rest length l0", sp.l0[static_cast<std::size_t>(j)]);
    require_positive("spring stiffness k", sp.k[static_cast<std::size_t>(j)]);
  }
  // Two springs on one pair would share one entry of the LDL^T pattern (CG's blocks would not).
  std::vector<std::pair<int, int>> pairs;
  for (int j = 0; j < sp.size(); ++j)
    pairs.emplace_back(std::minmax(sp.a[static_cast<std::size_t>(j)], sp.b[static_cast<std::size_t>(j)]));
  std::sort(pairs.begin(), pairs.end());
  const auto twice = std::adjacent_find(pairs.begin(), pairs.end());
  if (twice != pairs.end())
    throw std::invalid_argument("scene: the spring between vertices " + std::to_string(twice->first) +
                                " and " + std::to_string(twice->second) + " is listed twice");
  validate_pins(n, s.pinned);
  require_finite("gravity g", Eigen::VectorXd(s.g));
  require_positive("time step dt", s.dt);
  require_non_negative("damping alpha", s.damping);
  require_positive("CG tolerance", s.cg_tolerance);
  require_positive("energy growth bound", s.energy_growth);
}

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
};

// f += spring forces at q; A = (1 + dt alpha) M - dt^2 K over the slots, through the indices
// found once: each spring's H goes to its two diagonal blocks (+dt^2 H) and, when both ends are
// free, to its own off-diagonal block (-dt^2 H). The same sums as chapter 6's triplets.
// `diag(p)` and `offdiag(j, H)` write the values into one storage or the other.
template <typename DiagInit, typename DiagAdd, typename Offdiag, typename DiagDone>
void assemble_springs(const SpringSet& s, const Unknowns& u, Hessian kind, double dt2,
                      const double* q, double* f, DiagInit&& init, DiagAdd&& add, Offdiag&& off,
                      DiagDone&& done) {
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
};

// Eigen's SimplicialLDLT on a matrix whose unknowns are already in a fill-reducing order and
// stored as the upper triangle: analyzePattern (elimination tree, column counts) runs once;
// refactorise() runs the numeric factorisation on A itself (no copy, no permutation).
class OrderedLDLT
    : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> {
 public:
  void refactorise(const Eigen::SparseMatrix<double>& upper) { factorize_preordered<true>(upper); }
};

}  // namespace

struct Simulator::Implicit {
  bool ldl_built = false, cg_built = false, generic = false;
  LdlSystem ldl;  // AMD-ordered slots, upper triangle: for LDL^T
  CgSystem cgs;   // natural slots, 3x3 blocks: for CG (and the K of explicit runs, skip off)
  OrderedLDLT ldlt;
  PreconditionedCG cg;
  bool constant = false;  // linear scene: A assembled and factorised once
  double residual = 0;    // CG's relative residual; -1: LDL^T's, computed on demand
  // The generic path (Skips::pattern off): LDL^T from triplets, setFromTriplets and a full
  // SimplicialLDLT::compute (ordering, analysis, factorisation) every step; CG with its block
  // pattern rebuilt every step.
  Slots natural;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> generic_ldlt;
  Eigen::SparseMatrix<double> generic_A;
  // automatic: the trial steps' best times (LDL^T, CG with the scene's preconditioner, CG with
  // the other one: block-Jacobi or multigrid), and which CG is in use
  PreconditionedCG cg_other;
  bool use_other = false;
  double trial[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
  bool cg_failed = false;  // automatic: CG met an indefinite matrix, LDL^T from then on
  PreconditionedCG& active_cg() { return use_other ? cg_other : cg; }
};

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

CoordinateMasses::CoordinateMasses(const SceneDesc& scene) {
  validate(scene);
  const Eigen::Index n = scene.m.size();
  m.resize(3 * n), w.resize(3 * n), g.resize(3 * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) m[3 * i + c] = scene.m[i], w[3 * i + c] = 1 / scene.m[i], g[3 * i + c] = scene.g[c];
  for (Eigen::Index p = 0; p < scene.pinned.size(); ++p)
    w.segment<3>(3 * scene.pinned[p]).setZero(), g.segment<3>(3 * scene.pinned[p]).setZero();
}

Simulator::Simulator(SceneDesc scene) : scene_(std::move(scene)) {
  CoordinateMasses per(scene_);  // validates the scene first
  m3_ = std::move(per.m), w3_ = std::move(per.w), g3_ = std::move(per.g);
  const int n = vertices();
  const Skips& skip = scene_.skips;
  q_ = flatten(scene_.X);
  v_ = Eigen::VectorXd::Zero(3 * n);
  mg3_ = m3_.cwiseProduct(g3_);
  gravity_term_ = !(skip.zero_gravity && scene_.g.isZero(0));
  damping_term_ = !(skip.zero_damping && scene_.damping == 0);
  linear_ = scene_.springs.linear();
  f_ = Eigen::VectorXd::Zero(3 * n);

  const bool implicit = !is_explicit(scene_.integrator);
  if (implicit && scene_.max_newton_iterations > 1) {
    if (scene_.solver != Solver::ldlt || !skip.pattern)
      throw std::invalid_argument("the energy safeguard (max_newton_iterations > 1) needs the LDLT "
                                  "solver with the pattern built once");
    for (Eigen::VectorXd* x : {&q_old_, &v_old_, &du_, &xt_}) x->setZero(3 * n);
  }
  if (!implicit) {
    for (Eigen::VectorXd* x : {&a1_, &qt_}) x->setZero(3 * n);
    if (scene_.integrator == Integrator::heun || scene_.integrator == Integrator::rk4) {
      a2_.setZero(3 * n);
      if (damping_term_) vt_.setZero(3 * n);
    }
    if (scene_.integrator == Integrator::rk4) a3_.setZero(3 * n), a4_.setZero(3 * n);
  }
  if (implicit || !skip.stiffness) {
    imp_ = std::make_unique<Implicit>();
    Implicit& s = *imp_;
    const double mass_factor = 1 + (implicit ? scene_.dt * scene_.damping : 0.0);
    // automatic also tries CG with the other preconditioner (block-Jacobi or multigrid)
    const auto other = scene_.preconditioner == PreconditionedCG::Preconditioner::multigrid
                           ? PreconditionedCG::Preconditioner::block_jacobi
                           : PreconditionedCG::Preconditioner::multigrid;
    solver_ = implicit ? (scene_.solver == Solver::automatic ? Solver::ldlt : scene_.solver)
                       : Solver::cg;
    if (implicit && !skip.pattern) {
      s.generic = true;
      s.natural.init_slots(natural_unknowns(n, scene_.pinned), scene_.m, mass_factor);
      if (scene_.solver != Solver::ldlt) {
        s.cgs.init_slots(s.natural.u, scene_.m, mass_factor);
        s.cg = PreconditionedCG(s.cgs.u.slots(), scene_.preconditioner);
        if (scene_.solver == Solver::automatic) s.cg_other = PreconditionedCG(s.cgs.u.slots(), other);
      }
    } else {
      const bool want_ldl = implicit && scene_.solver != Solver::cg;
      const bool want_cg = !implicit || scene_.solver != Solver::ldlt;
      if (want_ldl) {
        s.ldl.init(scene_.springs, amd_unknowns(n, scene_.pinned, scene_.springs), scene_.m,
                   mass_factor);
        s.ldlt.analyzePattern(s.ldl.B.A);  // symbolic analysis, once
        s.ldl_built = true;
      }
      if (want_cg) {
        s.cgs.init(scene_.springs, natural_unknowns(n, scene_.pinned), scene_.m, mass_factor);
        s.cg = PreconditionedCG(s.cgs.u.slots(), scene_.preconditioner);
        if (scene_.solver == Solver::automatic) s.cg_other = PreconditionedCG(s.cgs.u.slots(), other);
        s.cg_built = true;
      }
      if (implicit && linear_ && skip.constant_matrix) {
        // K is constant (zero rest lengths: every spring's H = k I), so A is too: assemble
        // and factorise it once; each step then only computes f and solves.
        const double dt2 = scene_.dt * scene_.dt;
        if (s.ldl_built) {
          s.ldl.assemble(scene_.springs, scene_.hessian, dt2, q_.data(), f_.data());
          s.ldlt.refactorise(s.ldl.B.A);
          if (s.ldlt.info() != Eigen::Success)
            throw std::runtime_error("the constant matrix M - dt^2 K could not be factorised");
        }
        if (s.cg_built) {
          s.cgs.assemble(scene_.springs, scene_.hessian, dt2, q_.data(), f_.data());
          s.cg.set_preconditioner(s.cgs.B);
          if (scene_.solver == Solver::automatic) s.cg_other.set_preconditioner(s.cgs.B);
        }
        s.constant = true;
      }
    }
  }
  set_state(q_, v_);
}

void Simulator::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  require_size("state q", q.size(), 3 * vertices());
  require_size("state v", v.size(), 3 * vertices());
  require_finite("state q", q);
  require_finite("state v", v);
  q_ = q;
  v_ = v;
  for (Eigen::Index i = 0; i < scene_.pinned.size(); ++i) v_.segment<3>(3 * scene_.pinned[i]).setZero();
  q_start_ = q_;
  energy_limit_ = scene_.energy_growth * std::max(std::abs(energy().total()), 1.0);
  stable_dt_ = omega_ = -1;
}

Energy energy(const SceneDesc& scene, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  Energy e;
  for (Eigen::Index i = 0; i < scene.m.size(); ++i) {
    e.T += 0.5 * scene.m[i] * v.segment<3>(3 * i).squaredNorm();
    e.V_gravity -= scene.m[i] * scene.g.dot(q.segment<3>(3 * i));
  }
  e.V_springs = spring_energy(scene.springs, q.data());
  return e;
}

Energy Simulator::energy() const { return sim::energy(scene_, q_, v_); }

// a = M^-1 f(q, v) at the free coordinates, 0 at the pinned ones (their inverse mass is 0).
void Simulator::accel(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& a) {
  if (gravity_term_)
    a = mg3_;  // the force of gravity, m g, to which the springs' forces add
  else
    a.setZero();
  if (imp_) {  // Skips::stiffness off: assemble K too, as code that always builds f and K does
    imp_->cgs.assemble(scene_.springs, scene_.hessian, scene_.dt * scene_.dt, q.data(), a.data());
  } else if (linear_) {
    add_linear_spring_forces(scene_.springs, q.data(), a.data());
  } else {
    add_spring_forces(scene_.springs, q.data(), a.data());
  }
  a = a.cwiseProduct(w3_);
  if (damping_term_) a -= scene_.damping * v;
}

namespace {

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

// a4 = M^-1 f(qt) (+ g); q += h v + h^2/6 (a1 + a2 + a3); v += h/6 (a1 + 2 a2 + 2 a3 + a4);
// returns T = 1/2 v^T M v
template <bool gravity>
WB_PASS_INLINE double nystrom_pass4(Eigen::Index n, double h, const double* __restrict w,
                                    const double* __restrict g, double* __restrict f,
                                    const double* __restrict m, const double* __restrict a1,
                                    const double* __restrict a2, const double* __restrict a3,
                                    double* __restrict q, double* __restrict v) {
  const double hh6 = h * h / 6;
  double T = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a4 = acceleration<gravity>(w, g, f, i);
    f[i] = 0;
    q[i] += h * v[i] + hh6 * (a1[i] + a2[i] + a3[i]);
    v[i] += (h / 6) * (a1[i] + 2 * a2[i] + 2 * a3[i] + a4);
  }
  // T in 4 partial sums: a single running sum is a chain of n dependent additions (without
  // -ffast-math the compiler keeps the order as written)
  double t[4] = {0, 0, 0, 0};
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4)
    for (int c = 0; c < 4; ++c) t[c] += m[i + c] * v[i + c] * v[i + c];
  for (; i < n; ++i) T += m[i] * v[i] * v[i];
  return 0.5 * (T + ((t[0] + t[1]) + (t[2] + t[3])));
}

// The whole step: 4 force evaluations, each followed by its pass.
#define WB_RK4_NYSTROM_BODY                                              \
  forces(q, f);                                                          \
  nystrom_pass1<gravity>(n, h, w, g, f, q, v, a1, qt);                   \
  forces(qt, f);                                                         \
  nystrom_pass2<gravity>(n, h, w, g, f, a1, a2, qt);                     \
  forces(qt, f);                                                         \
  nystrom_pass3<gravity>(n, h, w, g, f, q, v, a2, a3, qt);               \
  forces(qt, f);                                                         \
  return nystrom_pass4<gravity>(n, h, w, g, f, m, a1, a2, a3, q, v);

template <bool gravity, typename Forces>
double rk4_nystrom(Eigen::Index n, double h, const double* w, const double* g, const double* m,
                   double* f, double* q, double* v, double* qt, double* a1, double* a2, double* a3,
                   Forces&& forces) {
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
__attribute__((target("avx"))) double rk4_nystrom_avx(Eigen::Index n, double h, const double* w,
                                                      const double* g, const double* m, double* f,
                                                      double* q, double* v, double* qt, double* a1,
                                                      double* a2, double* a3, Forces&& forces) {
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

// RK4 in its Runge-Kutta-Nystrom form (eq. 4.3 with a force independent of v, as the branch of
// explicit_step below), each stage's vector arithmetic in ONE pass over the coordinates: the
// pass after a force evaluation turns f into a_i = M^-1 f + g, zeroes f for the next
// evaluation and writes the next stage position; the last one updates q and v from a_1..a_4
// and sums the kinetic energy for the divergence check. No temporaries, no separate zeroing,
// inverse-mass or gravity passes: 12 arrays written per step. Returns T = 1/2 v^T M v after
// the step. f_ is zero on entry and on exit.
double Simulator::rk4_nystrom_step() {
  const SpringSet& springs = scene_.springs;
  const auto linear = [&springs](const double* x, double* f) { add_linear_spring_forces(springs, x, f); };
  const auto nonlinear = [&springs](const double* x, double* f) { add_spring_forces(springs, x, f); };
  const auto run = [&](auto gravity, const auto& forces) {
    constexpr bool G = decltype(gravity)::value;
#ifdef WB_SIM_AVX_DISPATCH
    if (cpu_has_avx())
      return rk4_nystrom_avx<G>(q_.size(), scene_.dt, w3_.data(), g3_.data(), m3_.data(), f_.data(),
                                q_.data(), v_.data(), qt_.data(), a1_.data(), a2_.data(), a3_.data(),
                                forces);
#endif
    return rk4_nystrom<G>(q_.size(), scene_.dt, w3_.data(), g3_.data(), m3_.data(), f_.data(),
                          q_.data(), v_.data(), qt_.data(), a1_.data(), a2_.data(), a3_.data(), forces);
  };
  if (gravity_term_) return linear_ ? run(std::true_type{}, linear) : run(std::true_type{}, nonlinear);
  return linear_ ? run(std::false_type{}, linear) : run(std::false_type{}, nonlinear);
}

double Simulator::explicit_step() {
  const double h = scene_.dt;
  Eigen::VectorXd &q = q_, &v = v_;
  switch (scene_.integrator) {
    case Integrator::forward_euler:  // (eq. 3.4)
      accel(q, v, a1_);
      q += h * v;
      v += h * a1_;
      break;
    case Integrator::symplectic_euler:  // (eq. 3.11)
      accel(q, v, a1_);
      v += h * a1_;
      q += h * v;
      break;
    case Integrator::heun:  // (eq. 4.2)
      accel(q, v, a1_);
      qt_ = q + h * v;
      if (damping_term_) {
        vt_ = v + h * a1_;
        accel(qt_, vt_, a2_);
        q += (h / 2) * (v + vt_);
      } else {  // the force ignores v: the velocity stage v + h a1 is only needed in q+
        accel(qt_, v, a2_);
        q += h * v + (h * h / 2) * a1_;
      }
      v += (h / 2) * (a1_ + a2_);
      break;
    case Integrator::rk4:  // (eq. 4.3)
      if (damping_term_) {
        accel(q, v, a1_);
        qt_ = q + (h / 2) * v;
        vt_ = v + (h / 2) * a1_;                         // v2
        f_ = v + 2 * vt_;                               // the sum of the q-slopes so far
        accel(qt_, vt_, a2_);
        qt_ = q + (h / 2) * vt_;
        vt_ = v + (h / 2) * a2_;                         // v3
        f_ += 2 * vt_;
        accel(qt_, vt_, a3_);
        qt_ = q + h * vt_;
        vt_ = v + h * a3_;                               // v4
        f_ += vt_;
        accel(qt_, vt_, a4_);
        q += (h / 6) * f_;
      } else {
        // Runge-Kutta-Nystrom form: with a force independent of v, the stage velocities are
        // v + c h a_i, so the stage positions follow from q, v and the a_i directly. Without
        // the stiffness (Skips::stiffness on) this is rk4_nystrom_step, fused into 4 passes.
        if (!imp_) return rk4_nystrom_step();
        accel(q, v, a1_);
        qt_ = q + (h / 2) * v;
        accel(qt_, v, a2_);
        qt_ = q + (h / 2) * v + (h * h / 4) * a1_;
        accel(qt_, v, a3_);
        qt_ = q + h * v + (h * h / 2) * a2_;
        accel(qt_, v, a4_);
        q += h * v + (h * h / 6) * (a1_ + a2_ + a3_);
      }
      v += (h / 6) * (a1_ + 2 * a2_ + 2 * a3_ + a4_);
      break;
    case Integrator::linearly_implicit: break;
  }
  return kinetic();
}

void Simulator::implicit_step() {
  Implicit& s = *imp_;
  const double dt = scene_.dt, dt2 = dt * dt;
  const bool timed = scene_.time_phases;
  Clock::time_point t0 = timed ? Clock::now() : Clock::time_point{};
  const auto phase = [&](double& total) {
    if (!timed) return;
    const Clock::time_point t1 = Clock::now();
    total += std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
  };
  Solver solver = solver_;
  if (scene_.solver == Solver::automatic && steps_ < 9 && !s.cg_failed) {
    // the trial: 3 steps each of LDL^T, CG with the scene's preconditioner, CG with the other
    solver = steps_ < 3 ? Solver::ldlt : Solver::cg;
    s.use_other = steps_ >= 6;
    if (steps_ == 0 && s.cg_built && !s.constant) {
      // The multigrid hierarchy (its aggregates follow the coupling strengths it first sees,
      // and are kept) built from the first step's matrix, as for a scene that names it, rather
      // than at the trial's seventh step. (f_ is zeroed below: the forces assembled here go.)
      s.cgs.assemble(scene_.springs, scene_.hessian, dt2, q_.data(), f_.data());
      s.cg.prepare(s.cgs.B);
      s.cg_other.prepare(s.cgs.B);
    }
  }
  solver_ = solver;

  f_.setZero();
  if (s.generic) {
    // Skips::pattern off: the pattern is found again every step. LDL^T: what most course
    // code does (chapter 6's triplets, setFromTriplets, SimplicialLDLT::compute); CG: its
    // block pattern rebuilt (sorting every row) before the values are written.
    if (solver == Solver::ldlt) {
      std::vector<Eigen::Triplet<double>> T;
      T.reserve(static_cast<std::size_t>(36 * scene_.springs.size() + 3 * s.natural.u.slots()));
      for (int p = 0; p < s.natural.u.slots(); ++p)
        for (int c = 0; c < 3; ++c) T.emplace_back(3 * p + c, 3 * p + c, s.natural.mslot[static_cast<std::size_t>(p)]);
      for (int j = 0; j < scene_.springs.size(); ++j) {
        double fa[3], H[6];
        spring_force_and_hessian(scene_.springs, j, q_.data(), scene_.hessian, fa, H);
        const int a = scene_.springs.a[static_cast<std::size_t>(j)], b = scene_.springs.b[static_cast<std::size_t>(j)];
        for (int c = 0; c < 3; ++c) f_[3 * a + c] += fa[c], f_[3 * b + c] -= fa[c];
        const int ps[2] = {s.natural.u.slot_of_vertex[static_cast<std::size_t>(a)],
                           s.natural.u.slot_of_vertex[static_cast<std::size_t>(b)]};
        for (int x = 0; x < 2; ++x)
          for (int y = 0; y < 2; ++y) {
            if (ps[x] < 0 || ps[y] < 0) continue;
            const double scale = x == y ? dt2 : -dt2;
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) T.emplace_back(3 * ps[x] + r, 3 * ps[y] + c, scale * H[sym6(r, c)]);
          }
      }
      s.generic_A.resize(s.natural.u.size(), s.natural.u.size());
      s.generic_A.setFromTriplets(T.begin(), T.end());
    } else {
      s.cgs.B = BlockCsr(scene_.springs, s.cgs.u);
      s.cgs.assemble(scene_.springs, scene_.hessian, dt2, q_.data(), f_.data());
    }
    if (gravity_term_)
      f_ += mg3_;  // 0 at the pinned coordinates, which the solve never reads
    phase(times_.assembly);
    if (solver == Solver::ldlt) {
      s.generic_ldlt.compute(s.generic_A);  // ordering + symbolic + numeric, every step
      if (s.generic_ldlt.info() != Eigen::Success)
        throw std::runtime_error("linearly-implicit step: M - dt^2 K could not be factorised");
      phase(times_.factorisation);
      s.natural.gather(m3_, v_, f_, dt);
      s.natural.x = s.generic_ldlt.solve(s.natural.b);
      s.natural.scatter(q_, v_, dt);
      s.residual = -1;
    } else {
      s.active_cg().set_preconditioner(s.cgs.B);
      phase(times_.factorisation);
      s.cgs.gather(m3_, v_, f_, dt);
      const int it = s.active_cg().solve(s.cgs.B, s.cgs.b, s.cgs.x, scene_.cg_tolerance, scene_.cg_max_iterations);
      if (it < 0)
        throw std::runtime_error("linearly-implicit step: CG failed (M - dt^2 K is not positive "
                                 "definite, or no convergence)");
      times_.iterations += it;
      s.cgs.scatter(q_, v_, dt);
      s.residual = s.active_cg().relative_residual();
    }
    phase(times_.solve);
    return;
  }

  // 1. assembly: f and the values of A through the indices found once (or, for a linear
  //    scene, f only: A was factorised at construction).
  if (s.constant) {
    add_linear_spring_forces(scene_.springs, q_.data(), f_.data());
  } else if (solver == Solver::ldlt) {
    s.ldl.assemble(scene_.springs, scene_.hessian, dt2, q_.data(), f_.data());
  } else {
    s.cgs.assemble(scene_.springs, scene_.hessian, dt2, q_.data(), f_.data());
  }
  if (gravity_term_)
    f_ += mg3_;  // 0 at the pinned coordinates, which the solve never reads
  phase(times_.assembly);

  if (solver == Solver::ldlt) {
    // 2. numeric factorisation only (the ordering and analysis were done once)
    if (!s.constant) {
      s.ldlt.refactorise(s.ldl.B.A);
      if (s.ldlt.info() != Eigen::Success)
        throw std::runtime_error("linearly-implicit step: M - dt^2 K could not be factorised "
                                 "(a zero pivot)");
    }
    phase(times_.factorisation);
    // 3. solve, in the slots' order (the permutation and the reduction in one gather)
    s.ldl.gather(m3_, v_, f_, dt);
    s.ldl.x = s.ldlt.solve(s.ldl.b);
    s.ldl.scatter(q_, v_, dt);
    s.residual = -1;  // computed on demand by last_residual()
    phase(times_.solve);
  } else {
    PreconditionedCG& cg = s.active_cg();
    bool preconditioned = true;
    if (!s.constant) {
      try {
        cg.set_preconditioner(s.cgs.B);
      } catch (const std::runtime_error&) {  // multigrid's coarsest matrix is indefinite:
        preconditioned = false;               // handled below, as CG's own failure is
      }
    }
    phase(times_.factorisation);
    int it = -1;  // stays -1 when CG fails or could not be preconditioned
    if (preconditioned && s.cgs.u.identity() && scene_.skips.reduction) {
      // Nothing pinned: the unknowns are the coordinates, so CG runs on v itself (warm start
      // from v^t, the answer v^{t+1}); no gather, no scatter.
      s.cgs.b = m3_.cwiseProduct(v_) + dt * f_;
      s.cgs.x = v_;  // kept in case CG fails and the step is taken again
      it = cg.solve(s.cgs.B, s.cgs.b, v_, scene_.cg_tolerance, scene_.cg_max_iterations);
      if (it >= 0) q_ += dt * v_;
      else v_ = s.cgs.x;
    } else if (preconditioned) {
      s.cgs.gather(m3_, v_, f_, dt);
      it = cg.solve(s.cgs.B, s.cgs.b, s.cgs.x, scene_.cg_tolerance, scene_.cg_max_iterations);
      if (it >= 0) s.cgs.scatter(q_, v_, dt);
    }
    s.residual = cg.relative_residual();
    phase(times_.solve);
    if (it < 0) {
      // M - dt^2 K is not positive definite (with the exact Hessian, a compressed spring makes
      // it so) or CG did not converge: the automatic choice falls back to LDL^T for good.
      if (scene_.solver == Solver::automatic && s.ldl_built) {
        solver_ = Solver::ldlt;
        s.cg_failed = true;
        implicit_step();
        return;
      }
      throw std::runtime_error(
          "linearly-implicit step " + std::to_string(steps_ + 1) +
          ": CG failed (M - dt^2 K is not positive definite, or no convergence in " +
          std::to_string(scene_.cg_max_iterations) +
          " iterations); with compressed springs use Hessian::projected, or the LDLT solver");
    }
    times_.iterations += it;
  }
}

std::string Simulator::solver_description() const {
  if (!imp_ || is_explicit(scene_.integrator)) return "none";
  if (solver_ == Solver::ldlt) return "LDLT";
  using P = PreconditionedCG::Preconditioner;
  P p = scene_.preconditioner;
  if (imp_->use_other) p = p == P::multigrid ? P::block_jacobi : P::multigrid;
  return p == P::multigrid ? "CG, multigrid" : p == P::block_jacobi ? "CG, block-Jacobi" : "CG, Jacobi";
}

double Simulator::last_residual() const {
  if (!imp_) return 0;
  const Implicit& s = *imp_;
  if (s.residual >= 0) return s.residual;
  if (s.generic) {
    const Eigen::VectorXd r = s.natural.b - s.generic_A * s.natural.x;
    return r.norm() / s.natural.b.norm();
  }
  const Eigen::VectorXd r = s.ldl.b - s.ldl.B.A.selfadjointView<Eigen::Upper>() * s.ldl.x;
  return r.norm() / s.ldl.b.norm();
}

double Simulator::kinetic() const { return 0.5 * m3_.dot(v_.cwiseAbs2()); }

void Simulator::check_divergence(double T) {
  // T alone: a non-finite q makes the forces, hence v and T, non-finite too (q+ = q + dt v+).
  if (!(T <= energy_limit_))
    throw Diverged(name(scene_.integrator), steps_, scene_.dt, stable_dt_bound());
}

void Simulator::step() {
  double T = 0;  // the kinetic energy after the step
  if (is_explicit(scene_.integrator)) {
    T = explicit_step();
  } else {
    const bool trial = scene_.solver == Solver::automatic && steps_ < 9;
    const Clock::time_point t0 = trial ? Clock::now() : Clock::time_point{};
    const bool safeguard = scene_.max_newton_iterations > 1;
    const double before = safeguard ? energy().total() : 0.0;
    if (safeguard) q_old_ = q_, v_old_ = v_;
    implicit_step();
    if (safeguard) newton_safeguard(before);
    if (trial) {
      Implicit& s = *imp_;
      double& best = s.trial[steps_ / 3];
      best = std::min(best, since(t0));
      if (steps_ == 8) {  // keep the fastest (LDL^T when CG failed)
        const int pick = s.cg_failed ? 0 : static_cast<int>(std::min_element(s.trial, s.trial + 3) - s.trial);
        solver_ = pick == 0 ? Solver::ldlt : Solver::cg;
        s.use_other = pick == 2;
      }
    }
    T = kinetic();
  }
  ++steps_;
  ++times_.steps;
  check_divergence(T);
}

// Backward Euler's velocity u = v+ makes M (u - v) = dt f(q + dt u) - dt alpha M u; it is the
// minimiser of the incremental potential Phi(u) = c/2 u^T M u - u^T M v + V(q + dt u) / dt^2
// (c = 1 + dt alpha). The linearly-implicit step is Newton's first iteration from u = 0; each
// further one solves (c M - dt^2 K) du = M v + dt f(q + dt u) - c M u = -dt grad Phi (the same
// matrix, assembled at q + dt u), then halves the step until Phi decreases enough (Armijo).
void Simulator::newton_safeguard(double energy_before) {
  Implicit& s = *imp_;
  const double dt = scene_.dt, dt2 = dt * dt, c = 1 + dt * scene_.damping;
  const double tolerance = 1e-12 * std::max(1.0, std::abs(energy_before));
  const auto phi = [&](double t) {  // Phi(v_ + t du_), without temporaries
    double kinetic = 0, Vg = 0;
    for (Eigen::Index i = 0; i < q_.size(); ++i) {
      const double u = v_[i] + t * du_[i];
      xt_[i] = q_old_[i] + dt * u;
      kinetic += m3_[i] * u * (0.5 * c * u - v_old_[i]);
      Vg -= mg3_[i] * xt_[i];  // pinned vertices: constant, left out of both sides
    }
    return kinetic + (spring_energy(scene_.springs, xt_.data()) + Vg) / dt2;
  };
  for (int k = 1; k < scene_.max_newton_iterations; ++k) {
    if (energy().total() <= energy_before + tolerance) return;
    f_.setZero();
    s.ldl.assemble(scene_.springs, scene_.hessian, dt2, q_.data(), f_.data());
    if (gravity_term_) f_ += mg3_;
    s.ldlt.refactorise(s.ldl.B.A);
    if (s.ldlt.info() != Eigen::Success)
      throw std::runtime_error("Newton iteration: c M - dt^2 K could not be factorised");
    for (int p = 0; p < s.ldl.u.slots(); ++p) {  // b = -dt grad Phi at u = v_
      const int i = 3 * s.ldl.u.vertex_of_slot[static_cast<std::size_t>(p)];
      for (int e = 0; e < 3; ++e)
        s.ldl.b[3 * p + e] = m3_[i + e] * (v_old_[i + e] - c * v_[i + e]) + dt * f_[i + e];
    }
    s.ldl.x = s.ldlt.solve(s.ldl.b);
    du_.setZero();
    double slope = 0;  // -dt grad Phi . du
    for (int p = 0; p < s.ldl.u.slots(); ++p) {
      const int i = 3 * s.ldl.u.vertex_of_slot[static_cast<std::size_t>(p)];
      for (int e = 0; e < 3; ++e) {
        du_[i + e] = s.ldl.x[3 * p + e];
        slope += s.ldl.b[3 * p + e] * s.ldl.x[3 * p + e];
      }
    }
    const double phi0 = phi(0);
    double t = 1;
    while (t > 1.0 / 64 && phi(t) > phi0 - 1e-4 * t * slope / dt) t /= 2;
    v_ += t * du_;
    q_ = q_old_ + dt * v_;
    ++times_.newton;
  }
}

void Simulator::run(long steps) {
  for (long n = 0; n < steps; ++n) step();
}

double Simulator::max_frequency() const {
  if (omega_ >= 0) return omega_;
  // Lanczos on W^1/2 (d2V/dq2) W^1/2, W = M^-1 with 0 at the pinned coordinates: its largest
  // eigenvalue is omega_max^2 of the scene linearised at the start state.
  const Eigen::Index N = q_.size();
  const Eigen::VectorXd s = w3_.cwiseSqrt();
  const auto apply = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    const Eigen::VectorXd z = s.cwiseProduct(x);
    y.setZero(N);
    for (int j = 0; j < scene_.springs.size(); ++j) {
      double fa[3], H[6];
      spring_force_and_hessian(scene_.springs, j, q_start_.data(), scene_.hessian, fa, H);
      const int a = 3 * scene_.springs.a[static_cast<std::size_t>(j)];
      const int b = 3 * scene_.springs.b[static_cast<std::size_t>(j)];
      for (int r = 0; r < 3; ++r) {
        double Hd = 0;
        for (int c = 0; c < 3; ++c) Hd += H[sym6(r, c)] * (z[b + c] - z[a + c]);
        y[a + r] -= Hd;
        y[b + r] += Hd;
      }
    }
    y = s.cwiseProduct(y);
  };
  const int free = static_cast<int>((w3_.array() > 0).count());
  const int m = std::max(1, std::min(free, 120));
  Eigen::VectorXd x(N), y(N), x_prev = Eigen::VectorXd::Zero(N);
  for (Eigen::Index i = 0; i < N; ++i) x[i] = s[i] > 0 ? std::sin(1.7 * static_cast<double>(i) + 0.3) + 1.1 : 0.0;
  x.normalize();
  Eigen::VectorXd alpha(m), beta = Eigen::VectorXd::Zero(m);
  int k = 0;
  for (; k < m; ++k) {
    apply(x, y);
    alpha[k] = x.dot(y);
    y -= alpha[k] * x + (k > 0 ? beta[k - 1] : 0.0) * x_prev;
    const double bk = y.norm();
    if (k + 1 == m || bk < 1e-12 * std::abs(alpha[k]) || bk == 0) {
      ++k;
      break;
    }
    beta[k] = bk;
    x_prev = x;
    x = y / bk;
  }
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(k, k);
  for (int i = 0; i < k; ++i) {
    T(i, i) = alpha[i];
    if (i + 1 < k) T(i, i + 1) = T(i + 1, i) = beta[i];
  }
  const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(T).eigenvalues().maxCoeff();
  omega_ = std::sqrt(std::max(lambda, 0.0));
  return omega_;
}

double Simulator::stable_dt_bound() const {
  if (stable_dt_ >= 0) return stable_dt_;
  if (!is_explicit(scene_.integrator)) return stable_dt_ = std::numeric_limits<double>::infinity();
  const double w = max_frequency();
  if (w == 0) return stable_dt_ = std::numeric_limits<double>::infinity();
  stable_dt_ = stable_step_of_mode(scene_.integrator, Oscillator{w * w, scene_.damping}, 1e3 / w);
  return stable_dt_;
}

std::string Simulator::stages() const {
  std::ostringstream out;
  const Skips& skip = scene_.skips;
  const bool implicit = !is_explicit(scene_.integrator);
  out << name(scene_.integrator) << ", " << vertices() << " vertices, " << scene_.springs.size()
      << " springs, " << scene_.pinned.size() << " pinned\n";
  if (!implicit)
    out << (imp_ ? "forces and stiffness K assembled (stiffness skip off)\n"
                 : "forces only: no stiffness assembly (explicit integrator)\n");
  if (linear_) out << "linear springs (rest length 0): forces without square roots\n";
  out << (gravity_term_ ? "gravity term\n" : "no gravity term (g = 0)\n");
  out << (damping_term_ ? "damping term\n" : "no damping term (alpha = 0)\n");
  if (!implicit && !damping_term_ &&
      (scene_.integrator == Integrator::heun || scene_.integrator == Integrator::rk4))
    out << "no velocity stages (Runge-Kutta-Nystrom form: the force does not depend on v)\n";
  if (implicit) {
    out << "Hessian: " << (scene_.hessian == Hessian::exact ? "exact" : "projected (1 - l0/l >= 0)")
        << "\n";
    if (imp_->generic)
      out << "pattern rebuilt every step (triplets, ordering, analysis: pattern skip off)\n";
    else
      out << "pattern and symbolic analysis built once; values refilled through indices\n";
    if (imp_->constant) out << "constant matrix: factorised once\n";
    if (scene_.max_newton_iterations > 1)
      out << "energy safeguard: up to " << scene_.max_newton_iterations - 1
          << " more Newton iterations when a step raises the energy\n";
    out << "solver: " << name(scene_.solver);
    if (scene_.solver == Solver::automatic && steps_ >= 9) out << " (chose " << solver_description() << ")";
    out << "\n";
    if (imp_->cg_built && !imp_->generic)
      out << (imp_->cgs.u.identity() && skip.reduction ? "CG: no reduction (nothing pinned)\n"
                                                        : "CG: reduced to the free vertices\n");
  }
  return out.str();
}

}  // namespace wb::sim
