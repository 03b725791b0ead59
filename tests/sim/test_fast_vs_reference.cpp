// The fast path (wb::sim) against the chapters' reference functions: the same states to 1e-10.
// Each test names the reference it compares with. Not graded (plain TESTs, label "stress").
#include "assembly.h"
#include "euler.h"
#include "pins.h"
#include "runge_kutta.h"
#include "simulate.h"
#include "spring_1d.h"
#include "springs_3d.h"
#include "wb/sim/multigrid.h"
#include "wb/sim/oscillator.h"
#include "wb/sim/simulator.h"
#include "../../sim/solver_trial.h"  // private to sim/: the automatic choice's policy

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

namespace sim = wb::sim;
using Eigen::VectorXd;

const Eigen::Vector3d g(0, 0, -9.81);

double max_diff(const VectorXd& a, const VectorXd& b) { return (a - b).cwiseAbs().maxCoeff(); }

// A small hanging cloth, not all parameters 1: 7 x 6, 0.9 m x 0.7 m, 0.35 kg.
wb::Mesh small_cloth() { return wb::grid_cloth(7, 6, 0.9, 0.7, {240.0, 45.0, 8.0}, 0.35); }

// Chapter 7's recipe, step by step from the reference functions (chapters 5-7).
wb::MeshState chapter7_steps(const wb::Mesh& mesh, const Eigen::VectorXi& pins, double dt, int steps) {
  const auto M = wb::mass_matrix(mesh.m);
  const auto q0 = wb::flatten(mesh.X);
  wb::MeshState s{q0, VectorXd::Zero(q0.size())};
  const bool pinned = pins.size() > 0;
  const auto P = pinned ? wb::selection_matrix(static_cast<int>(mesh.vertices()), pins)
                        : Eigen::SparseMatrix<double>();
  for (int n = 0; n < steps; ++n) {
    const VectorXd f = wb::assemble_forces(s.q, mesh.E, mesh.l0, mesh.k) + wb::gravity_forces(s.q, mesh.m, g);
    const auto K = wb::assemble_stiffness(s.q, mesh.E, mesh.l0, mesh.k);
    s = pinned ? wb::reduced_step(s.q, s.v, M, K, f, P, dt) : wb::linearly_implicit_step(s.q, s.v, M, K, f, dt);
  }
  return s;
}

sim::Simulator make(const wb::Mesh& mesh, const Eigen::VectorXi& pins, double dt, wb::Integrator I,
                    sim::Solver solver = sim::Solver::ldlt) {
  sim::Setup d(mesh, pins, g, dt, I);
  d.hessian = sim::Hessian::exact;  // chapter 6's assemble_stiffness is the oracle
  d.solver = solver;
  d.cg_tolerance = 1e-13;
  return sim::Simulator(d);
}

TEST(FastPath, ImplicitPinnedClothMatchesChapter7ReducedStep) {
  const wb::Mesh cloth = small_cloth();
  const Eigen::VectorXi pins = wb::top_corners(7, 6);
  const wb::MeshState ref = chapter7_steps(cloth, pins, 1.0 / 30, 60);
  sim::Simulator s = make(cloth, pins, 1.0 / 30, wb::Integrator::linearly_implicit);
  s.run(60);
  EXPECT_LT(max_diff(s.q(), ref.q), 1e-10) << s.stages();
  EXPECT_LT(max_diff(s.v(), ref.v), 1e-10);
}

TEST(FastPath, ImplicitFreeClothMatchesChapter6Step) {
  const wb::Mesh cloth = small_cloth();
  const wb::MeshState ref = chapter7_steps(cloth, Eigen::VectorXi(0), 0.02, 40);
  for (sim::Solver solver : {sim::Solver::ldlt, sim::Solver::cg}) {
    sim::Simulator s = make(cloth, Eigen::VectorXi(0), 0.02, wb::Integrator::linearly_implicit, solver);
    s.run(40);
    EXPECT_LT(max_diff(s.q(), ref.q), 1e-10) << sim::name(solver);
    EXPECT_LT(max_diff(s.v(), ref.v), 1e-10) << sim::name(solver);
  }
}

TEST(FastPath, ImplicitClothMatchesTheGivenChapter7Driver) {
  const wb::Scene scene(small_cloth(), wb::top_corners(7, 6), g, 1.0 / 60);
  wb::Simulation reference(scene);
  const auto frames = reference.run(wb::rest_state(scene), 45, 45);
  sim::Simulator s(scene);
  s.run(45);
  EXPECT_LT(max_diff(s.q(), frames.back().q), 1e-10);
  EXPECT_LT(max_diff(s.v(), frames.back().v), 1e-10);
}

