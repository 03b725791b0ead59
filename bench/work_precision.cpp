// Run time against error (work-precision) on three problems:
//   spring  the 1D spring m = k = 1, q0 = 2, v0 = 0 (the article's), over 10 periods;
//   chain   a nonlinear 3D chain, 20 particles, gravity, particle 0 pinned, 1 s;
//   cloth   a small cloth 8 x 8, structural + shear, top corners pinned, gravity, 0.5 s.
// Methods, in three families:
//   workbook  the chapters' own code (ch3 forward/symplectic/backward Euler, ch4 Heun and RK4
//             through the given driver wb::integrate; ch7's linearly-implicit step) and the
//             fast path (wb::sim: the Simulator on meshes; on the spring the tight scalar
//             loops and the precomputed step matrices of a linear scene; on meshes also
//             the embedded pairs DP5(4) and RK8(7) under error control, wb/sim/adaptive.h);
//   GSL       rk2, rk4 (fixed steps), rkf45, rkck, rk8pd, msadams, msbdf, bsimp (adaptive);
//   odeint    runge_kutta4 (fixed), runge_kutta_dopri5, rosenbrock4 (adaptive).
// Every external method integrates the same first-order system with the same force code
// (problems.h). Error: the final state against GSL rk8pd at tolerance 1e-13 (checked against
// rk8pd at 1e-11 and, for the spring, the exact solution), |y - y_ref| / |y_ref|; energy drift
// |E(T) - E(0)| / (|E(0)| + T_ref(T)). Time: per run, the minimum over interleaved rounds.
#include "chapter_paths.h"
#include "gsl_runner.h"
#include "harness.h"
#include "odeint_runners.h"
#include "problems.h"
#include "scenes.h"

#include "assembly.h"
#include "euler.h"
#include "pins.h"
#include "runge_kutta.h"
#include "simulate.h"
#include "spring_1d.h"
#include "springs_3d.h"
#include "wb/sim/adaptive.h"
#include "wb/sim/oscillator.h"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>

