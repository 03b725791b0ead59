// The two sets of kernels the workbook mode can step its cloth with, behind one face (DESIGN.md,
// "One engine, two sets of kernels"):
//   fast      the fast engine, wb::sim::Simulator (sim/): the sparsity pattern built once, CG
//             preconditioned by aggregation multigrid, values written through indices;
//   textbook  chapter 7's given driver, wb::Simulation: chapters 5-7's functions (the
//             reference's, or the student's in `./workbook demo --student`), every step.
// Both are built from one wb::Scene and keep it as their own: the step reads the scene's dt,
// damping, masses and stiffnesses from there, and scene() gives that very scene back. The
// mouse is an anchor (wb/scene.h), which both drivers take into their implicit step.
#pragma once

#include "wb/scene.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace demo {

enum class Kernels { fast, textbook };

class ClothKernels {
 public:
  virtual ~ClothKernels() = default;
  /// One linearly-implicit step of the scene's dt. Throws wb::Diverged (a state no longer
  /// finite), wb::NotImplemented (a student's exercise still to write), std::exception.
  virtual void step() = 0;
  virtual const Eigen::VectorXd& q() const = 0;  ///< 3n positions (x0, y0, z0, x1, ...)
  virtual const Eigen::VectorXd& v() const = 0;  ///< 3n velocities
  /// A new state (3n each; the pinned velocities are set to 0 by the fast engine). Finite only.
  virtual void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) = 0;
  /// The anchors of the next steps (the mouse), replacing the previous ones.
  virtual void set_anchors(const std::vector<wb::Anchor>& anchors) = 0;
  /// T + V_springs + V_gravity of the state, J (each kernel set's own energy functions).
  virtual double energy() const = 0;
  /// The scene the steps read (dt, damping, masses, stiffnesses): the driver's own copy.
  virtual const wb::Scene& scene() const = 0;
  /// Which kernels run, for the page: e.g. "fast engine (sim/, CG, multigrid)".
  virtual std::string description() const = 0;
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