// The scene's damping and Hessian reach both paths: mass-proportional damping taken
// implicitly and the projected spring Hessian, in the given driver and in sim/.
TEST(FastPath, DampedProjectedClothMatchesTheGivenChapter7Driver) {
  const wb::Scene scene(small_cloth(), wb::top_corners(7, 6), g, 1.0 / 30, 0.7, wb::Hessian::projected);
  wb::Simulation reference(scene);
  const auto frames = reference.run(wb::rest_state(scene), 45, 45);
  sim::Simulator s(scene);
  s.run(45);
  EXPECT_LT(max_diff(s.q(), frames.back().q), 1e-10) << s.stages();
  EXPECT_LT(max_diff(s.v(), frames.back().v), 1e-10);
}

// Chapter 7's adapter wb::mesh_dynamics: the scene as chapter 3's Dynamics, so that chapter 3's
// symplectic Euler and chapter 4's RK4 (reference) run on a damped pinned cloth through
// wb::integrate, against the fast explicit path on the same scene.
TEST(FastPath, ChapterStepsOnTheMeshDynamicsMatchTheExplicitPath) {
  const wb::Scene scene(small_cloth(), wb::top_corners(7, 6), g, 2e-4, 0.4);
  const wb::Dynamics d = wb::mesh_dynamics(scene);
  const wb::MeshState rest = wb::rest_state(scene);
  const std::pair<wb::Integrator, wb::Method> methods[] = {
      {wb::Integrator::symplectic_euler, {"symplectic Euler", wb::symplectic_euler_step, 1}},
      {wb::Integrator::rk4, {"RK4", wb::rk4_step, 4}}};
  for (const auto& [I, method] : methods) {
    const wb::State end = wb::integrate(method, d, wb::State(rest.q, rest.v), scene.dt, 300);
    sim::Simulator s(sim::Setup(wb::with_integrator(scene, I)));
    s.run(300);
    EXPECT_LT(max_diff(s.q(), end.q), 1e-10) << method.name;
    EXPECT_LT(max_diff(s.v(), end.v), 1e-10) << method.name;
    EXPECT_GT(max_diff(end.q, rest.q), 1e-3) << method.name << ": the cloth should have moved";
  }
}

// Zero rest lengths (linear springs, f = -k (x_a - x_b)): wb::Mesh takes them, and the given
// driver agrees with the fast path's constant matrix, factorised once.
TEST(FastPath, ZeroRestLengthClothMatchesTheGivenChapter7Driver) {
  wb::Mesh cloth = small_cloth();
  cloth.l0.setZero();
  const wb::Scene scene(cloth, wb::top_corners(7, 6), g, 1.0 / 30);
  wb::Simulation reference(scene);
  const auto frames = reference.run(wb::rest_state(scene), 30, 30);
  sim::Simulator s(scene);
  ASSERT_NE(s.stages().find("constant matrix"), std::string::npos) << s.stages();
  s.run(30);
  EXPECT_LT(max_diff(s.q(), frames.back().q), 1e-10);
  EXPECT_LT(max_diff(s.v(), frames.back().v), 1e-10);
}

TEST(FastPath, EverySolverAndSkipGivesTheSameStates) {
  // the pattern rebuilt every step (the generic path) and CG to 1e-13 against LDL^T
  const wb::Mesh cloth = small_cloth();
  const Eigen::VectorXi pins = wb::top_corners(7, 6);
  sim::Simulator fast = make(cloth, pins, 1.0 / 60, wb::Integrator::linearly_implicit);
  fast.run(30);
  using P = sim::PreconditionedCG::Preconditioner;
  for (bool pattern : {true, false})
    for (sim::Solver solver : {sim::Solver::ldlt, sim::Solver::cg, sim::Solver::automatic})
      for (P pre : {P::block_jacobi, P::jacobi, P::multigrid}) {
        if (solver == sim::Solver::ldlt && pre != P::block_jacobi) continue;
        sim::Setup d(cloth, pins, g, 1.0 / 60, wb::Integrator::linearly_implicit);
        d.hessian = sim::Hessian::exact;  // as make()'s
        d.solver = solver;
        d.preconditioner = pre;
        d.cg_tolerance = 1e-13;
        d.skips.pattern = pattern;
        sim::Simulator s(d);
        s.run(30);
        EXPECT_LT(max_diff(s.q(), fast.q()), 1e-10)
            << sim::name(solver) << ", preconditioner " << static_cast<int>(pre) << ", pattern once " << pattern;
      }
}

