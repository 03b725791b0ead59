// Speed per step: RK4 at the same step h on the 1D spring and on the chain, the workbook
// against Boost.Odeint's runge_kutta4 and GSL's rk4, all on the same force code
// (problems.h), timed side by side in interleaved rounds (minimum over rounds, per step).
//   wb ch4 RK4          chapter 4's rk4_step through the given driver wb::integrate (a
//                       std::function force, the driver's energy check every step; on the
//                       chain the force is chapter 6's assemble_forces, which allocates)
//   wb sim RK4          the fast path: the scalar loop on the spring, the Simulator on the
//                       chain (forces only, no velocity stages since nothing depends on v)
//   odeint runge_kutta4 do_step in a loop, std::array<double, 2> / std::vector<double>
//   GSL rk4             gsl_odeiv2_driver_apply_fixed_step (GSL's rk4 also estimates its
//                       error by step doubling: three RK4 steps' work per step)
// On the chain the force evaluation alone is timed in the same rounds, to split each per-step
// time into forces and overhead, and to say what the <= 0.1x GSL goal would need of the kernel.
#include "chapter_paths.h"
#include "gsl_runner.h"
#include "harness.h"
#include "odeint_runners.h"
#include "problems.h"
#include "scenes.h"

#include "euler.h"
#include "runge_kutta.h"
#include "wb/sim/oscillator.h"

#include <iostream>

namespace wb::bench {
namespace {

volatile double sink = 0;  // keeps results alive


}  // namespace
}  // namespace wb::bench

