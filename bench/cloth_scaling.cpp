// Implicit cloth at scale: the hanging cloth (bench/scenes.h) at N = 16, 32, 64, 128, per
// step and per phase (assembly, factorisation or preconditioner, solve):
//   (a) the baseline most course code does: chapter 6/7's recipe every step, i.e. triplets
//       and setFromTriplets for K, P (M - dt^2 K) P^T by sparse products, SimplicialLDLT::compute
//       (ordering + symbolic + numeric) and a solve;
//   (b) the workbook's path (wb::sim::Simulator): pattern and symbolic analysis once, values
//       refilled through precomputed indices, no allocation in the step; LDL^T with the
//       pattern reused, or CG warm-started from v^t to the relative residual 1e-8 with a
//       block-Jacobi preconditioner or an aggregation multigrid one (multigrid.h: its
//       hierarchy built once, its coarse matrices refilled each step); and the solver the
//       Simulator picks by timing the three on its first 9 steps ("automatic").
// Every variant runs the same steps from the same rest state and solves the same system; times
// are per step, the minimum over interleaved rounds (the median beside it).
//
// The system: each spring's Hessian projected to its positive part (1 - l0/l clamped at 0), for
// every variant, the baseline included. With chapter 5's exact Hessian a compressed spring
// makes M - dt^2 K indefinite as soon as dt^2 k (l0/l - 1) > m, i.e. for a compression of
// 0.02% on the 128^2 cloth; the hanging cloth compresses near its pins within ~15 steps, and
// CG then stalls (tests/sim checks the exact-Hessian fast path against chapter 7 instead).
#include "harness.h"
#include "scenes.h"

#include "assembly.h"
#include "pins.h"
#include "simulate.h"

#include <Eigen/SparseCholesky>

#include <algorithm>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

namespace wb::bench {
namespace {

// As chapter 6's assemble_stiffness (36 triplets a spring, setFromTriplets), with chapter 5's
// Hessian H = k (u u^T + (1 - l0/l)(I - u u^T)) projected: 1 - l0/l clamped at 0.
Eigen::SparseMatrix<double> projected_stiffness(const Eigen::VectorXd& q, const Mesh& mesh) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(36 * mesh.springs()));
  for (Eigen::Index j = 0; j < mesh.springs(); ++j) {
    const int v[2] = {mesh.E(j, 0), mesh.E(j, 1)};
    const Eigen::Vector3d dx = q.segment<3>(3 * v[1]) - q.segment<3>(3 * v[0]);
    const double l = dx.norm();
    const Eigen::Vector3d u = dx / l;
    const Eigen::Matrix3d uuT = u * u.transpose();
    const Eigen::Matrix3d H =
        mesh.k[j] * (uuT + std::max(0.0, 1 - mesh.l0[j] / l) * (Eigen::Matrix3d::Identity() - uuT));
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        entries.emplace_back(3 * v[r / 3] + r % 3, 3 * v[c / 3] + c % 3,
                             (r / 3 == c / 3 ? -1.0 : 1.0) * H(r % 3, c % 3));  // K_j = -[H -H; -H H]
  }
  Eigen::SparseMatrix<double> K(q.size(), q.size());
  K.setFromTriplets(entries.begin(), entries.end());
  return K;
}

// (a): chapter 7's reduced step, written out to time its phases.
struct Baseline {
  Scene scene;
  Eigen::SparseMatrix<double> M, P, PT;
  Eigen::VectorXd q, v;
  sim::PhaseTimes t;
  double residual = 0;