// The projected Hessian against a dense oracle written here: A = M - dt^2 K with every spring's
// H = k (u u^T + max(0, 1 - l0/l)(I - u u^T)), reduced to the free coordinates, solved densely.
TEST(FastPath, ProjectedHessianMatchesADenseOracle) {
  wb::Mesh cloth = small_cloth();
  const Eigen::VectorXi pins = wb::top_corners(7, 6);
  const double dt = 1.0 / 30;
  const long n = cloth.vertices();
  std::vector<int> free;
  for (int i = 0; i < n; ++i)
    if (i != pins[0] && i != pins[1])
      for (int c = 0; c < 3; ++c) free.push_back(3 * i + c);
  VectorXd q = wb::flatten(cloth.X), v = VectorXd::Zero(3 * n);
  // start from a crumpled state so that some springs are compressed
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] += 0.04 * std::sin(2.3 * static_cast<double>(i));
  for (int i : {pins[0], pins[1]}) q.segment<3>(3 * i) = cloth.X.row(i).transpose();
  const VectorXd q0 = q;
  int compressed = 0;
  for (int step = 0; step < 20; ++step) {
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (long j = 0; j < cloth.springs(); ++j) {
      const int a = cloth.E(j, 0), b = cloth.E(j, 1);
      const Eigen::Vector3d d = q.segment<3>(3 * b) - q.segment<3>(3 * a);
      const double l = d.norm();
      compressed += l < cloth.l0[j];
      const Eigen::Vector3d u = d / l;
      const Eigen::Matrix3d H = cloth.k[j] * (u * u.transpose() + std::max(0.0, 1 - cloth.l0[j] / l) *
                                                                      (Eigen::Matrix3d::Identity() - u * u.transpose()));
      K.block<3, 3>(3 * a, 3 * a) -= H, K.block<3, 3>(3 * b, 3 * b) -= H;
      K.block<3, 3>(3 * a, 3 * b) += H, K.block<3, 3>(3 * b, 3 * a) += H;
    }
    const VectorXd f = wb::assemble_forces(q, cloth.E, cloth.l0, cloth.k) + wb::gravity_forces(q, cloth.m, g);
    const int nf = static_cast<int>(free.size());
    Eigen::MatrixXd A(nf, nf);
    VectorXd rhs(nf);
    for (int r = 0; r < nf; ++r) {
      const double m = cloth.m[free[r] / 3];
      rhs[r] = m * v[free[r]] + dt * f[free[r]];
      for (int c = 0; c < nf; ++c) A(r, c) = (r == c ? m : 0.0) - dt * dt * K(free[r], free[c]);
    }
    const VectorXd vf = A.ldlt().solve(rhs);
    v.setZero();
    for (int r = 0; r < nf; ++r) v[free[r]] = vf[r];
    q += dt * v;
  }
  ASSERT_GT(compressed, 0) << "the oracle's scene should compress some springs";
  for (sim::Solver solver : {sim::Solver::ldlt, sim::Solver::cg}) {
    sim::Setup d(cloth, pins, g, dt, wb::Integrator::linearly_implicit);
    d.hessian = sim::Hessian::projected;
    d.solver = solver;
    d.cg_tolerance = 1e-13;
    sim::Simulator s(d);
    s.set_state(q0, VectorXd::Zero(3 * n));
    s.run(20);
    EXPECT_LT(max_diff(s.q(), q), 1e-10) << sim::name(solver);
    EXPECT_LT(max_diff(s.v(), v), 1e-10) << sim::name(solver);
  }
}