namespace wb::bench {
namespace {

const double nan_ = std::numeric_limits<double>::quiet_NaN();

/// One run of a method at one parameter: integrates [0, T] from y0 into y; false on failure.
using Runner = std::function<bool(Eigen::VectorXd& y)>;

struct Method {
  std::string name;
  std::string family;  // "workbook", "GSL", "odeint"
  bool fixed = true;   // the parameter is a number of steps (else a tolerance)
  std::function<Runner(double param)> make;
};

struct Run {
  const Method* method;
  double param;
  Runner runner;
  double error = nan_, drift = nan_;
  Case timing;
};

struct ProblemSetup {
  std::string key, title;
  double T;
  Eigen::VectorXd y0;
  long n0;  // the first step count of the fixed-step sweeps
  std::function<double(const Eigen::VectorXd&)> energy, kinetic;
  OdeFunctions ode;
};

// ------------------------------------------------------------------ the workbook's methods

// The chapters' steps on a Dynamics, through the given driver.
Runner chapter_runner(const Dynamics& d, Step step, const std::string& name, const Eigen::VectorXd& y0,
                      double T, long N) {
  const Eigen::Index n = y0.size() / 2;
  const State start(y0.head(n), y0.tail(n));
  return [=](Eigen::VectorXd& y) {
    try {
      const State end = integrate(wb::Method{name, step, 4}, d, start, T / static_cast<double>(N), N);
      y.resize(2 * n);
      y << end.q, end.v;
      return y.allFinite();
    } catch (const Diverged&) {
      return false;
    }
  };
}

// Chapter 7's linearly-implicit step through its given driver wb::Simulation (simulate.h):
// M and P made once, f and K assembled every step (the course code).
Runner chapter7_runner(const Mesh& mesh, const Eigen::VectorXi& pinned, const Eigen::Vector3d& g,
                       const Eigen::VectorXd& y0, double T, long N) {
  // the exact spring Hessian (the equations' Jacobian), not the scene's default, on every path
  const auto sim = std::make_shared<Simulation>(
      Scene(mesh, pinned, g, T / static_cast<double>(N), 0.0, Hessian::exact));
  return [=](Eigen::VectorXd& y) {
    const Eigen::Index n = y0.size() / 2;
    MeshState s{y0.head(n), y0.tail(n)};
    try {
      for (long k = 0; k < N; ++k) s = sim->step(s);
    } catch (const Diverged&) {
      return false;
    }
    y.resize(2 * n);
    y << s.q, s.v;
    return y.allFinite();
  };
}

Runner sim_runner(const sim::Setup& scene, wb::Integrator integrator, const Eigen::VectorXd& y0,
                  double T, long N) {
  sim::Setup d = scene;
  d.integrator = integrator;
  d.hessian = sim::Hessian::exact;  // as chapter7_runner's
  d.dt = T / static_cast<double>(N);
  const auto S = std::make_shared<sim::Simulator>(d);
  return [=](Eigen::VectorXd& y) {
    const Eigen::Index n = y0.size() / 2;
    try {
      S->set_state(y0.head(n), y0.tail(n));
      S->run(N);
    } catch (const Diverged&) {
      return false;
    }
    y.resize(2 * n);
    y << S->q(), S->v();
    return y.allFinite();
  };
}

Runner adaptive_runner(const sim::Setup& scene, const sim::EmbeddedPair& pair,
                       const Eigen::VectorXd& y0, double T, double tol) {
  const auto A = std::make_shared<sim::AdaptiveNystrom>(scene, pair, tol);
  return [=](Eigen::VectorXd& y) {
    const Eigen::Index n = y0.size() / 2;
    try {
      A->set_state(y0.head(n), y0.tail(n));
      A->advance(T);
    } catch (const std::runtime_error&) {
      return false;
    }
    y.resize(2 * n);
    y << A->q(), A->v();
    return y.allFinite();
  };
}

// One workbook Method per chapter step, each run through the given driver.
template <std::size_t K>
void add_chapter_methods(std::vector<Method>& out, const Dynamics& d,
                         const std::pair<const char*, Step> (&steps)[K], const Eigen::VectorXd& y0,
                         double T) {
  for (const auto& [name, step] : steps) {
    const std::string n = name;
    const Step s = step;
    out.push_back({n, "workbook", true, [=](double N) {
                     return chapter_runner(d, s, n, y0, T, std::lround(N));
                   }});
  }
}

std::vector<Method> spring_methods(const SpringProblem& p, const ProblemSetup& setup) {
  std::vector<Method> out;
  const Spring1D spring(p.m, p.k);
  const Dynamics d = spring_dynamics(spring);
  const Eigen::VectorXd y0 = setup.y0;
  const double T = setup.T;
  const std::pair<const char*, Step> chapter[] = {{"ch3 forward Euler", forward_euler_step},
                                                  {"ch3 symplectic Euler", symplectic_euler_step},
                                                  {"ch4 Heun", heun_step},
                                                  {"ch4 RK4", rk4_step}};
  add_chapter_methods(out, d, chapter, y0, T);
  out.push_back({"ch3 backward Euler (1D form)", "workbook", true, [=](double Nd) {
                   const long N = std::lround(Nd);
                   return Runner([=](Eigen::VectorXd& y) {
                     State1D s{y0[0], y0[1]};
                     const double h = T / static_cast<double>(N);
                     for (long k = 0; k < N; ++k) s = backward_euler_1d(spring, s, h);
                     y = Eigen::Vector2d(s.q, s.v);
                     return true;
                   });
                 }});
  const double w2 = p.w2();
  out.push_back({"sim RK4 (scalar loop)", "workbook", true, [=](double Nd) {
                   const long N = std::lround(Nd);
                   return Runner([=](Eigen::VectorXd& y) {
                     double q = y0[0], v = y0[1];
                     sim::rk4_loop(w2, T / static_cast<double>(N), q, v, N);
                     y = Eigen::Vector2d(q, v);
                     return true;
                   });
                 }});
  const std::pair<const char*, wb::Integrator> maps[] = {
      {"sim forward Euler (step map)", wb::Integrator::forward_euler},
      {"sim symplectic Euler (step map)", wb::Integrator::symplectic_euler},
      {"sim backward Euler (step map)", wb::Integrator::linearly_implicit},
      {"sim Heun (step map)", wb::Integrator::heun},
      {"sim RK4 (step map)", wb::Integrator::rk4}};
  for (const auto& [name, integrator] : maps) {
    const wb::Integrator I = integrator;
    out.push_back({name, "workbook", true, [=](double Nd) {
                     const long N = std::lround(Nd);
                     return Runner([=](Eigen::VectorXd& y) {
                       // the linear scene: the step matrix computed once per run, then N products
                       const Eigen::Matrix2d S =
                           sim::step_matrix(I, sim::Oscillator{w2, 0}, T / static_cast<double>(N));
                       double q = y0[0], v = y0[1];
                       sim::apply_step_map(S, q, v, N);
                       y = Eigen::Vector2d(q, v);
                       return true;
                     });
                   }});
  }
  return out;
}

std::vector<Method> mesh_methods(const Mesh& mesh, const Eigen::VectorXi& pins, const ProblemSetup& setup) {
  std::vector<Method> out;
  const Eigen::VectorXd y0 = setup.y0;
  const double T = setup.T;
  const Dynamics d = chapter_mesh_dynamics(mesh, pins, gravity);
  const std::pair<const char*, Step> chapter[] = {{"ch3 forward Euler", forward_euler_step},
                                                  {"ch3 symplectic Euler", symplectic_euler_step},
                                                  {"ch3 backward Euler (dense)", backward_euler_step},
                                                  {"ch4 Heun", heun_step},
                                                  {"ch4 RK4", rk4_step}};
  add_chapter_methods(out, d, chapter, y0, T);
  out.push_back({"ch7 linearly-implicit", "workbook", true, [=](double N) {
                   return chapter7_runner(mesh, pins, gravity, y0, T, std::lround(N));
                 }});
  const sim::Setup scene(mesh, pins, gravity, 0.01, wb::Integrator::rk4);
  const std::pair<const char*, wb::Integrator> fast[] = {
      {"sim forward Euler", wb::Integrator::forward_euler},
      {"sim symplectic Euler", wb::Integrator::symplectic_euler},
      {"sim Heun", wb::Integrator::heun},
      {"sim RK4", wb::Integrator::rk4},
      {"sim linearly-implicit", wb::Integrator::linearly_implicit}};
  for (const auto& [name, integrator] : fast) {
    const wb::Integrator I = integrator;
    out.push_back({name, "workbook", true, [=](double N) {
                     return sim_runner(scene, I, y0, T, std::lround(N));
                   }});
  }
  // the embedded pairs under error control, in Runge-Kutta-Nystrom form (wb/sim/adaptive.h)
  for (const auto& pair : {sim::dormand_prince_54(), sim::prince_dormand_87()}) {
    out.push_back({"sim " + pair.name + " adaptive (Nystrom)", "workbook", false, [=](double tol) {
                     return adaptive_runner(scene, pair, y0, T, tol);
                   }});
  }
  return out;
}

// ------------------------------------------------------------------ GSL and odeint

std::vector<Method> gsl_methods(const ProblemSetup& setup) {
  std::vector<Method> out;
  for (GslMethod m : {GslMethod::rk2, GslMethod::rk4, GslMethod::rkf45, GslMethod::rkck,
                      GslMethod::rk8pd, GslMethod::msadams, GslMethod::msbdf, GslMethod::bsimp}) {
    const OdeFunctions f = setup.ode;
    const double T = setup.T;
    out.push_back({name(m), "GSL", fixed_step(m), [=](double param) {
                     const auto g = std::make_shared<GslRunner>(f, m, T, param);
                     const Eigen::VectorXd y0 = setup.y0;
                     return Runner([g, y0](Eigen::VectorXd& y) { return g->run(y0, y); });
                   }});
  }
  return out;
}

template <typename P>
std::vector<Method> odeint_methods(const P& p, const ProblemSetup& setup) {
  std::vector<Method> out;
  const Eigen::VectorXd y0 = setup.y0;
  const double T = setup.T;
  const P* pp = &p;
  out.push_back({"odeint runge_kutta4", "odeint", true, [=](double N) {
                   const long n = std::lround(N);
                   return Runner([=](Eigen::VectorXd& y) {
                     y = odeint::rk4(*pp, y0, T, n);
                     return y.allFinite();
                   });
                 }});
  out.push_back({"odeint runge_kutta_dopri5", "odeint", false, [=](double tol) {
                   return Runner([=](Eigen::VectorXd& y) {
                     y = odeint::dopri5(*pp, y0, T, tol);
                     return y.allFinite();
                   });
                 }});
  out.push_back({"odeint rosenbrock4", "odeint", false, [=](double tol) {
                   return Runner([=](Eigen::VectorXd& y) {
                     y = odeint::rosenbrock4(*pp, y0, T, tol);
                     return y.allFinite();
                   });
                 }});
  return out;
}

// ------------------------------------------------------------------ the sweep

struct Outcome {
  std::vector<std::unique_ptr<Run>> runs;
  Eigen::VectorXd reference;  // GSL rk8pd at 1e-13: the final state every error is measured against
  double reference_check = nan_, exact_check = nan_;
};

Outcome sweep(const ProblemSetup& setup, const std::vector<Method>& methods, const Options& opt) {
  Outcome out;
  // The reference: GSL rk8pd at 1e-13, checked against rk8pd at 1e-11.
  Eigen::VectorXd& ref = out.reference;
  Eigen::VectorXd loose;
  GslRunner(setup.ode, GslMethod::rk8pd, setup.T, 1e-13).run(setup.y0, ref);
  GslRunner(setup.ode, GslMethod::rk8pd, setup.T, 1e-11).run(setup.y0, loose);
  out.reference_check = (loose - ref).norm() / ref.norm();
  const double E0 = setup.energy(setup.y0);
  const double E_scale = std::abs(E0) + setup.kinetic(ref);
  // --quick: a smoke test (coarse sweeps, short runs); the full run measures finely.
  const double cap = opt.quick ? 0.003 : 0.15;          // the longest calibration run, s
  const double min_sample = opt.quick ? 0.0 : 2e-3;     // repeat short runs to this length
  const double fixed_growth = opt.quick ? 2.0 : std::sqrt(2.0);
  const double tol_growth = opt.quick ? 10.0 : std::sqrt(10.0);
  for (const Method& m : methods) {
    const auto t_method = Clock::now();
    int failures = 0;
    for (int k = 0; k < 60; ++k) {
      const double param = m.fixed ? std::round(static_cast<double>(setup.n0) * std::pow(fixed_growth, k))
                                   : 1e-2 * std::pow(tol_growth, -k);
      if (!m.fixed && param < 1e-13) break;
      auto run = std::make_unique<Run>();
      run->method = &m;
      run->param = param;
      try {
        run->runner = m.make(param);
      } catch (const std::exception&) {
        break;
      }
      Eigen::VectorXd y;
      bool ok = false;
      run_deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(20 * cap));
      const double t = time_once([&] {
        try {
          ok = run->runner(y);
        } catch (const std::exception&) {
          ok = false;
        }
      });
      run_deadline = Clock::time_point::max();
      if (ok) {
        run->error = (y - ref).norm() / ref.norm();
        run->drift = std::abs(setup.energy(y) - E0) / E_scale;
      }
      const bool useful = ok && run->error < 0.5 && !std::isnan(run->error);
      if (useful) {
        Runner r = run->runner;
        const double inner = std::max(1.0, std::ceil(min_sample / std::max(t, 1e-9)));
        run->timing = Case{m.name, [r, inner] {
                             Eigen::VectorXd yy;
                             for (int i = 0; i < static_cast<int>(inner); ++i) r(yy);
                           },
                           inner, {}};
        const double err = run->error;
        out.runs.push_back(std::move(run));
        if (err < 1e-11) break;  // at the reference's accuracy
      } else if (++failures > 12) {
        break;  // never converging (or never stable) in this range
      }
      if (t > cap) break;
    }
    if (std::getenv("WB_BENCH_VERBOSE"))
      std::cout << "  " << m.name << ": " << duration(seconds(Clock::now() - t_method)) << std::endl;
  }
  std::vector<Case> cases;
  for (auto& r : out.runs) cases.push_back(r->timing);
  std::cout << setup.key << ": timing " << cases.size() << " runs in " << opt.rounds << " rounds ..."
            << std::endl;
  run_rounds(cases, opt.rounds, /*warm_up=*/false);
  for (std::size_t i = 0; i < cases.size(); ++i) out.runs[i]->timing = cases[i];
  return out;
}

// The cheapest measured run of a family with error <= target.
const Run* fastest(const Outcome& o, const std::string& family, double target) {
  const Run* best = nullptr;
  for (const auto& r : o.runs)
    if (r->method->family == family && r->error <= target &&
        (!best || r->timing.min() < best->timing.min()))
      best = r.get();
  return best;
}

void report_problem(const ProblemSetup& setup, const Outcome& o, const Options& opt, Report& report,
                    Csv& csv, Table& goal) {
  for (const auto& r : o.runs) {
    csv << setup.key << r->method->name << r->method->family << (r->method->fixed ? "steps" : "tolerance")
        << r->param << r->error << r->drift << r->timing.min() << r->timing.median();
    csv.end_row();
  }
  std::string text = setup.title + ". Reference: GSL rk8pd at 1e-13; rk8pd at 1e-11 differs from it by " +
                     num(o.reference_check, 2) + " (relative)";
  if (!std::isnan(o.exact_check)) text += ", the exact solution by " + num(o.exact_check, 2);
  text += ". Time per run: minimum over " + std::to_string(opt.rounds) +
          " interleaved rounds; the cheapest measured run reaching each target (step counts grow "
          "by " + std::string(opt.quick ? "2" : "sqrt 2") + ", tolerances by " +
          (opt.quick ? "10" : "sqrt 10") + " between runs). Drift: that run's energy drift "
          "|E(T) - E(0)| / (|E(0)| + T_ref(T)). Ratios above 1: the workbook is faster.";
  report.text(text);
  Table t({"target error", "workbook (fastest)", "time", "drift", "GSL (fastest)", "time", "drift",
           "GSL / wb", "odeint (fastest)", "time", "drift", "odeint / wb"});
  for (int e = 2; e <= 8; ++e) {
    const double target = std::pow(10.0, -e);
    const Run* w = fastest(o, "workbook", target);
    const Run* g = fastest(o, "GSL", target);
    const Run* d = fastest(o, "odeint", target);
    const auto nm = [](const Run* r) { return r ? r->method->name : std::string("(none reached it)"); };
    const auto tm = [](const Run* r) { return r ? duration(r->timing.min()) : std::string("-"); };
    const auto rt = [&](const Run* r) {
      return r && w ? ratio(r->timing.min() / w->timing.min()) : std::string("-");
    };
    const auto dr = [](const Run* r) { return r ? num(r->drift, 2) : std::string("-"); };
    t.add({"1e-" + std::to_string(e), nm(w), tm(w), dr(w), nm(g), tm(g), dr(g), rt(g), nm(d), tm(d),
           dr(d), rt(d)});
    std::string verdict = "-";
    if (w) {
      const bool best = (!g || w->timing.min() <= g->timing.min()) && (!d || w->timing.min() <= d->timing.min());
      verdict = best ? "workbook fastest" : std::string("slower than ") +
                                               (g && g->timing.min() < w->timing.min() &&
                                                        (!d || g->timing.min() <= d->timing.min())
                                                    ? g->method->name
                                                    : d->method->name);
    }
    goal.add({setup.key, "1e-" + std::to_string(e), verdict});
  }
  report.table(t);
}

void write_plot_data(const ProblemSetup& setup, const Outcome& o, const Options& opt) {
  for (const std::string family : {"workbook", "GSL", "odeint"}) {
    std::map<std::string, std::vector<const Run*>> by_method;
    std::vector<std::string> order;
    for (const auto& r : o.runs)
      if (r->method->family == family) {
        if (!by_method.count(r->method->name)) order.push_back(r->method->name);
        by_method[r->method->name].push_back(r.get());
      }
    std::string body;
    for (const auto& name : order) {
      if (!body.empty()) body += "\n\n";  // gnuplot: one index block per method
      body += "\"" + name + "\" time error drift param\n";
      for (const Run* r : by_method[name]) {
        char line[160];
        std::snprintf(line, sizeof line, "%.6g %.6g %.6g %.6g\n", r->timing.min(), r->error,
                      std::max(r->drift, 1e-17), r->param);
        body += line;
      }
    }
    const std::string path = opt.out + "/wp_" + setup.key + "_" + family + ".dat";
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (f) {
      std::fputs(body.c_str(), f);
      std::fclose(f);
    }
  }
}

}  // namespace
}  // namespace wb::bench