  explicit Baseline(const Scene& s) : scene(s) {
    M = mass_matrix(scene.mesh.m);
    P = selection_matrix(static_cast<int>(scene.mesh.vertices()), scene.pinned);
    PT = P.transpose();
    reset();
  }
  void reset() {
    q = flatten(scene.mesh.X);
    v = Eigen::VectorXd::Zero(q.size());
    t = sim::PhaseTimes{};
  }
  void step() {
    const Mesh& mesh = scene.mesh;
    const double dt = scene.dt;
    auto t0 = Clock::now();
    const Eigen::VectorXd f =
        assemble_forces(q, mesh.E, mesh.l0, mesh.k) + gravity_forces(q, mesh.m, scene.g);
    const Eigen::SparseMatrix<double> K = projected_stiffness(q, mesh);
    const Eigen::SparseMatrix<double> A = P * (M - dt * dt * K) * PT;
    auto t1 = Clock::now();
    t.assembly += seconds(t1 - t0);
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() != Eigen::Success) throw std::runtime_error("baseline: factorisation failed");
    auto t2 = Clock::now();
    t.factorisation += seconds(t2 - t1);
    const Eigen::VectorXd b = P * (M * v) + dt * (P * f);
    const Eigen::VectorXd v_hat = solver.solve(b);
    v = PT * v_hat;
    q += dt * v;
    t.solve += seconds(Clock::now() - t2);
    ++t.steps;
    residual = (b - A * v_hat).norm() / b.norm();
  }
};

struct Variant {
  std::string name;
  std::unique_ptr<Baseline> baseline;
  std::unique_ptr<sim::Simulator> sim;
  std::vector<sim::PhaseTimes> per_round;  // phase times of each timed run
  Eigen::VectorXd q_end;
};

std::unique_ptr<sim::Simulator> make_sim(const Scene& scene, sim::Solver solver,
                                         sim::PreconditionedCG::Preconditioner pre) {
  sim::Setup d(scene);
  d.solver = solver;
  d.preconditioner = pre;
  d.cg_tolerance = 1e-8;
  d.hessian = sim::Hessian::projected;
  d.time_phases = true;
  return std::make_unique<sim::Simulator>(d);
}

// The least-squares line log t = log c + p log n: returns (p, c).
std::pair<double, double> fit_power(const std::vector<double>& n, const std::vector<double>& t) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double k = static_cast<double>(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = std::log(n[i]), y = std::log(t[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double p = (k * sxy - sx * sy) / (k * sxx - sx * sx);
  return {p, std::exp((sy - p * sx) / k)};
}

}  // namespace
}  // namespace wb::bench

