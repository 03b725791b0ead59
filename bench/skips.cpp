// Skip what a scene does not need: each of the Simulator's skips on and off (wb::sim::Skips),
// on a scene where it applies, timed side by side in interleaved rounds (minimum per step).
// Both runs take the same steps from the same state; their final states are compared.
#include "harness.h"
#include "scenes.h"

#include <iostream>

namespace wb::bench {
namespace {

struct Skip {
  std::string name, scene;
  sim::Setup desc;
  void (*off)(sim::Skips&);
  long steps;
};

}  // namespace
}  // namespace wb::bench

int main(int argc, char** argv) {
  using namespace wb::bench;
  namespace sim = wb::sim;
  const Options opt = parse_options(argc, argv, "bench_skips", "each skip of wb::sim on and off");
  Report report(opt, "skips", "Skip what a scene does not need");
  Csv csv(opt, "skips", {"skip", "scene", "steps", "per_step_skip_on", "per_step_skip_off",
                         "saving_percent", "max_state_difference"});
  Table table({"skip", "scene", "skip on", "skip off", "saving", "same states (max diff)"});
  const int N = opt.quick ? 16 : 32;
  const std::string grid = std::to_string(N) + "^2";
  const wb::Scene hanging = scaling_cloth(N);  // the cloth of the scaling benchmark (scenes.h)
  const wb::Mesh& cloth = hanging.mesh;
  const Eigen::VectorXi& pins = hanging.pinned;
  const Eigen::VectorXi none(0);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const double explicit_dt = 2e-4;  // below the explicit methods' bound 2 / omega_max ~ 7e-4
  const long explicit_steps = opt.quick ? 50 : 400, implicit_steps = opt.quick ? 4 : 20;
  const auto desc = [&](const wb::Mesh& m, const Eigen::VectorXi& p, const Eigen::Vector3d& g, double dt,
                        wb::Integrator I, sim::Solver solver = sim::Solver::ldlt) {
    sim::Setup d(m, p, g, dt, I);
    d.solver = solver;
    // the implicit scenes: each spring's Hessian projected to its positive part, so that
    // M - dt^2 K stays positive definite when the falling cloth compresses springs (CG needs it)
    d.hessian = sim::Hessian::projected;
    return d;
  };
  wb::Mesh linear_cloth = cloth;
  linear_cloth.l0.setZero();
  std::vector<Skip> skips = {
      {"no stiffness assembly (explicit integrator)", "cloth " + grid + ", pinned, symplectic Euler",
       desc(cloth, pins, gravity, explicit_dt, wb::Integrator::symplectic_euler),
       [](sim::Skips& s) { s.stiffness = false; }, explicit_steps},
      {"no stiffness assembly (explicit integrator)", "cloth " + grid + ", pinned, RK4",
       desc(cloth, pins, gravity, explicit_dt, wb::Integrator::rk4),
       [](sim::Skips& s) { s.stiffness = false; }, explicit_steps},
      {"no reduction (nothing pinned)", "cloth " + grid + ", no pins, implicit, CG",
       desc(cloth, none, gravity, 1.0 / 60, wb::Integrator::linearly_implicit, sim::Solver::cg),
       [](sim::Skips& s) { s.reduction = false; }, implicit_steps},
      {"no damping term, no velocity stages (alpha = 0)", "cloth " + grid + ", pinned, RK4",
       desc(cloth, pins, gravity, explicit_dt, wb::Integrator::rk4),
       [](sim::Skips& s) { s.zero_damping = false; }, explicit_steps},
      {"no damping term, no velocity stages (alpha = 0)", "cloth " + grid + ", pinned, Heun",
       desc(cloth, pins, gravity, explicit_dt / 4, wb::Integrator::heun),
       [](sim::Skips& s) { s.zero_damping = false; }, explicit_steps},
      {"no gravity term (g = 0)", "cloth " + grid + ", pinned, g = 0, symplectic Euler",
       desc(cloth, pins, zero, explicit_dt, wb::Integrator::symplectic_euler),
       [](sim::Skips& s) { s.zero_gravity = false; }, explicit_steps},
      {"pattern and symbolic analysis once", "cloth " + grid + ", pinned, implicit, LDLT",
       desc(cloth, pins, gravity, 1.0 / 60, wb::Integrator::linearly_implicit, sim::Solver::ldlt),
       [](sim::Skips& s) { s.pattern = false; }, implicit_steps},
      {"pattern once", "cloth " + grid + ", pinned, implicit, CG",
       desc(cloth, pins, gravity, 1.0 / 60, wb::Integrator::linearly_implicit, sim::Solver::cg),
       [](sim::Skips& s) { s.pattern = false; }, implicit_steps},
      {"constant matrix factorised once (linear scene)", "linear cloth " + grid + " (l0 = 0), pinned, LDLT",
       desc(linear_cloth, pins, gravity, 1.0 / 60, wb::Integrator::linearly_implicit, sim::Solver::ldlt),
       [](sim::Skips& s) { s.constant_matrix = false; }, implicit_steps},
  };
  // A saving of a few percent needs many short samples: three times the rounds (the minimum of
  // many short samples is what a burst of load on the shared machine cannot spoil).
  const int rounds = opt.quick ? opt.rounds : 3 * opt.rounds;
  for (const Skip& s : skips) {
    sim::Setup off = s.desc;
    s.off(off.skips);
    sim::Simulator on_sim(s.desc), off_sim(off);
    const Eigen::VectorXd q0 = on_sim.q(), v0 = Eigen::VectorXd::Zero(q0.size());
    std::vector<Case> cases = {
        {"on", [&] { on_sim.set_state(q0, v0); on_sim.run(s.steps); }, static_cast<double>(s.steps), {}},
        {"off", [&] { off_sim.set_state(q0, v0); off_sim.run(s.steps); }, static_cast<double>(s.steps), {}}};
    std::cout << s.name << " / " << s.scene << " ..." << std::endl;
    run_rounds(cases, rounds);
    const double diff = std::max((on_sim.q() - off_sim.q()).cwiseAbs().maxCoeff(),
                                 (on_sim.v() - off_sim.v()).cwiseAbs().maxCoeff());
    const double saving = 100 * (1 - cases[0].min() / cases[1].min());
    csv << s.name << s.scene << s.steps << cases[0].min() << cases[1].min() << saving << diff;
    csv.end_row();
    table.add({s.name, s.scene, duration(cases[0].min()), duration(cases[1].min()),
               num(saving, 2) + "% (" + ratio(cases[1].min() / cases[0].min()) + ")", num(diff, 2)});
  }
  report.text("Each skip of wb::sim::Skips on (the default) and off, per step (implicit scenes: "
              "dt = 1/60, projected spring Hessian, CG with block-Jacobi): minimum over " +
              std::to_string(rounds) + " interleaved rounds. Saving = 1 - on / off. The "
              "final states of both runs are compared (the skips change no math; the RK "
              "velocity stages and a CG run to 1e-8 change rounding only). Load average: " +
              machine_load() + ".");
  report.table(table);
  return 0;
}
