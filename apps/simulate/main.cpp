// `./workbook simulate SCENE.json`'s program: simulate_reference (the fast engine) and
// simulate_student (the student's chapters), the same file linked with another engine.
//   simulate_BUILD SCENE.json --out DIR [--duration T] [--textbook]
// --textbook runs the build's chapters through their drivers (the student program always does):
// in the reference program, the textbook path on the reference, to compare with the fast engine.
// Exit status: 0 done; 2 a bad scene file or bad arguments (nothing written); 3 the simulation
// diverged or failed (nothing written); 4 the output could not be written or drawn.
#include "engine.h"
#include "output.h"
#include "scene_file.h"

#include "wb/core.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#ifndef WB_SIMULATE_SCRIPTS
#error "WB_SIMULATE_SCRIPTS must name the folder of frames.gp and energy.gp"
#endif

namespace {

using namespace wb::simulate;

// What to change when a scene diverged: the step it needs, or a method stable at every step.
std::string advice(const SceneFile& scene, const wb::Diverged& e) {
  std::ostringstream out;
  out.precision(3);
  const auto integrator = scene.fixed_step_integrator();
  const bool exp = integrator && wb::is_explicit(*integrator);
  if (exp && std::isfinite(e.stable_dt_bound()) && e.stable_dt_bound() > 0)
    out << "What to change: \"dt\" (now " << scene.dt << ") to at most " << 0.9 * e.stable_dt_bound()
        << ", or \"integrator\": \"linearly_implicit\", stable at every dt.";
  else if (exp)
    out << "What to change: " << scene.integrator << " gains energy at every dt on an undamped mass-spring "
        << "system (a bound of 0: no dt is stable); choose \"symplectic_euler\" or \"rk4\" with a small "
        << "enough dt, or \"linearly_implicit\".";
  else
    out << "What to change: \"hessian\": \"projected\", or a smaller \"dt\" (now " << scene.dt << ").";
  return out.str();
}

int usage(const char* program) {
  std::cerr << "usage: " << program << " SCENE.json --out DIR [--duration SECONDS] [--textbook]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_path, out;
  double duration = 0;
  bool textbook = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc) out = argv[++i];
    else if (arg == "--duration" && i + 1 < argc) duration = std::atof(argv[++i]);
    else if (arg == "--textbook") textbook = true;
    else if (scene_path.empty() && arg[0] != '-') scene_path = arg;
    else return usage(argv[0]);
  }
  if (scene_path.empty() || out.empty()) return usage(argv[0]);
  SceneFile scene;
  try {
    scene = read_scene_file(scene_path, duration);
  } catch (const std::exception& e) {
    std::cerr << scene_path << ": " << e.what() << "\n";
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  Run run;
  try {
    Progress progress("simulating " + scene.name, scene.adaptive() ? scene.frame_times().size() - 1 : scene.steps());
    run = textbook ? simulate_textbook(scene, progress) : simulate(scene, progress);
  } catch (const SceneError& e) {
    std::cerr << scene_path << ": " << e.what() << "\n";
    return 2;
  } catch (const wb::NotImplemented& e) {
    std::cerr << "\n" << scene.name << ": your code is not finished: " << e.what() << "\n";
    return 3;
  } catch (const wb::Diverged& e) {
    std::cerr << "\n" << scene.name << ": " << e.what() << ".\n" << advice(scene, e) << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "\n" << scene.name << ": the simulation failed: " << e.what() << "\n";
    return 3;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  try {
    write_files(out, scene, run);
    std::cerr << "  drawing " << run.frames.size() << " frames and the energy plot (gnuplot) ...\n";
    draw(out, WB_SIMULATE_SCRIPTS, scene, run);
    const std::string line = summary(scene, run, seconds);
    std::ofstream(out + "/summary.txt") << line << "\n";
    std::cout << line << std::endl;
  } catch (const std::exception& e) {
    std::cerr << scene.name << ": writing the output failed: " << e.what() << "\n";
    return 4;
  }
  return 0;
}
