// The cloth's driver and its kernels: the chapters' functions (chapter 7's textbook kernels,
// the reference's or, in the student build, the student's) or sim/'s (fast_kernels.cpp, the
// reference build only). See cloth_kernels.h.
#include "cloth_kernels.h"

#include "simulate.h"

#include <utility>

namespace demo {

#ifndef DEMO_NO_FAST_ENGINE
std::unique_ptr<wb::StepKernels> make_fast_kernels(const wb::Scene& scene);  // fast_kernels.cpp
bool have_fast_engine() { return true; }
#else
bool have_fast_engine() { return false; }
#endif

ClothKernels::ClothKernels(Kernels kind, std::unique_ptr<wb::StepKernels> kernels)
    : kind_(kind), driver_(std::move(kernels)) {
  const wb::Scene& s = driver_.scene();
  set_state(wb::flatten(s.mesh.X), Eigen::VectorXd::Zero(3 * s.mesh.vertices()));
}

void ClothKernels::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  driver_.validate_state(q, v);
  q_ = q, v_ = v;
  driver_.zero_pinned_velocities(v_);
  driver_.set_start(q_, v_);  // the divergence rule's kinetic limit, from this state's energy
}

std::string ClothKernels::description() const {
  return kind_ == Kernels::fast && have_fast_engine() ? driver_.kernels_description() : describe(kind_);
}

namespace {

// Chapter 5's energies of the scene at rest, before the kernels make M and P (chapters 6, 7):
// so a student's build names the first exercise still to write, in chapter order.
const wb::Scene& in_chapter_order(const wb::Scene& scene) {
  wb::mesh_energy(scene, wb::rest_state(scene));
  return scene;
}

}  // namespace

std::string describe(Kernels kind) {
  if (kind == Kernels::fast && have_fast_engine()) return "fast engine (sim/)";
#ifdef DEMO_STUDENT
  return "your chapter 5-7 code (textbook kernels, wb::Simulation)";
#else
  return "textbook kernels (chapters 5-7, reference, wb::Simulation)";
#endif
}

std::unique_ptr<ClothKernels> make_kernels(Kernels kind, const wb::Scene& scene) {
#ifndef DEMO_NO_FAST_ENGINE
  if (kind == Kernels::fast) return std::make_unique<ClothKernels>(kind, make_fast_kernels(scene));
#endif
  return std::make_unique<ClothKernels>(kind, wb::textbook_kernels(in_chapter_order(scene)));
}

}  // namespace demo
