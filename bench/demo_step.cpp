// The demo's step, natively and in WebAssembly: demo::ImplicitCloth::step (demo/src: the
// kernels' step and the page's divergence watch, as the page calls it) on the demo's cloth
// (demo::cloth_scene: n x n, structural + shear, two pins, the slider defaults) at dt = 1/60 s,
// n = 32 and 64, with the fast kernels (sim/) and the textbook ones (chapter 7's driver on the
// reference). Time per step: the minimum over interleaved rounds, the median beside it.
//
// One source, two programs: bench_demo_step (CMake) and demo_step.js, the same code compiled
// by demo/build.sh --bench with the page's flags and run under node. `./workbook bench --only
// demo_step` runs both, one after the other, and writes the rows side by side (cmd_bench.py);
// each program writes out/demo_step_<platform>.csv.
#include "harness.h"
#include "implicit_cloth.h"

#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

#ifdef __EMSCRIPTEN__
const char* const kPlatform = "wasm";
#else
const char* const kPlatform = "native";
#endif

struct Run {
  int n;
  demo::Kernels kernels;
  const char* name;
  long steps;  // per round
};

}  // namespace

int main(int argc, char** argv) {
  using namespace wb::bench;
  const Options opt = parse_options(argc, argv, "demo_step", "the demo's step (demo/src), natively or in wasm");
  Csv csv(opt, std::string("demo_step_") + kPlatform,
          {"platform", "n", "kernels", "description", "per_step_min", "per_step_median", "steps_per_second"});
  std::vector<Run> runs;
  for (int n : opt.quick ? std::vector<int>{16, 32} : std::vector<int>{32, 64}) {
    runs.push_back({n, demo::Kernels::fast, "fast", opt.quick ? 5 : 30});
    runs.push_back({n, demo::Kernels::textbook, "textbook", opt.quick ? 2 : (n > 32 ? 3 : 10)});
  }
  std::vector<demo::ImplicitCloth> cloths;
  std::vector<Case> cases;
  cloths.reserve(runs.size());
  for (const Run& r : runs) {
    demo::ImplicitParams p;
    p.n = r.n;
    p.dt = 1.0 / 60;
    demo::ImplicitCloth& cloth = cloths.emplace_back(r.kernels, p);
    cases.push_back({std::to_string(r.n) + "^2 " + r.name,
                     [&cloth, steps = r.steps] { for (long s = 0; s < steps; ++s) cloth.step(); },
                     static_cast<double>(r.steps), {}});
  }
  run_rounds(cases, opt.rounds);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const demo::ImplicitCloth& cloth = cloths[i];
    if (cloth.status().state != demo::Status::kOk)
      throw std::runtime_error(cases[i].name + ": " + cloth.status().message);
    csv << kPlatform << runs[i].n << runs[i].name << cloth.kernels() << cases[i].min()
        << cases[i].median() << 1 / cases[i].min();
    csv.end_row();
    std::cout << kPlatform << " " << cases[i].name << " (" << cloth.kernels() << "): "
              << duration(cases[i].min()) << " per step (median " << duration(cases[i].median())
              << "), " << num(1 / cases[i].min()) << " steps/s; " << cloth.steps_taken()
              << " steps, load " << machine_load() << "\n";
  }
  return 0;
}