// Implicit mass-proportional damping, ((1 + dt alpha) M - dt^2 K) v+ = M v + dt f, against a
// dense solve of that equation built from chapter 6's matrices.
TEST(FastPath, ImplicitDampingMatchesADenseSolve) {
  const wb::Mesh chain = wb::chain(9, 0.12, 80.0, 0.03);
  const Eigen::VectorXi pins = Eigen::VectorXi::Constant(1, 0);
  const double dt = 0.01, alpha = 1.7;
  const auto P = Eigen::MatrixXd(wb::selection_matrix(9, pins));
  const Eigen::MatrixXd M = Eigen::MatrixXd(wb::mass_matrix(chain.m));
  VectorXd q = wb::flatten(chain.X), v = VectorXd::Zero(q.size());
  for (int n = 0; n < 50; ++n) {
    const Eigen::MatrixXd K = Eigen::MatrixXd(wb::assemble_stiffness(q, chain.E, chain.l0, chain.k));
    const VectorXd f = wb::assemble_forces(q, chain.E, chain.l0, chain.k) + wb::gravity_forces(q, chain.m, g);
    const Eigen::MatrixXd A = P * ((1 + dt * alpha) * M - dt * dt * K) * P.transpose();
    v = P.transpose() * A.partialPivLu().solve(P * (M * v + dt * f));
    q += dt * v;
  }
  sim::Setup d(chain, pins, g, dt, wb::Integrator::linearly_implicit);
  d.hessian = sim::Hessian::exact;  // the oracle's K is chapter 6's assemble_stiffness
  d.damping = alpha;
  sim::Simulator s(d);
  s.run(50);
  EXPECT_LT(max_diff(s.q(), q), 1e-10);
  EXPECT_LT(max_diff(s.v(), v), 1e-10);
}

// Chapter 3/4 steps through the given driver on chapter 6's forces (pinned: no force).
// The fast engine's explicit steps against chapter 7's driver with the same integrator, which
// takes chapter 3's or 4's step on the scene as a wb::Dynamics (wb::mesh_dynamics), with
// damping and with an anchor; and the stable step bounds the two compute (Lanczos on the fast
// engine's K, power iteration on chapter 6's).
TEST(FastPath, ExplicitIntegratorsMatchChapters3And4ThroughTheDriver) {
  const wb::Mesh chain = wb::chain(12, 0.08, 60.0, 0.02);
  const Eigen::VectorXi pins = Eigen::VectorXi::Constant(1, 0);
  const double dt = 2e-3;
  const std::vector<wb::Anchor> pull = {{11, Eigen::Vector3d(0.9, 0.0, 0.2), 30.0}};
  for (double alpha : {0.0, 2.5})
    for (bool anchored : {false, true})
      for (wb::Integrator I : {wb::Integrator::forward_euler, wb::Integrator::symplectic_euler,
                               wb::Integrator::heun, wb::Integrator::rk4}) {
        sim::Setup desc(chain, pins, g, dt, I);
        desc.damping = alpha;
        wb::Simulation driver(desc);
        if (anchored) driver.set_anchors(pull);
        wb::MeshState ref = wb::rest_state(desc);
        for (int n = 0; n < 300; ++n) ref = driver.step(ref);
        const std::string what = std::string(sim::name(I)) + ", alpha " + std::to_string(alpha) +
                                 (anchored ? ", anchored" : "");
        sim::Simulator s(desc);
        if (anchored) s.set_anchors(pull);
        s.run(300);
        EXPECT_LT(max_diff(s.q(), ref.q), 1e-10) << what;
        EXPECT_LT(max_diff(s.v(), ref.v), 1e-10) << what;
        desc.skips = sim::Skips::none();  // every skip off: the same states
        sim::Simulator t(desc);
        if (anchored) t.set_anchors(pull);
        t.run(300);
        EXPECT_LT(max_diff(t.q(), s.q()), 1e-12) << what << " with every skip off";
        if (alpha == 0 && !anchored) {
          const double fast = s.stable_dt_bound(), textbook = driver.stable_dt_bound();
          if (I == wb::Integrator::symplectic_euler || I == wb::Integrator::rk4)
            EXPECT_NEAR(textbook, fast, 1e-3 * fast) << what << ": the stable step bounds";
          else
            EXPECT_EQ(textbook, 0.0) << what << ": no dt is stable";
        }
      }
}

// An explicit run of chapter 7's driver that blows up says where, and what dt would do.
TEST(Driver, AnExplicitRunThatDivergesNamesTheStepAndTheStableBound) {
  const wb::Mesh chain = wb::chain(12, 0.08, 60.0, 0.02);
  const Eigen::VectorXi pins = Eigen::VectorXi::Constant(1, 0);
  const std::pair<wb::Integrator, const char*> cases[] = {
      {wb::Integrator::symplectic_euler, "its stable step bound for this problem is dt < "},
      {wb::Integrator::forward_euler, "no time step is stable for this method"}};
  for (const auto& [I, words] : cases) {
    wb::Simulation driver(wb::Scene(chain, pins, g, 0.05, I));  // 2 / omega_max is ~0.007 s
    wb::MeshState s = wb::rest_state(driver.scene());
    try {
      for (int n = 0; n < 100000; ++n) s = driver.step(s);
      ADD_FAILURE() << sim::name(I) << " at dt = 0.05 should have diverged";
    } catch (const wb::Diverged& e) {
      const std::string what = e.what();
      EXPECT_GT(e.step(), 0) << what;
      EXPECT_NE(what.find(std::string(sim::name(I)) + " diverged at step "), std::string::npos) << what;
      EXPECT_NE(what.find(words), std::string::npos) << what;
    }
  }
}

