// Linear scenes: the step map of a constant linear system computed once, against the generic
// path that computes every step from scratch.
//   1D spring (m = k = 1, q0 = 2, v0 = 0, h = 2 pi / 100, 10 periods): one step of any method is a fixed
//   2x2 matrix S (wb::sim::step_matrix), so N steps are N products y <- S y:
//     exact flow      chapter 1's exact_solution(s, y, h) called every step  vs  its propagator
//     RK4             chapter 4's rk4_step through wb::integrate             vs  RK4's S
//     backward Euler  chapter 3's backward_euler_1d (eq. 3.8) every step     vs  BE's S
//     symplectic E.   chapter 3's symplectic_euler_step through wb::integrate vs  SE's S
//   Linear cloth (32 x 32, every rest length 0: K is constant, pinned, gravity, dt = 1/60):
//     the Simulator refactorising M - dt^2 K every step (pattern reused)     vs  factorised once
//     (and chapter 7's reduced step, every step from scratch, for scale).
// Same result: the largest difference of the final states, relative to the state's size.
#include "harness.h"
#include "scenes.h"

#include "assembly.h"
#include "euler.h"
#include "pins.h"
#include "runge_kutta.h"
#include "simulate.h"
#include "spring_1d.h"
#include "wb/sim/oscillator.h"

#include <cmath>
#include <iostream>