int main(int argc, char** argv) {
  using namespace wb::bench;
  namespace sim = wb::sim;
  const Options opt = parse_options(argc, argv, "bench_rk4_step",
                                    "RK4 per step: the workbook vs Boost.Odeint vs GSL");
  Report report(opt, "rk4_step", "Speed per step: RK4 at the same h");
  Csv csv(opt, "rk4_step", {"problem", "implementation", "steps", "ns_per_step_min",
                            "ns_per_step_median", "max_difference_to_odeint"});
  Table table({"problem", "implementation", "per step (min)", "median", "vs odeint", "vs GSL"});
  Table goals({"problem", "wb best / odeint", "goal", "wb best / GSL", "goal"});
  const int reps = opt.quick ? 1 : 5;  // runs per timed sample
  const long check_steps = 200;        // the chain's same-result check (see below)
  double spring_agreement = 0;         // the spring's largest difference to odeint (but GSL's)
  double chain_agreement = 0;          // the chain's check's largest difference to odeint (but GSL's)
  double chain_gsl_difference = 0, spring_gsl_difference = 0;  // GSL's rk4: RK4 at h/2 (see below)
  double gsl_evaluations = 0, gsl_evaluations_chain = 0;  // GSL rk4's force evaluations per step
  // The chain's time budget: one force evaluation alone, and the per-step times it explains.
  double t_force = 0, t_chain_wb = 0, t_chain_od = 0, t_chain_gsl = 0;
  int chain_springs = 0;

  // One problem's rows: each implementation's time against odeint's and GSL's, and the largest
  // difference of its final state to odeint's (GSL's kept apart: its rk4 is RK4 at h/2); then
  // the goals for the better of the two workbook cases (the first two).
  const auto add_rows = [&](const std::string& problem, const std::vector<Case>& cases,
                            const std::vector<const Eigen::VectorXd*>& finals, std::size_t i_od,
                            std::size_t i_gsl, long N, double& agreement, double& gsl_difference) {
    const double t_od = cases[i_od].min(), t_gsl = cases[i_gsl].min();
    for (std::size_t i = 0; i < finals.size(); ++i) {
      const double diff = (*finals[i] - *finals[i_od]).cwiseAbs().maxCoeff();
      if (i == i_gsl)
        gsl_difference = diff;
      else
        agreement = std::max(agreement, diff);
      csv << problem << cases[i].name << N << cases[i].min() * 1e9 << cases[i].median() * 1e9 << diff;
      csv.end_row();
      table.add({problem, cases[i].name, duration(cases[i].min()), duration(cases[i].median()),
                 ratio(cases[i].min() / t_od), ratio(cases[i].min() / t_gsl)});
    }
    const double best = std::min(cases[0].min(), cases[1].min());
    goals.add({problem, ratio(best / t_od), best <= 0.8 * t_od ? "<= 0.8x: met" : "<= 0.8x: NOT met",
               ratio(best / t_gsl), best <= 0.1 * t_gsl ? "<= 0.1x: met" : "<= 0.1x: NOT met"});
  };

  // --- the 1D spring: h = 0.01, q0 = 2, v0 = 0
  {
    const SpringProblem p;
    const long N = opt.quick ? 20000 : 200000;
    const double h = 0.01;
    const Eigen::Vector2d y0(2.0, 0.0);
    Eigen::VectorXd ch(2), fast(2), od(2), gs(2);
    const wb::Dynamics d = wb::spring_dynamics(wb::Spring1D(p.m, p.k));
    GslRunner gsl(ode_functions(p), GslMethod::rk4, h * static_cast<double>(N), static_cast<double>(N));
    std::vector<Case> cases;
    cases.push_back({"wb ch4 RK4 (wb::integrate)", [&] {
                       for (int r = 0; r < reps; ++r) {
                         const wb::State s = wb::integrate({"RK4", wb::rk4_step}, d,
                                                           wb::State(y0.head(1), y0.tail(1)), h, N);
                         ch << s.q, s.v;
                       }
                     }, static_cast<double>(N * reps), {}});
    cases.push_back({"wb sim RK4 (scalar loop)", [&] {
                       for (int r = 0; r < reps; ++r) {
                         double q = y0[0], v = y0[1];
                         sim::rk4_loop(p.w2(), h, q, v, N);
                         fast << q, v;
                       }
                     }, static_cast<double>(N * reps), {}});
    cases.push_back({"odeint runge_kutta4", [&] {
                       for (int r = 0; r < reps; ++r) od = odeint::rk4(p, y0, h * static_cast<double>(N), N);
                     }, static_cast<double>(N * reps), {}});
    cases.push_back({"GSL rk4", [&] {
                       for (int r = 0; r < reps; ++r) gsl.run(y0, gs);
                     }, static_cast<double>(N * reps), {}});
    std::cout << "spring: " << N << " steps per run ..." << std::endl;
    run_rounds(cases, opt.rounds);
    add_rows("spring", cases, {&ch, &fast, &od, &gs}, 2, 3, N, spring_agreement, spring_gsl_difference);
    gsl_evaluations = static_cast<double>(gsl.evaluations()) / static_cast<double>(N);  // its last run's
  }

  // --- the chain: 20 particles, gravity, one end pinned, h = 1e-3
  {
    const wb::Mesh mesh = wp_chain();
    const sim::Setup scene(mesh, wp_chain_pins(), gravity, 1e-3, wb::Integrator::rk4);
    const sim::SpringSet springs(scene.mesh);  // the force kernel's arrays
    const MeshProblem p(scene);
    const long N = opt.quick ? 500 : 4000;
    const double h = 1e-3;
    const Eigen::VectorXd q0 = wb::flatten(mesh.X);
    Eigen::VectorXd y0(2 * q0.size());
    y0 << q0, Eigen::VectorXd::Zero(q0.size());
    const Eigen::Index n = q0.size();
    Eigen::VectorXd ch(2 * n), fast(2 * n), general(2 * n), od(2 * n), gs(2 * n);
    const wb::Dynamics d = chapter_mesh_dynamics(mesh, wp_chain_pins(), gravity);
    sim::Simulator S(scene);
    sim::Setup general_scene = scene;
    general_scene.skips.zero_damping = false;  // the general RK4 with velocity stages
    sim::Simulator G(general_scene);
    GslRunner gsl(ode_functions(p), GslMethod::rk4, h * static_cast<double>(N), static_cast<double>(N));
    std::vector<Case> cases;
    cases.push_back({"wb ch4 RK4 (wb::integrate)", [&] {
                       for (int r = 0; r < reps; ++r) {
                         const wb::State s = wb::integrate({"RK4", wb::rk4_step}, d,
                                                           wb::State(y0.head(n), y0.tail(n)), h, N);
                         ch << s.q, s.v;
                       }
                     }, static_cast<double>(N * reps), {}});
    cases.push_back({"wb sim RK4 (Simulator)", [&] {
                       for (int r = 0; r < reps; ++r) {
                         S.set_state(y0.head(n), y0.tail(n));
                         S.run(N);
                         fast << S.q(), S.v();
                       }
                     }, static_cast<double>(N * reps), {}});
    cases.push_back({"wb sim RK4, velocity stages kept", [&] {
                       for (int r = 0; r < reps; ++r) {
                         G.set_state(y0.head(n), y0.tail(n));
                         G.run(N);
                         general << G.q(), G.v();
                       }
                     }, static_cast<double>(N * reps), {}});
    cases.push_back({"odeint runge_kutta4", [&] {
                       for (int r = 0; r < reps; ++r) od = odeint::rk4(p, y0, h * static_cast<double>(N), N);
                     }, static_cast<double>(N * reps), {}});
    cases.push_back({"GSL rk4", [&] {
                       for (int r = 0; r < reps; ++r) gsl.run(y0, gs);
                     }, static_cast<double>(N * reps), {}});
    // The force evaluation alone (what every implementation above calls 4 times per step, GSL
    // 11.5): sim::add_spring_forces at a state of the run, timed in the same rounds. Not a row of
    // the table: it only splits each per-step time into forces and the integrator's overhead.
    Eigen::VectorXd q_mid = y0.head(n), f_force = Eigen::VectorXd::Zero(n);
    {
      sim::Simulator M(scene);
      M.run(N / 2);
      q_mid = M.q();
    }
    const long force_calls = 4 * N;
    cases.push_back({"force evaluation alone", [&] {
                       for (int r = 0; r < reps; ++r) {
                         f_force.setZero();
                         for (long k = 0; k < force_calls; ++k)
                           sim::add_spring_forces(springs, q_mid.data(), f_force.data());
                       }
                     }, static_cast<double>(force_calls * reps), {}});
    std::cout << "chain: " << N << " steps per run ..." << std::endl;
    run_rounds(cases, opt.rounds);
    // The same result, checked over a short horizon: the falling chain whips chaotically, so
    // over the N timed steps the rounding differences between implementations grow to O(1).
    {
      const long C = check_steps;
      const wb::State s = wb::integrate({"RK4", wb::rk4_step}, d, wb::State(y0.head(n), y0.tail(n)), h, C);
      ch << s.q, s.v;
      S.set_state(y0.head(n), y0.tail(n)), S.run(C), fast << S.q(), S.v();
      G.set_state(y0.head(n), y0.tail(n)), G.run(C), general << G.q(), G.v();
      od = odeint::rk4(p, y0, h * static_cast<double>(C), C);
      GslRunner(ode_functions(p), GslMethod::rk4, h * static_cast<double>(C), static_cast<double>(C)).run(y0, gs);
    }
    add_rows("chain", cases, {&ch, &fast, &general, &od, &gs}, 3, 4, N, chain_agreement, chain_gsl_difference);
    chain_springs = springs.size();
    t_force = cases[5].min(), t_chain_wb = cases[1].min(), t_chain_od = cases[3].min(), t_chain_gsl = cases[4].min();
    gsl_evaluations_chain = static_cast<double>(gsl.evaluations()) / static_cast<double>(N);  // its last run's
    sink = fast[0] + ch[0] + general[0] + gs[0] + f_force[3];
  }
  report.text("Time per step: minimum over " + std::to_string(opt.rounds) +
              " interleaved rounds (median beside it). Spring: h = 0.01, q0 = 2, v0 = 0; chain: "
              "20 particles, h = 1e-3 from rest. The same result: on the spring the final "
              "states after the timed steps agree with odeint's to " + num(spring_agreement, 2) +
              "; on the chain, which whips chaotically (over "
              "the timed steps rounding differences grow to order 1), every implementation "
              "agrees with odeint after " + std::to_string(check_steps) + " steps to " +
              num(chain_agreement, 2) + " (rk4_step.csv, max_difference_to_odeint), GSL's to " +
              num(chain_gsl_difference, 2) + " (on the spring too, " + num(spring_gsl_difference, 2) + ") since its rk4 returns the two half steps of its "
              "step doubling (RK4 at h/2). Load average: " +
              machine_load() + ".");
  report.table(table);
  report.table(goals);
  report.text("Force evaluations per step: 4 for every RK4 here but GSL's, which makes " +
              num(gsl_evaluations, 3) + " on the spring and " + num(gsl_evaluations_chain, 3) +
              " on the chain (its rk4 estimates its error by step doubling, even at a fixed step).");

  // Where the chain's time goes, and why the 0.1x GSL goal is out of reach with the same
  // force code: every RK4 pays 4 F (F = one force evaluation), GSL e F with e = 11.5, so with
  // the overheads O (everything but the forces) the ratio is (4 F + O_wb) / (e F + O_gsl),
  // which is >= 4 F / (e F + O_gsl) however small O_wb gets.
  const double e = gsl_evaluations_chain, F = t_force;
  const double o_wb = t_chain_wb - 4 * F, o_od = t_chain_od - 4 * F, o_gsl = t_chain_gsl - e * F;
  Table budget({"chain, per step", "forces", "overhead", "total"});
  budget.add({"wb sim RK4 (Simulator)", "4 F = " + duration(4 * F), duration(o_wb), duration(t_chain_wb)});
  budget.add({"odeint runge_kutta4", "4 F = " + duration(4 * F), duration(o_od), duration(t_chain_od)});
  budget.add({"GSL rk4", num(e, 3) + " F = " + duration(e * F), duration(o_gsl), duration(t_chain_gsl)});
  report.text("Where the chain's time goes (minimum over the same rounds): one force evaluation "
              "alone (sim::add_spring_forces, " + std::to_string(chain_springs) + " springs) takes F = " + duration(F) +
              "; the overhead is each total minus its force evaluations.");
  report.table(budget);
  // The goal needs 4 F + O_wb <= 0.1 (e F + O_gsl), i.e. F <= (0.1 O_gsl - O_wb) / (4 - 0.1 e):
  // the F a shared kernel would have to reach (it speeds GSL up too), with no workbook overhead
  // at all and with today's.
  const double floor_ratio = 4 * F / t_chain_gsl;
  const double F_no_overhead = 0.1 * o_gsl / (4 - 0.1 * e);
  const double F_today = (0.1 * o_gsl - o_wb) / (4 - 0.1 * e);
  std::string why =
      "Why the chain misses <= 0.1x GSL: with the same force code the workbook's RK4 costs at least "
      "its 4 force evaluations, 4 F = " + duration(4 * F) + ", already " + ratio(floor_ratio) +
      " of GSL's " + duration(t_chain_gsl) + " per step, so even an integrator with no overhead at all "
      "could not go below " + ratio(floor_ratio) + ". GSL's step is " + num(e, 3) + " F + " +
      duration(o_gsl) + " of its own overhead (the step-doubling error estimate, the driver, the "
      "function-pointer calls); 0.1x of it leaves " + duration(0.1 * t_chain_gsl) +
      " for the workbook's whole step. A faster shared kernel speeds GSL up too: the goal needs "
      "4 F + O_wb <= 0.1 (" + num(e, 3) + " F + O_gsl), that is F <= " + duration(F_no_overhead) +
      " with no workbook overhead (O_wb = 0), ";
  if (F_today > 0)
    why += "F <= " + duration(F_today) + " with today's " + duration(o_wb) + "; the kernel measured here takes " +
           duration(F) + ", " + ratio(F / F_today) + " too slow.";
  else
    why += "and no F at all with today's " + duration(o_wb) + ": 0.1x GSL's own overhead (" +
           duration(0.1 * o_gsl) + ") is below it. The kernel measured here takes " + duration(F) + ".";
  report.text(why);
  return 0;
}