// The shared force kernel (two passes per block of 32 springs, two springs at once in the first)
// against the one-loop form of eq. 6.4 written here: the same numbers bit for bit, for spring
// counts that leave a tail, fill blocks exactly or span several, and springs that share ends.
TEST(SpringForces, TwoPassKernelEqualsTheOneLoopFormBitForBit) {
  const wb::Mesh cloth = small_cloth();
  VectorXd q = wb::flatten(cloth.X);
  std::srand(7);
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] += 0.05 * (std::rand() / double(RAND_MAX) - 0.5);
  const sim::SpringSet all(cloth);
  for (int n : {1, 2, 3, 31, 32, 33, 64, 65, all.size()}) {
    ASSERT_LE(n, all.size());
    sim::SpringSet s;
    s.a.assign(all.a.begin(), all.a.begin() + n), s.b.assign(all.b.begin(), all.b.begin() + n);
    s.l0.assign(all.l0.begin(), all.l0.begin() + n), s.k.assign(all.k.begin(), all.k.begin() + n);
    VectorXd f = VectorXd::Constant(q.size(), 0.25), ref = f;  // the kernel adds to f
    sim::add_spring_forces(s, q.data(), f.data());
    for (int j = 0; j < n; ++j) {
      const int a = 3 * s.a[static_cast<std::size_t>(j)], b = 3 * s.b[static_cast<std::size_t>(j)];
      const double dx = q[b] - q[a], dy = q[b + 1] - q[a + 1], dz = q[b + 2] - q[a + 2];
      const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double c = s.k[static_cast<std::size_t>(j)] * (l - s.l0[static_cast<std::size_t>(j)]) / l;
      ref[a] += c * dx, ref[a + 1] += c * dy, ref[a + 2] += c * dz;
      ref[b] -= c * dx, ref[b + 1] -= c * dy, ref[b + 2] -= c * dz;
    }
#if defined(__FMA__)  // the compiler may contract a * b + c differently in the two forms
    const double tolerance = 1e-14 * ref.cwiseAbs().maxCoeff();
#else
    const double tolerance = 0;
#endif
    for (Eigen::Index i = 0; i < q.size(); ++i)
      ASSERT_LE(std::abs(f[i] - ref[i]), tolerance)
          << "coordinate " << i << " with " << n << " springs: got " << f[i] << ", the one-loop form gives "
          << ref[i] << " (same operations in the same order: they must agree exactly)";
  }
}

// RK4 without velocity stages (the fused passes of Simulator::rk4_nystrom_step) against the
// general RK4 with its velocity stages (Skips::zero_damping off): with gravity and without, on
// springs with rest lengths and on zero-rest-length ones (the linear kernel), pins included.
TEST(FastPath, FusedRk4PassesMatchTheRk4WithVelocityStages) {
  const Eigen::VectorXi pins = wb::top_corners(7, 6);
  for (bool linear : {false, true})
    for (bool gravity : {true, false}) {
      wb::Mesh cloth = small_cloth();
      if (linear) cloth.l0.setZero();
      const Eigen::Vector3d gv = gravity ? g : Eigen::Vector3d::Zero();
      sim::Setup d(cloth, pins, gv, 2e-3, wb::Integrator::rk4);
      sim::Simulator fused(d);
      d.skips.zero_damping = false;
      sim::Simulator staged(d);
      VectorXd v0 = VectorXd::Zero(fused.q().size());
      for (Eigen::Index i = 0; i < v0.size(); ++i) v0[i] = 0.1 * std::sin(1.0 + static_cast<double>(i));
      fused.set_state(fused.q(), v0), staged.set_state(staged.q(), v0);
      fused.run(200), staged.run(200);
      const double scale = std::max(1.0, fused.v().cwiseAbs().maxCoeff());
      EXPECT_LT(max_diff(fused.q(), staged.q()), 1e-12) << "linear " << linear << ", gravity " << gravity;
      EXPECT_LT(max_diff(fused.v(), staged.v()), 1e-12 * scale) << "linear " << linear << ", gravity " << gravity;
      for (Eigen::Index p = 0; p < pins.size(); ++p)
        EXPECT_EQ(fused.v().segment<3>(3 * pins[p]).norm(), 0.0) << "a pinned vertex moved";
    }
}