int main(int argc, char** argv) {
  using namespace wb::bench;
  namespace sim = wb::sim;
  const Options opt = parse_options(argc, argv, "bench_cloth_scaling",
                                    "implicit cloth 16^2..128^2: baseline vs the workbook's path");
  const std::vector<int> sizes = opt.quick ? std::vector<int>{16, 32, 64}
                                           : std::vector<int>{16, 32, 64, 128};
  const auto steps_for = [&](int N) {
    if (opt.quick) return N <= 16 ? 8 : (N <= 32 ? 4 : 2);
    return N <= 16 ? 40 : (N <= 32 ? 20 : (N <= 64 ? 10 : 4));
  };
  Report report(opt, "cloth_scaling", "Implicit cloth at scale");
  report.text("Hanging cloth N x N (structural k = 1000, shear k = 100 N/m, 1 kg, top corners "
              "pinned, gravity, dt = 1/60 s), the same steps from rest for every variant, each "
              "spring's Hessian projected to its positive part (so that M - dt^2 K is positive "
              "definite and CG applies; the baseline assembles the same matrix). Time "
              "per step: minimum over " + std::to_string(opt.rounds) +
              " interleaved rounds (median in the CSV). Load average at start: " +
              machine_load() + ".");
  Csv csv(opt, "cloth_scaling",
          {"N", "vertices", "unknowns", "variant", "steps", "time_per_step_min",
           "time_per_step_median", "assembly", "factorisation", "solve", "cg_iterations_per_step",
           "relative_residual", "max_state_difference_vs_baseline"});
  Table phases({"N", "unknowns", "variant", "assembly", "factor/precond", "solve", "per step",
                "CG it/step", "residual", "vs (a)"});
  Table summary({"N", "unknowns", "(a) baseline", "(b) LDLT", "(b) CG block-Jacobi",
                 "(b) CG multigrid", "(b) automatic chose", "speedup (a) / best (b)",
                 "(a) / best of LDLT, CG-BJ"});
  std::vector<double> ns, best_times, ldlt_times, cg_times, mg_times, base_times, pair_times;

  for (int N : sizes) {
    const wb::Scene scene = scaling_cloth(N);
    const int steps = steps_for(N);
    std::vector<Variant> variants;
    variants.push_back({"(a) baseline", std::make_unique<Baseline>(scene), nullptr, {}, {}});
    using P = sim::PreconditionedCG::Preconditioner;
    variants.push_back({"(b) LDLT", nullptr, make_sim(scene, sim::Solver::ldlt, P::block_jacobi), {}, {}});
    variants.push_back({"(b) CG block-Jacobi", nullptr, make_sim(scene, sim::Solver::cg, P::block_jacobi), {}, {}});
    variants.push_back({"(b) CG multigrid", nullptr, make_sim(scene, sim::Solver::cg, P::multigrid), {}, {}});
    variants.push_back({"(b) automatic", nullptr, make_sim(scene, sim::Solver::automatic, P::block_jacobi), {}, {}});
    variants.back().sim->run(9);  // the automatic choice: its 9 trial steps, before timing
    std::vector<Case> cases;
    for (Variant& var : variants) {
      Variant* vp = &var;
      cases.push_back({var.name, [vp, steps]() {
                         if (vp->baseline) {
                           vp->baseline->reset();
                           for (int s = 0; s < steps; ++s) vp->baseline->step();
                           vp->per_round.push_back(vp->baseline->t);
                           vp->q_end = vp->baseline->q;
                         } else {
                           sim::Simulator& S = *vp->sim;
                           S.set_state(wb::flatten(S.scene().mesh.X), Eigen::VectorXd::Zero(S.q().size()));
                           S.reset_times();
                           S.run(steps);
                           vp->per_round.push_back(S.times());
                           vp->q_end = S.q();
                         }
                       },
                       static_cast<double>(steps), {}});
    }
    std::cout << "N = " << N << ": " << steps << " steps per run ..." << std::endl;
    run_rounds(cases, opt.rounds, /*warm_up=*/false);
    const int unknowns = 3 * (N * N - static_cast<int>(scene.pinned.size()));
    const Eigen::VectorXd& q_ref = variants[0].q_end;
    double t_base = 0, t_ldlt = 0, t_cg = 0, t_mg = 0;
    std::string chosen;
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const Variant& var = variants[i];
      const Case& c = cases[i];
      // the phases of the fastest round
      const std::size_t best_round = static_cast<std::size_t>(
          std::min_element(c.samples.begin(), c.samples.end()) - c.samples.begin());
      const sim::PhaseTimes& pt = var.per_round[best_round];
      const double per = static_cast<double>(steps);
      const double residual = var.baseline ? var.baseline->residual : var.sim->last_residual();
      const double diff = (var.q_end - q_ref).cwiseAbs().maxCoeff();
      const double it = static_cast<double>(pt.iterations) / per;
      if (i == 0) t_base = c.min();
      if (var.name == "(b) LDLT") t_ldlt = c.min();
      if (var.name == "(b) CG block-Jacobi") t_cg = c.min();
      if (var.name == "(b) CG multigrid") t_mg = c.min();
      if (var.name == "(b) automatic")
        chosen = var.sim->solver_description();
      csv << N << N * N << unknowns << var.name << steps << c.min() << c.median()
          << pt.assembly / per << pt.factorisation / per << pt.solve / per << it << residual
          << diff;
      csv.end_row();
      phases.add({std::to_string(N), std::to_string(unknowns), var.name, duration(pt.assembly / per),
                  duration(pt.factorisation / per), duration(pt.solve / per), duration(c.min()),
                  it > 0 ? num(it) : "", num(residual, 2), i == 0 ? "" : ratio(t_base / c.min())});
    }
    const double t_best = std::min({t_ldlt, t_cg, t_mg}), t_pair = std::min(t_ldlt, t_cg);
    const char* fastest = t_best == t_ldlt ? "LDLT" : t_best == t_cg ? "CG, block-Jacobi" : "CG, multigrid";
    summary.add({std::to_string(N), std::to_string(unknowns), duration(t_base), duration(t_ldlt),
                 duration(t_cg), duration(t_mg), chosen + " (fastest measured: " + fastest + ")",
                 ratio(t_base / t_best), ratio(t_base / t_pair)});
    ns.push_back(unknowns), best_times.push_back(t_best), ldlt_times.push_back(t_ldlt),
        cg_times.push_back(t_cg), mg_times.push_back(t_mg), base_times.push_back(t_base),
        pair_times.push_back(t_pair);
  }
  {  // gnuplot: one index block per variant (unknowns, time per step)
    const std::pair<const char*, const std::vector<double>*> series[] = {
        {"(a) baseline: triplets + SimplicialLDLT::compute", &base_times},
        {"(b) LDLT, pattern and analysis reused", &ldlt_times},
        {"(b) CG, block-Jacobi, warm start", &cg_times},
        {"(b) CG, multigrid, warm start", &mg_times}};
    std::ofstream dat(opt.out + "/cloth_scaling.dat");
    for (const auto& [name, times] : series) {
      dat << (name == series[0].first ? "" : "\n\n") << '"' << name << "\" unknowns time\n";
      for (std::size_t i = 0; i < ns.size(); ++i) dat << ns[i] << ' ' << (*times)[i] << '\n';
    }
  }
  report.text("Per phase (the phases of each variant's fastest round, per step):");
  report.table(phases);
  report.table(summary);

  // the cost growth over the largest sizes (32^2 to 128^2, or 16^2 to 64^2 in --quick)
  const std::size_t from = ns.size() >= 3 ? ns.size() - 3 : 0;
  const auto tail = [&](const std::vector<double>& x) {
    return std::vector<double>(x.begin() + static_cast<long>(from), x.end());
  };
  const auto [p_best, c_best] = fit_power(tail(ns), tail(best_times));
  const auto [p_ldlt, c_ldlt] = fit_power(tail(ns), tail(ldlt_times));
  const auto [p_cg, c_cg] = fit_power(tail(ns), tail(cg_times));
  const auto [p_mg, c_mg] = fit_power(tail(ns), tail(mg_times));
  const auto [p_pair, c_pair] = fit_power(tail(ns), tail(pair_times));
  const auto [p_base, c_base] = fit_power(tail(ns), tail(base_times));
  const std::string range = std::to_string(sizes[from]) + "^2 to " + std::to_string(sizes.back()) + "^2";
  Table fit({"variant", "fitted exponent p (time ~ n^p), " + range, "goal"});
  fit.add({"(a) baseline", num(p_base), ""});
  fit.add({"(b) LDLT", num(p_ldlt), ""});
  fit.add({"(b) CG block-Jacobi", num(p_cg), ""});
  fit.add({"(b) CG multigrid", num(p_mg), ""});
  fit.add({"(b) best of LDLT and CG block-Jacobi", num(p_pair), ""});
  fit.add({"(b) best at each size", num(p_best), p_best <= 1.3 ? "<= 1.3: met" : "<= 1.3: NOT met"});
  report.table(fit);
  for (std::size_t i = 0; i < ns.size(); ++i)
    if (sizes[i] == 64)
      report.text("At 64^2: (a) " + duration(base_times[i]) + " per step, (b) " +
                  duration(best_times[i]) + ": " + ratio(base_times[i] / best_times[i]) +
                  " faster (goal >= 10x).");
  Csv fitcsv(opt, "cloth_scaling_fit", {"variant", "exponent", "coefficient", "from_unknowns", "to_unknowns"});
  const std::pair<const char*, std::pair<double, double>> fits[] = {
      {"baseline", {p_base, c_base}}, {"ldlt", {p_ldlt, c_ldlt}}, {"cg", {p_cg, c_cg}},
      {"multigrid", {p_mg, c_mg}}, {"ldlt_or_cg", {p_pair, c_pair}}, {"best", {p_best, c_best}}};
  for (const auto& [name, pc] : fits) {
    fitcsv << name << pc.first << pc.second << ns[from] << ns.back();
    fitcsv.end_row();
  }
  return 0;
}
