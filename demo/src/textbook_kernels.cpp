// The textbook kernels: chapter 7's given driver wb::Simulation, i.e. chapters 5-7's functions
// (the reference's, or the student's in the student build), every step. See cloth_kernels.h.
#include "cloth_kernels.h"

#include "simulate.h"

namespace demo {

#ifndef DEMO_NO_FAST_ENGINE
std::unique_ptr<ClothKernels> make_fast_kernels(const wb::Scene& scene);  // fast_kernels.cpp
bool have_fast_engine() { return true; }
#else
bool have_fast_engine() { return false; }
#endif

namespace {

// Chapter 5's energies of the scene at rest, before the driver makes M and P (chapters 6, 7):
// so a student's build names the first exercise still to write, in chapter order.
const wb::Scene& in_chapter_order(const wb::Scene& scene) {
  wb::mesh_energy(scene, wb::rest_state(scene));
  return scene;
}

class TextbookKernels final : public ClothKernels {
 public:
  explicit TextbookKernels(const wb::Scene& scene)
      : simulation_(in_chapter_order(scene)), s_(wb::rest_state(scene)) {}

  void step() override { s_ = simulation_.step(s_); }
  const Eigen::VectorXd& q() const override { return s_.q; }
  const Eigen::VectorXd& v() const override { return s_.v; }
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) override { s_ = {q, v}; }
  void set_anchors(const std::vector<wb::Anchor>& anchors) override { simulation_.set_anchors(anchors); }
  double energy() const override { return wb::mesh_energy(simulation_.scene(), s_).total(); }
  const wb::Scene& scene() const override { return simulation_.scene(); }
  std::string description() const override { return describe(Kernels::textbook); }

 private:
  wb::Simulation simulation_;
  wb::MeshState s_;
};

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
  if (kind == Kernels::fast) return make_fast_kernels(scene);
#endif
  return std::make_unique<TextbookKernels>(scene);
}

}  // namespace demo