// A linear scene (every rest length 0): M - dt^2 K factorised once against refactorised every
// step (1e-13) and against chapter 7 (1e-10).
TEST(FastPath, LinearSceneFactorisedOnceMatchesEveryStepAndChapter7) {
  wb::Mesh cloth = small_cloth();
  cloth.l0.setZero();
  const Eigen::VectorXi pins = wb::top_corners(7, 6);
  const wb::MeshState ref = chapter7_steps(cloth, pins, 1.0 / 30, 50);
  for (sim::Solver solver : {sim::Solver::ldlt, sim::Solver::cg}) {
    sim::Setup d(cloth, pins, g, 1.0 / 30, wb::Integrator::linearly_implicit);
    d.solver = solver;
    d.cg_tolerance = 1e-14;
    sim::Simulator once(d);
    EXPECT_NE(once.stages().find("factorised once"), std::string::npos) << once.stages();
    d.skips.constant_matrix = false;
    sim::Simulator every(d);
    once.run(50);
    every.run(50);
    const double scale = std::max(1.0, wb::flatten(cloth.X).cwiseAbs().maxCoeff());
    if (solver == sim::Solver::ldlt) {
      EXPECT_LT(max_diff(once.q(), every.q()) / scale, 1e-13);
    }
    EXPECT_LT(max_diff(once.q(), ref.q), 1e-10) << sim::name(solver);
    EXPECT_LT(max_diff(once.v(), ref.v), 1e-10) << sim::name(solver);
  }
}

// The 1D spring's step matrices against the chapters' steps (1e-13 over 10 periods).
TEST(FastPath, StepMatricesOfTheSpringMatchTheChapters) {
  const wb::Spring1D spring(0.6, 2.7);
  const double w = std::sqrt(2.7 / 0.6), h = 2 * M_PI / w / 100;
  const long N = 1000;
  const wb::State1D y0{1.3, -0.4};
  const wb::Dynamics d = wb::spring_dynamics(spring);
  const sim::Oscillator o{w * w, 0};
  const auto mapped = [&](const Eigen::Matrix2d& S) {
    double q = y0.q, v = y0.v;
    sim::apply_step_map(S, q, v, N);
    return Eigen::Vector2d(q, v);
  };
  const auto integrated = [&](wb::Step step) {
    const wb::State s = wb::integrate({"m", step, 4}, d, wb::to_state(y0), h, N);
    return Eigen::Vector2d(s.q[0], s.v[0]);
  };
  const double amplitude = std::hypot(y0.q, y0.v / w);
  EXPECT_LT((mapped(sim::step_matrix(wb::Integrator::rk4, o, h)) - integrated(wb::rk4_step)).norm(), 1e-13 * amplitude * w);
  EXPECT_LT((mapped(sim::step_matrix(wb::Integrator::heun, o, h)) - integrated(wb::heun_step)).norm(), 1e-13 * amplitude * w);
  EXPECT_LT((mapped(sim::step_matrix(wb::Integrator::symplectic_euler, o, h)) -
             integrated(wb::symplectic_euler_step)).norm(), 1e-13 * amplitude * w);
  EXPECT_LT((mapped(sim::step_matrix(wb::Integrator::forward_euler, o, h)) -
             integrated(wb::forward_euler_step)).norm(), 1e-13 * amplitude * w * 10);  // it grows 10x
  wb::State1D be = y0, exact = y0;
  for (long n = 0; n < N; ++n) be = wb::backward_euler_1d(spring, be, h), exact = wb::exact_solution(spring, exact, h);
  EXPECT_LT((mapped(sim::step_matrix(wb::Integrator::linearly_implicit, o, h)) - Eigen::Vector2d(be.q, be.v)).norm(), 1e-13);
  const wb::State1D at_T = wb::exact_solution(spring, y0, h * N);
  EXPECT_LT((mapped(sim::exact_propagator(w, h)) - Eigen::Vector2d(at_T.q, at_T.v)).norm(), 1e-13 * amplitude * w);
  // the scalar RK4 loop (Runge-Kutta-Nystrom form) is chapter 4's RK4 too
  double q = y0.q, v = y0.v;
  sim::rk4_loop(w * w, h, q, v, N);
  EXPECT_LT((Eigen::Vector2d(q, v) - integrated(wb::rk4_step)).norm(), 1e-13 * amplitude * w);
}