int main(int argc, char** argv) {
  using namespace wb::bench;
  namespace sim = wb::sim;
  const Options opt = parse_options(argc, argv, "bench_linear_scenes",
                                    "linear scenes: precomputed step maps vs the generic path");
  Report report(opt, "linear_scenes", "Linear scenes: the step map computed once");
  Csv csv(opt, "linear_scenes", {"scene", "generic", "precomputed", "steps", "generic_per_step_min",
                                 "precomputed_per_step_min", "speedup", "max_relative_difference"});
  Table table({"scene", "generic path", "per step", "precomputed", "per step", "speedup",
               "same result (rel. diff.)"});

  const wb::Spring1D spring(1.0, 1.0);
  const double w = 1.0, h = 2 * M_PI / 100;
  const long N = 1000;                      // 10 periods (a longer run would compare roundings)
  const int reps = opt.quick ? 20 : 200;     // runs per timed sample
  const wb::State1D y0{2.0, 0.0};
  const wb::Dynamics d = wb::spring_dynamics(spring);
  const auto rel = [](double q1, double v1, double q2, double v2) {
    return std::max(std::abs(q1 - q2), std::abs(v1 - v2)) / 2.0;  // the amplitude is 2
  };
  struct Pair {
    std::string scene, generic, fast;
    std::function<void(double&, double&)> run_generic, run_fast;
  };
  const auto map_of = [&](wb::Integrator I) { return sim::step_matrix(I, sim::Oscillator{w * w, 0}, h); };
  const auto integrate = [&](wb::Step step, const char* name) {
    return [=](double& q, double& v) {
      const wb::State s = wb::integrate({name, step, 4}, d, wb::to_state(y0), h, N);
      q = s.q[0], v = s.v[0];
    };
  };
  std::vector<Pair> pairs = {
      {"1D spring, exact flow", "ch1 exact_solution every step", "exact propagator",
       [&](double& q, double& v) {
         wb::State1D y = y0;
         for (long n = 0; n < N; ++n) y = wb::exact_solution(spring, y, h);
         q = y.q, v = y.v;
       },
       [&](double& q, double& v) {
         q = y0.q, v = y0.v;
         sim::apply_step_map(sim::exact_propagator(w, h), q, v, N);
       }},
      {"1D spring, RK4", "ch4 rk4_step (wb::integrate)", "RK4 step matrix",
       integrate(wb::rk4_step, "RK4"),
       [&](double& q, double& v) {
         q = y0.q, v = y0.v;
         sim::apply_step_map(map_of(wb::Integrator::rk4), q, v, N);
       }},
      {"1D spring, RK4", "sim RK4 scalar loop", "RK4 step matrix",
       [&](double& q, double& v) {
         q = y0.q, v = y0.v;
         sim::rk4_loop(w * w, h, q, v, N);
       },
       [&](double& q, double& v) {
         q = y0.q, v = y0.v;
         sim::apply_step_map(map_of(wb::Integrator::rk4), q, v, N);
       }},
      {"1D spring, backward Euler", "ch3 backward_euler_1d every step", "BE step matrix",
       [&](double& q, double& v) {
         wb::State1D y = y0;
         for (long n = 0; n < N; ++n) y = wb::backward_euler_1d(spring, y, h);
         q = y.q, v = y.v;
       },
       [&](double& q, double& v) {
         q = y0.q, v = y0.v;
         sim::apply_step_map(map_of(wb::Integrator::linearly_implicit), q, v, N);
       }},
      {"1D spring, symplectic Euler", "ch3 symplectic_euler_step (wb::integrate)", "SE step matrix",
       integrate(wb::symplectic_euler_step, "symplectic Euler"),
       [&](double& q, double& v) {
         q = y0.q, v = y0.v;
         sim::apply_step_map(map_of(wb::Integrator::symplectic_euler), q, v, N);
       }},
  };
  std::cout << "1D spring: " << N << " steps per run, " << reps << " runs per sample ..." << std::endl;
  for (const Pair& p : pairs) {
    double qg = 0, vg = 0, qf = 0, vf = 0;
    const double per = static_cast<double>(N) * reps;
    std::vector<Case> cases = {{p.generic, [&] { for (int r = 0; r < reps; ++r) p.run_generic(qg, vg); }, per, {}},
                               {p.fast, [&] { for (int r = 0; r < reps; ++r) p.run_fast(qf, vf); }, per, {}}};
    run_rounds(cases, opt.rounds);
    const double diff = rel(qg, vg, qf, vf);
    const double speedup = cases[0].min() / cases[1].min();
    csv << p.scene << p.generic << p.fast << N << cases[0].min() << cases[1].min() << speedup << diff;
    csv.end_row();
    table.add({p.scene, p.generic, duration(cases[0].min()), p.fast, duration(cases[1].min()),
               ratio(speedup), num(diff, 2)});
  }

  // The linear cloth: zero rest lengths make every spring's Hessian k I, so K is constant.
  {
    const int n = opt.quick ? 16 : 32;
    const long steps = opt.quick ? 10 : 40;
    const wb::Scene hanging = scaling_cloth(n);  // the cloth of the scaling benchmark (scenes.h)
    wb::Mesh mesh = hanging.mesh;
    mesh.l0.setZero();
    const Eigen::VectorXi& pins = hanging.pinned;
    sim::Setup scene(mesh, pins, gravity, 1.0 / 60, wb::Integrator::linearly_implicit);
    sim::Simulator once(scene);
    sim::Setup every_step = scene;
    every_step.skips.constant_matrix = false;
    sim::Simulator generic(every_step);
    const Eigen::VectorXd q0 = wb::flatten(mesh.X), v0 = Eigen::VectorXd::Zero(q0.size());
    // chapter 7's step every step from scratch, for scale
    const Eigen::SparseMatrix<double> M = wb::mass_matrix(mesh.m);
    const Eigen::SparseMatrix<double> P = wb::selection_matrix(n * n, pins);
    wb::MeshState ch{q0, v0};
    const std::string name = "linear cloth " + std::to_string(n) + "^2";
    std::vector<Case> cases = {
        {"sim, factorised every step", [&] {
           generic.set_state(q0, v0);
           generic.run(steps);
         }, static_cast<double>(steps), {}},
        {"sim, factorised once", [&] {
           once.set_state(q0, v0);
           once.run(steps);
         }, static_cast<double>(steps), {}},
        {"ch7 reduced_step from scratch", [&] {
           ch = {q0, v0};
           for (long k = 0; k < steps; ++k) {
             const Eigen::VectorXd f = wb::assemble_forces(ch.q, mesh.E, mesh.l0, mesh.k) +
                                       wb::gravity_forces(ch.q, mesh.m, gravity);
             ch = wb::reduced_step(ch.q, ch.v, M, wb::assemble_stiffness(ch.q, mesh.E, mesh.l0, mesh.k),
                                   f, P, scene.dt);
           }
         }, static_cast<double>(steps), {}}};
    std::cout << name << ": " << steps << " steps per run ..." << std::endl;
    run_rounds(cases, opt.rounds);
    const double scale = std::max(q0.cwiseAbs().maxCoeff(), 1.0);
    const double diff = std::max((once.q() - generic.q()).cwiseAbs().maxCoeff(),
                                 (once.v() - generic.v()).cwiseAbs().maxCoeff()) / scale;
    const double diff_ch = std::max((once.q() - ch.q).cwiseAbs().maxCoeff(),
                                    (once.v() - ch.v).cwiseAbs().maxCoeff()) / scale;
    for (int g : {0, 2}) {
      const double speedup = cases[static_cast<std::size_t>(g)].min() / cases[1].min();
      const double dd = g == 0 ? diff : diff_ch;
      csv << name << cases[static_cast<std::size_t>(g)].name << cases[1].name << steps
          << cases[static_cast<std::size_t>(g)].min() << cases[1].min() << speedup << dd;
      csv.end_row();
      table.add({name, cases[static_cast<std::size_t>(g)].name, duration(cases[static_cast<std::size_t>(g)].min()),
                 cases[1].name, duration(cases[1].min()), ratio(speedup), num(dd, 2)});
    }
  }
  report.text("Per step: minimum over " + std::to_string(opt.rounds) +
              " interleaved rounds, each pair timed side by side. Goal: the precomputed path >= "
              "3x faster than the generic one, with the same result to 1e-13 (the largest "
              "difference of the final states, relative to the amplitude 2 for the spring and to "
              "max |q0| for the cloth). Load average: " + machine_load() + ".");
  report.table(table);
  return 0;
}
