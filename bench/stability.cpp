// Stability, measured (no timings): the numbers behind tests/sim/test_stability.cpp, as tables
// and the plot of the largest stable dt against stiffness.
//   1. the largest stable z = h w on the 1D spring, by bisection over runs of chapter 3/4's
//      steps (wb::integrate reports wb::Diverged): symplectic Euler (theory 2), RK4 (2 sqrt 2);
//      forward Euler and Heun grow at every z, backward Euler decays;
//   2. the largest stable dt of a nonlinear chain against its stiffness k, measured by bisection
//      over runs of the Simulator, over the theory of the linearised top mode;
//   3. the stiff cloth (k = 1e2 ... 1e8, dt = 1/30): the linearly-implicit step's energy with the
//      exact Hessian, the projected one, and the projected one with the energy safeguard;
//   4. explicit methods on the stiff cloth: the reported failure (step, stable-dt bound);
//   5. symplectic Euler's energy band over 1e8 steps.
#include "harness.h"
#include "scenes.h"

#include "euler.h"
#include "runge_kutta.h"
#include "spring_1d.h"
#include "wb/sim/oscillator.h"
#include "wb/mode_stability.h"
#include "wb/sim/simulator.h"
#include "wb/step_check.h"

#include <cmath>
#include <iostream>

