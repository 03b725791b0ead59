// The workbook mode steps its cloth with the workbook's one step driver (wb/step_driver.h) on
// one of two sets of kernels (docs/ARCHITECTURE.md, "The step driver and its two kernel sets"):
//   fast      sim/'s fast kernels (wb::sim::fast_kernels): the sparsity pattern built once, CG
//             preconditioned by aggregation multigrid, values written through indices;
//   textbook  the chapters' functions (chapter 7's wb::textbook_kernels: the reference's, or
//             the student's in `./workbook demo --student`), every step.
// Both are built from one wb::Scene and keep it as their own: the step reads the scene's dt,
// damping, masses and stiffnesses from there, and scene() gives that very scene back. The
// mouse is an anchor (wb/scene.h), which the driver hands to the kernels' implicit step.
#pragma once

#include "wb/scene.h"
#include "wb/step_driver.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace demo {

enum class Kernels { fast, textbook };

/// The cloth's step driver on the kernels of one kind, and its state.
class ClothKernels {
 public:
  /// The driver on `kernels` (built for the scene), at the scene's rest state.
  ClothKernels(Kernels kind, std::unique_ptr<wb::StepKernels> kernels);

  /// One linearly-implicit step of the scene's dt. Throws wb::Diverged (the driver's rule: a
  /// state no longer finite, or a kinetic energy 1e12 times the start's energy, at least 1 J),
  /// wb::NotImplemented (a student's exercise still to write), std::exception.
  void step() { driver_.step(q_, v_); }
  const Eigen::VectorXd& q() const { return q_; }  ///< 3n positions (x0, y0, z0, x1, ...)
  const Eigen::VectorXd& v() const { return v_; }  ///< 3n velocities
  /// A new state (3n each, finite), the run's new start; the pinned velocities are set to 0.
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  /// The anchors of the next steps (the mouse), replacing the previous ones.
  void set_anchors(const std::vector<wb::Anchor>& anchors) { driver_.set_anchors(anchors); }
  /// T + V_springs + V_gravity of the state, J (the kernels' own energy functions).
  double energy() const { return driver_.energy(q_, v_).total(); }
  /// The scene the steps read (dt, damping, masses, stiffnesses): the kernels' own copy.
  const wb::Scene& scene() const { return driver_.scene(); }
  /// Which kernels run, for the page: e.g. "fast engine (sim/, CG, multigrid)".
  std::string description() const;

 private:
  Kernels kind_;
  wb::StepDriver driver_;
  Eigen::VectorXd q_, v_;
};

/// The kernels of `kind` on `scene`, at the scene's rest state. The fast engine is compiled
/// into the reference build only (DEMO_NO_FAST_ENGINE in the student's): there `fast` gives the
/// textbook kernels.
std::unique_ptr<ClothKernels> make_kernels(Kernels kind, const wb::Scene& scene);

/// True when this build has the fast engine.
bool have_fast_engine();

/// Which kernels `kind` makes in this build, for the page (also before they exist, e.g. while a
/// student's exercise is still to write): "fast engine (sim/)", "your chapter 5-7 code (...)".
std::string describe(Kernels kind);

}  // namespace demo