// The multigrid preconditioner must be symmetric positive definite for CG: u.Bw = w.Bu and
// u.Bu > 0 on a stiff pinned cloth, with several levels.
TEST(FastPath, MultigridPreconditionerIsSymmetricPositiveDefinite) {
  const wb::Mesh cloth = wb::grid_cloth(20, 17, 1.0, 0.9, {900.0, 90.0, 0.0}, 0.6);
  const Eigen::VectorXi pins = wb::top_corners(20, 17);
  const sim::SpringSet springs(cloth);
  const sim::Unknowns u = sim::natural_unknowns(static_cast<int>(cloth.vertices()), pins);
  sim::BlockCsr A(springs, u);
  // A = M - dt^2 K (chapter 6's K) at a stretched, perturbed state: every spring longer than
  // at rest, so K is negative semi-definite and A positive definite
  VectorXd q = 1.03 * wb::flatten(cloth.X);
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] += 0.002 * std::sin(0.7 * static_cast<double>(i));
  const Eigen::MatrixXd K = Eigen::MatrixXd(wb::assemble_stiffness(q, cloth.E, cloth.l0, cloth.k));
  const double dt2 = 1.0 / 900;
  for (int p = 0; p < u.slots(); ++p)
    for (int e = A.row_start[static_cast<std::size_t>(p)]; e < A.row_start[static_cast<std::size_t>(p) + 1]; ++e) {
      const int qv = u.vertex_of_slot[static_cast<std::size_t>(A.col[static_cast<std::size_t>(e)])];
      const int pv = u.vertex_of_slot[static_cast<std::size_t>(p)];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          A.val[9 * static_cast<std::size_t>(e) + 3 * r + c] =
              (pv == qv && r == c ? cloth.m[pv] : 0.0) - dt2 * K(3 * pv + r, 3 * qv + c);
    }
  ASSERT_TRUE(A.to_sparse().toDense().isApprox(A.to_sparse().toDense().transpose()));
  sim::AggregationMultigrid mg;
  mg.setup(A, 8);
  mg.update(A);
  EXPECT_GE(mg.levels(), 3);
  const Eigen::Index n = A.slots() * 3;
  VectorXd x(n), y(n), Bx(n), By(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = std::sin(1.3 * static_cast<double>(i)), y[i] = std::cos(0.37 * static_cast<double>(i) + 2);
  mg.apply(x, Bx);
  mg.apply(y, By);
  EXPECT_NEAR(y.dot(Bx), x.dot(By), 1e-10 * std::abs(x.dot(By))) << "B must be symmetric";
  EXPECT_GT(x.dot(Bx), 0);
  EXPECT_GT(y.dot(By), 0);
}

TEST(FastPath, StagesSayWhatIsSkipped) {
  const wb::Mesh cloth = small_cloth();
  sim::Simulator explicit_sim = make(cloth, Eigen::VectorXi(0), 1e-3, wb::Integrator::rk4);
  EXPECT_NE(explicit_sim.stages().find("no stiffness assembly"), std::string::npos) << explicit_sim.stages();
  EXPECT_NE(explicit_sim.stages().find("no velocity stages"), std::string::npos);
  sim::Setup d(cloth, Eigen::VectorXi(0), Eigen::Vector3d::Zero(), 1e-3, wb::Integrator::linearly_implicit);
  d.solver = sim::Solver::cg;
  sim::Simulator implicit_sim(d);
  EXPECT_NE(implicit_sim.stages().find("no gravity term"), std::string::npos) << implicit_sim.stages();
  EXPECT_NE(implicit_sim.stages().find("no reduction"), std::string::npos);
  EXPECT_NE(implicit_sim.stages().find("built once"), std::string::npos);
}