int main(int argc, char** argv) {
  using namespace wb::bench;
  namespace sim = wb::sim;
  const Options opt = parse_options(argc, argv, "bench_work_precision",
                                    "work-precision: the workbook vs GSL vs Boost.Odeint");
  Report report(opt, "work_precision", "Run time against error (work-precision)");
  report.text("Load average at start: " + machine_load() + ".");
  Csv csv(opt, "work_precision", {"problem", "method", "family", "parameter", "value", "error",
                                  "energy_drift", "time_min", "time_median"});
  Table goal({"problem", "target", "workbook's best method"});

  {  // the 1D spring
    const SpringProblem p;
    ProblemSetup s{"spring", "1D spring (m = k = 1, q0 = 2, v0 = 0) over 10 periods", 20 * M_PI,
                   Eigen::Vector2d(2.0, 0.0), 64, {}, {}, ode_functions(p)};
    s.ode.deadline = &run_deadline;
    s.energy = [p](const Eigen::VectorXd& y) { return p.energy(y.data()); };
    s.kinetic = [p](const Eigen::VectorXd& y) { return p.kinetic(y.data()); };
    std::vector<Method> methods = spring_methods(p, s);
    for (auto& m : gsl_methods(s)) methods.push_back(m);
    for (auto& m : odeint_methods(p, s)) methods.push_back(m);
    Outcome o = sweep(s, methods, opt);
    // the exact solution at T = 10 periods is the start state
    o.exact_check = (o.reference - s.y0).norm() / s.y0.norm();
    report_problem(s, o, opt, report, csv, goal);
    write_plot_data(s, o, opt);
  }
  const auto mesh_problem = [&](const std::string& key, const std::string& title, const wb::Mesh& mesh,
                                const Eigen::VectorXi& pins, double T, long n0) {
    const sim::Setup scene(mesh, pins, gravity, 0.01, wb::Integrator::rk4);
    const MeshProblem p(scene);
    const Eigen::VectorXd q0 = wb::flatten(mesh.X);
    Eigen::VectorXd y0(2 * q0.size());
    y0 << q0, Eigen::VectorXd::Zero(q0.size());
    ProblemSetup s{key, title, T, y0, n0, {}, {}, ode_functions(p)};
    s.ode.deadline = &run_deadline;
    s.energy = [&p](const Eigen::VectorXd& y) { return p.energy(y.data()); };
    s.kinetic = [&p](const Eigen::VectorXd& y) { return p.kinetic(y.data()); };
    std::vector<Method> methods = mesh_methods(mesh, pins, s);
    for (auto& m : gsl_methods(s)) methods.push_back(m);
    for (auto& m : odeint_methods(p, s)) methods.push_back(m);
    const Outcome o = sweep(s, methods, opt);
    report_problem(s, o, opt, report, csv, goal);
    write_plot_data(s, o, opt);
  };
  mesh_problem("chain", "Nonlinear 3D chain (20 particles, k = 50 N/m, m = 0.01 kg, 0.05 m apart, "
               "particle 0 pinned, gravity) over 1 s", wp_chain(), wp_chain_pins(), 1.0, 64);
  mesh_problem("cloth", "Small cloth (8 x 8, 0.5 m, k = 20 / 5 N/m, 0.1 kg, top corners pinned, "
               "gravity) over 0.5 s", wp_cloth(), wp_cloth_pins(), 0.5, 64);
  report.text("Is the workbook's best method the fastest at each target?");
  report.table(goal);
  return 0;
}