int main(int argc, char** argv) {
  using namespace wb::bench;
  namespace sim = wb::sim;
  const Options opt = parse_options(argc, argv, "bench_stability", "stability measured against theory");
  Report report(opt, "stability", "Stability: measured against theory");

  // 1. the spring
  {
    const wb::Spring1D spring(0.5, 2.0);
    const double w = 2.0;
    const auto stable_run = [&](wb::Step step, double z) {
      wb::IntegrateOptions o;
      o.energy_growth = 1e6;
      try {
        wb::integrate({"m", step, 4}, wb::spring_dynamics(spring), wb::to_state({0.7, -0.3}), z / w, 4000, o);
        return true;
      } catch (const wb::Diverged&) {
        return false;
      }
    };
    Table t({"method", "largest stable z = h w (measured)", "theory", "measured / theory"});
    Csv csv(opt, "stability_z", {"method", "measured_z", "theory_z"});
    const std::pair<const char*, wb::Step> bounded[] = {{"symplectic Euler (ch3)", wb::symplectic_euler_step},
                                                        {"RK4 (ch4)", wb::rk4_step}};
    const double theories[] = {2.0, 2 * std::sqrt(2.0)};
    for (int i = 0; i < 2; ++i) {
      const wb::Step step = bounded[i].second;
      const double z = wb::bisect_largest_stable([&](double x) { return stable_run(step, x); }, 1.0, 4.0, 1e-6);
      t.add({bounded[i].first, num(z, 6), num(theories[i], 6), num(z / theories[i], 6)});
      csv << bounded[i].first << z << theories[i];
      csv.end_row();
    }
    // forward Euler, Heun: the smallest one-step energy growth over z = 0.01 ... 10
    const wb::Dynamics d = wb::spring_dynamics(spring);
    const auto growth = [&](wb::Step step, double z) {
      const wb::State y0 = wb::to_state({0.7, -0.3});
      return d.energy(wb::integrate({"m", step, 4}, d, y0, z / w, 1)) / d.energy(y0);
    };
    const std::pair<const char*, wb::Step> growing[] = {{"forward Euler (ch3)", wb::forward_euler_step},
                                                        {"Heun (ch4)", wb::heun_step},
                                                        {"backward Euler (ch3)", wb::backward_euler_step}};
    for (const auto& [name, step] : growing) {
      double lo = 1e300, hi = 0;
      for (int e = -8; e <= 4; ++e) {
        const double g = growth(step, std::pow(10.0, e / 4.0));
        lo = std::min(lo, g), hi = std::max(hi, g);
      }
      const bool grows = lo > 1;
      t.add({name, grows ? "none: grows at every z" : "every z: decays", "-",
             grows ? "energy grows by " + num(lo - 1, 2) + " or more a step, z = 0.01 ... 10"
                   : "energy shrinks by " + num(1 - hi, 2) + " or more a step, z = 0.01 ... 10"});
    }
    report.text("The 1D spring (m = 0.5, k = 2), runs of 4000 steps from (0.7, -0.3) through the "
                "given driver, unstable when it reports wb::Diverged (energy above 1e6 times the "
                "start's); bisection to 1e-6.");
    report.table(t);
  }

  // 2. the largest stable dt of a chain against its stiffness
  {
    Csv csv(opt, "stability_dt", {"integrator", "k", "omega_max", "theory_dt", "measured_dt", "ratio"});
    Table t({"integrator", "k", "omega_max", "theory dt", "measured dt", "measured / theory"});
    const std::vector<double> ks = opt.quick ? std::vector<double>{1e1, 1e3, 1e5}
                                             : std::vector<double>{1e1, 1e2, 1e3, 1e4, 1e5, 1e6};
    const int steps = opt.quick ? 1000 : 3000;
    std::string unstable_note;
    for (wb::Integrator I : {wb::Integrator::symplectic_euler, wb::Integrator::rk4,
                              wb::Integrator::forward_euler, wb::Integrator::heun,
                              wb::Integrator::linearly_implicit}) {
      for (double k : ks) {
        sim::Setup d(wb::chain(12, 0.1, k, 0.02), Eigen::VectorXi::Constant(1, 0),
                         Eigen::Vector3d::Zero(), 1e-3, I);
        const sim::Simulator probe(d);
        const double omega = probe.max_frequency();
        Eigen::VectorXd q0 = probe.q();
        for (Eigen::Index i = 3; i < q0.size(); ++i) q0[i] += 1e-4 * std::sin(1.9 * static_cast<double>(i));
        const auto stable = [&](double dt) {
          sim::Setup e = d;
          e.dt = dt;
          sim::Simulator s(e);
          s.set_state(q0, Eigen::VectorXd::Zero(q0.size()));
          const double E0 = s.energy().total();
          try {
            for (int n = 0; n < steps; ++n) {
              s.step();
              if (!(s.energy().total() <= 1e4 * E0)) return false;
            }
            return true;
          } catch (const wb::Diverged&) {
            return false;
          }
        };
        if (I == wb::Integrator::forward_euler || I == wb::Integrator::heun) {
          // theory: unstable at every dt; check that the energy grows at dt = 1e-3 ... 1 / omega
          bool all_grow = true;
          for (double f : {1e-3, 1e-2, 1e-1, 1.0}) {
            sim::Setup e = d;
            e.dt = f / omega;
            sim::Simulator s(e);
            s.set_state(q0, Eigen::VectorXd::Zero(q0.size()));
            const double E0 = s.energy().total();
            try {
              s.run(steps);
              all_grow = all_grow && s.energy().total() > E0;
            } catch (const wb::Diverged&) {
            }
          }
          csv << sim::name(I) << k << omega << 0.0 << 0.0 << std::nan("");
          csv.end_row();
          t.add({sim::name(I), num(k, 1), num(omega), "0 (no stable dt)",
                 all_grow ? "grows at dt = 1e-3 ... 1 / omega" : "DID NOT GROW", "-"});
          continue;
        }
        if (I == wb::Integrator::linearly_implicit) {
          const bool ok = stable(1.0) && stable(0.1);
          csv << sim::name(I) << k << omega << std::numeric_limits<double>::infinity() << (ok ? 1.0 : 0.0)
              << std::nan("");
          csv.end_row();
          t.add({sim::name(I), num(k, 1), num(omega), "inf", ok ? "stable at dt = 0.1 and 1 s" : "UNSTABLE", "-"});
          continue;
        }
        const double theory = probe.stable_dt_bound();
        const double measured = wb::bisect_largest_stable(stable, 0.5 * theory, 1.5 * theory, 1e-4);
        csv << sim::name(I) << k << omega << theory << measured << measured / theory;
        csv.end_row();
        t.add({sim::name(I), num(k, 1), num(omega), num(theory), num(measured), num(measured / theory, 4)});
      }
    }
    report.text("The largest stable dt of a chain (12 particles 0.1 m apart, 0.02 kg each, one "
                "end pinned, no gravity) against the spring stiffness k: measured by bisection "
                "(runs of " + std::to_string(steps) + " steps from a 1e-4 perturbation of rest; "
                "unstable when the energy passes 1e4 times the start's), over the theory of the "
                "linearised top mode (omega_max by Lanczos; 2 / omega for symplectic Euler, "
                "2 sqrt 2 / omega for RK4). Plot: stability_dt.png.");
    report.table(t);
  }

  // 3. the stiff cloth: the linearly-implicit step's energy
  {
    const int N = opt.quick ? 16 : 32;
    const int steps = opt.quick ? 60 : 300;
    const std::vector<double> ks = opt.quick ? std::vector<double>{1e2, 1e5, 1e8}
                                             : std::vector<double>{1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8};
    Csv csv(opt, "stability_stiff_cloth", {"k", "variant", "max_energy_above_start", "finite", "extra_newton", "stopped_before_step"});
    Table t({"k", "exact Hessian", "projected", "projected + energy safeguard", "extra Newton its"});
    for (double k : ks) {
      std::vector<std::string> row{num(k, 1)};
      long newton = 0;
      for (int variant = 0; variant < 3; ++variant) {
        sim::Setup d(wb::grid_cloth(N, N, 1.0, 1.0, {k, k / 10, 0.0}, 1.0), wb::top_corners(N, N),
                         gravity, 1.0 / 30, wb::Integrator::linearly_implicit);
        d.hessian = variant == 0 ? sim::Hessian::exact : sim::Hessian::projected;
        d.max_newton_iterations = variant == 2 ? 20 : 1;
        sim::Simulator s(d);
        s.set_divergence({1e300});  // measure, do not stop
        const double E0 = s.energy().total();
        double worst = -1e300;
        bool finite = true;
        long stopped = 0;  // the step the engine refused (wb::IndefiniteStep), 0: none
        try {
          for (int n = 0; n < steps && finite; ++n) {
            s.step();
            finite = s.q().allFinite() && s.v().allFinite();
            worst = std::max(worst, s.energy().total() - E0);
          }
        } catch (const wb::IndefiniteStep& e) {
          stopped = e.step();
        } catch (const std::exception&) {
          finite = false;
        }
        if (variant == 2) newton = s.times().newton;
        csv << k << (variant == 0 ? "exact" : variant == 1 ? "projected" : "projected+safeguard") << worst
            << (finite ? 1L : 0L) << s.times().newton << stopped;
        csv.end_row();
        const std::string above = worst <= 1e-9 ? "<= start (max " + num(worst, 2) + ")"
                                                : "+" + num(worst, 3) + " J above start";
        row.push_back(!finite   ? "NaN"
                      : stopped ? "indefinite: stopped before step " + std::to_string(stopped) +
                                      (worst > -1e300 ? " (" + above + ")" : "")
                                : above);
      }
      row.push_back(std::to_string(newton));
      t.add(row);
    }
    report.text("The stiff cloth " + std::to_string(N) + " x " + std::to_string(N) +
                " (1 m, 1 kg, structural k, shear k / 10, top corners pinned, gravity, dt = 1/30 s, " +
                std::to_string(steps) + " steps from rest, start energy 0): the largest total "
                "energy (kinetic + springs + gravity) reached above the start's, for the "
                "linearly-implicit step with chapter 5's exact Hessian (the engine checks the signs "
                "of LDL^T's pivots and stops before a step whose matrix is indefinite: the step "
                "it names), with the Hessian projected "
                "to its positive part (1 - l0/l clamped at 0), and projected with the energy "
                "safeguard (a step that raised the energy is continued by Newton iterations of "
                "backward Euler with a line search, at most 19). tests/sim runs the last one for "
                "1000 steps at every k.");
    report.table(t);
  }

  // 4. explicit methods on the stiff cloth
  {
    const int N = opt.quick ? 16 : 32;
    Table t({"method", "diverged at step", "reported stable-dt bound", "dt", "report"});
    for (wb::Integrator I : {wb::Integrator::forward_euler, wb::Integrator::symplectic_euler,
                              wb::Integrator::heun, wb::Integrator::rk4}) {
      sim::Setup d(wb::grid_cloth(N, N, 1.0, 1.0, {1e4, 1e3, 0.0}, 1.0), wb::top_corners(N, N), gravity,
                       1.0 / 30, I);
      sim::Simulator s(d);
      try {
        s.run(1000);
        t.add({sim::name(I), "none in 1000 steps", "-", "1/30", "-"});
      } catch (const wb::Diverged& e) {
        t.add({sim::name(I), std::to_string(e.step()), num(e.stable_dt_bound()), "1/30", e.what()});
      }
    }
    report.text("Explicit methods on the stiff cloth (" + std::to_string(N) + " x " + std::to_string(N) +
                ", k = 1e4, dt = 1/30): the failure is detected (kinetic energy past 1e12 times "
                "max(|E(start)|, 1 J), or not finite) and reported as wb::Diverged with the step "
                "and the stable-dt bound of the scene linearised at its start.");
    report.table(t);
  }

  // 5. symplectic Euler's energy band
  {
    const double w2 = 3.0, h = 0.07, hw = h * std::sqrt(w2);
    double q = 1.1, v = 0.4;
    const double E_mod = sim::symplectic_modified_energy(w2, h, q, v);
    double lo = 1e300, hi = -1e300;
    const long N = opt.quick ? 10000000L : 100000000L;
    const double t = time_once([&] {
      for (long n = 0; n < N; ++n) {
        v -= h * w2 * q;
        q += h * v;
        const double E = 0.5 * (v * v + w2 * q * q);
        lo = std::min(lo, E), hi = std::max(hi, E);
      }
    });
    Table tb({"steps", "E / E~ (min .. max)", "analytic band", "E~ drift", "loop time"});
    tb.add({num(static_cast<double>(N)), num(lo / E_mod, 9) + " .. " + num(hi / E_mod, 9),
            num(1 / (1 + hw / 2), 9) + " .. " + num(1 / (1 - hw / 2), 9),
            num(sim::symplectic_modified_energy(w2, h, q, v) / E_mod - 1, 2), duration(t)});
    report.text("Symplectic Euler on the spring (w^2 = 3, h = 0.07): the modified energy "
                "E~ = 1/2 (v^2 + w^2 q^2 - h w^2 q v) is conserved, and the energy E stays in "
                "E~ [1 / (1 + hw/2), 1 / (1 - hw/2)], with no drift.");
    report.table(tb);
  }
  return 0;
}