TEST(FastPath, EverySolverRefusesAnIndefiniteMatrixBeforeTheStep) {
  // A crumpled, very stiff cloth: the exact Hessians of its compressed springs make
  // M - dt^2 K indefinite. CG fails on it; LDL^T (and automatic, whose trial starts with it)
  // factorises it, and the signs of D stop the step before it is taken (wb::IndefiniteStep,
  // chapter 7's check), so the state is left as it was.
  const wb::Mesh cloth = wb::grid_cloth(8, 8, 1.0, 1.0, {1e5, 1e4, 0.0}, 0.1);
  VectorXd q = wb::flatten(cloth.X);
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] *= 0.97;  // every spring 3% short
  sim::Setup d(cloth, Eigen::VectorXi(0), g, 1.0 / 30, wb::Integrator::linearly_implicit);
  d.hessian = sim::Hessian::exact;  // not the scene's default
  d.solver = sim::Solver::cg;
  sim::Simulator cg(d);
  cg.set_state(q, VectorXd::Zero(q.size()));
  try {
    cg.step();
    FAIL() << "CG should have refused an indefinite matrix";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
  for (sim::Solver solver : {sim::Solver::ldlt, sim::Solver::automatic}) {
    d.solver = solver;
    sim::Simulator s(d);
    s.set_state(q, VectorXd::Zero(q.size()));
    try {
      s.step();
      ADD_FAILURE() << sim::name(solver) << ": a step on an indefinite M - dt^2 K was taken";
    } catch (const wb::IndefiniteStep& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.step(), 1) << what;
      EXPECT_GT(e.pivots().negative, 0) << what;
      EXPECT_LT(e.pivots().smallest, 0) << what;
      for (const char* words : {"stopped before step 1", "M - dt^2 K is indefinite", "smaller dt", "projected"})
        EXPECT_NE(what.find(words), std::string::npos) << sim::name(solver) << ": no \"" << words << "\" in: " << what;
    }
    EXPECT_EQ(s.steps_taken(), 0) << sim::name(solver);
    EXPECT_EQ(max_diff(s.q(), q), 0.0) << sim::name(solver) << ": the state changed";
  }
  // The same crumpled cloth with the projected Hessian steps on every solver.
  d.hessian = sim::Hessian::projected;
  for (sim::Solver solver : {sim::Solver::ldlt, sim::Solver::cg, sim::Solver::automatic}) {
    d.solver = solver;
    sim::Simulator s(d);
    s.set_state(q, VectorXd::Zero(q.size()));
    EXPECT_NO_THROW(s.run(10)) << sim::name(solver);
  }
}

TEST(Simulator, RejectsBadScenesWithClearErrors) {
  const wb::Mesh mesh = wb::chain(4, 0.1, 10.0, 0.01);
  const auto rejects = [&](const std::string& what, auto&& spoil, const std::string& words) {
    sim::Setup d(mesh, Eigen::VectorXi::Constant(1, 0), g, 0.01, wb::Integrator::linearly_implicit);
    spoil(d);
    try {
      sim::Simulator s(d);
      ADD_FAILURE() << what << ": expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << what << ": " << e.what();
    }
  };
  rejects("a negative mass", [](sim::Setup& d) { d.mesh.m[2] = -0.01; }, "mass");
  rejects("a spring end out of range", [](sim::Setup& d) { d.mesh.E(1, 1) = 9; }, "vertex b must be an index");
  rejects("a spring from a vertex to itself", [](sim::Setup& d) { d.mesh.E(1, 1) = d.mesh.E(1, 0); },
          "to itself");
  rejects("a spring listed twice", [](sim::Setup& d) { d.mesh.E.row(1) << d.mesh.E(0, 1), d.mesh.E(0, 0); },
          "listed twice");
  rejects("dt = 0", [](sim::Setup& d) { d.dt = 0; }, "time step");
  rejects("negative damping", [](sim::Setup& d) { d.damping = -1; }, "damping");
  rejects("a pin out of range", [](sim::Setup& d) { d.pinned[0] = 4; }, "pin");
}

}  // namespace

// Solver::automatic's policy (sim/solver_trial.h, private): the order in which it tries the
// candidates and what ends it; which one it keeps depends on the clock, so only that it keeps one.
TEST(SolverTrial, TriesEachCandidateThreeStepsThenKeepsOneAndLdltAfterACgFailure) {
  using Trial = sim::detail::SolverTrial;
  using C = Trial::Candidate;
  Trial trial(true);
  std::string order;
  while (trial.running()) {
    order += "012"[static_cast<int>(trial.candidate())];
    trial.start_step();
    trial.finish_step();
  }
  EXPECT_EQ(order, "000111222") << "LDL^T, CG, CG with the other preconditioner, 3 steps each";
  const C kept = trial.candidate();
  EXPECT_TRUE(kept == C::ldlt || kept == C::cg || kept == C::cg_other);
  Trial failing(true);
  failing.start_step(), failing.finish_step();
  failing.cg_failed();
  EXPECT_FALSE(failing.running()) << "a CG failure ends the trial";
  EXPECT_EQ(failing.candidate(), C::ldlt);
  EXPECT_FALSE(Trial(false).running()) << "a named solver has no trial";
}
