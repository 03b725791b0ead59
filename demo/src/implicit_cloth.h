// The workbook's own cloth: the implicit mass-spring system of chapters 5-7, hanging in the
// x-y plane (y up, metres, seconds) from its two top corners, pulled by the mouse.
//
// The demo builds the scene (cloth_scene) and steps it through one of two sets of kernels
// (cloth_kernels.h): the fast engine of sim/ (the reference build's default) or chapter 7's
// driver on chapters 5-7's functions (the reference's, or the student's). It adds only what a
// person at the screen needs: the mouse (an anchor of the kernels' step) and a watch for
// divergence. Damping, dt, masses and stiffnesses live in the kernels' scene.
#pragma once

#include "cloth_kernels.h"
#include "wb/scene.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace demo {

/// The workbook mode's sliders, with their defaults and bounds.
struct ImplicitParams {
  double k = 1000;       ///< stiffness of the structural springs (shear: a tenth of it), N/m
  double damping = 0.2;  ///< mass-proportional damping alpha: the force -alpha M v, 1/s
  double dt = 1.0 / 60;  ///< time step, s
  double mass = 10;      ///< the cloth's total mass, kg (each particle: mass / n^2)
  int n = 32;            ///< the cloth is an n x n grid of particles

  static constexpr double kMin = 50, kMax = 5000;
  static constexpr double kDampingMin = 0, kDampingMax = 5;
  static constexpr double kDtMin = 0.001, kDtMax = 0.04;
  static constexpr double kMassMin = 1, kMassMax = 100;
  static constexpr int kNMin = 4, kNMax = 64;

  /// Every value clamped into its slider's range (a non-finite one keeps the default).
  ImplicitParams bounded() const;
};

/// The demo's cloth as a scene: an n x n wb::grid_cloth of side 1 m (structural springs k,
/// shear k/10, no bend) of total mass `mass` (so that it hangs alike at every n: a column's
/// load and its springs in series both go as 1/n), centred on x = 0 with its top edge at y = 0,
/// pinned at its two top corners, gravity -9.81 m/s^2 along y, the step dt, damping alpha and
/// the projected spring Hessian (a pull compresses springs: the exact one would make the step
/// matrix indefinite). The parameters are taken as given (bound them first).
wb::Scene cloth_scene(const ImplicitParams& p);

/// Why the simulation stopped, if it did.
struct Status {
  enum State { kOk, kNotImplemented, kDiverged, kError } state = kOk;
  std::string message;   ///< what happened, for the page
  std::string exercise;  ///< kNotImplemented: the exercise function to write
  std::string file;      ///< kNotImplemented: the file to write it in, e.g. chapters/05_.../x.cpp
};

class ImplicitCloth {
 public:
  static constexpr double kSide = 1.0;  ///< the cloth is 1 m x 1 m at rest, its top edge at y = 0

  explicit ImplicitCloth(Kernels kernels = Kernels::fast, const ImplicitParams& params = ImplicitParams());

  /// Sets the sliders (bounded). A new grid size rebuilds the cloth at rest; the others build
  /// the kernels anew on the new scene, from the cloth's state as it is.
  void set_params(const ImplicitParams& params);
  /// The sliders as the kernels' scene holds them (the values asked for while there is none).
  ImplicitParams params() const;

  /// The cloth anew, flat and at rest, hanging from its pins.
  void reset();

  /// One time step of the kernels, then the divergence watch. Does nothing once status() is
  /// not ok; an exception from the kernels (the chapters' code) is caught into it.
  void step();

  /// Total energy of the cloth, T + V_springs + V_gravity (J); NaN when it cannot be computed.
  double energy();

  /// Mouse: the nearest free particle within `radius` of (x, y), or -1; it is pulled towards
  /// the cursor by a spring of the structural stiffness k (an anchor of the step).
  int grab(double x, double y, double radius);
  void drag_to(double x, double y);
  void release();
  int grabbed() const { return grabbed_; }

  const Status& status() const { return status_; }
  long steps_taken() const { return steps_; }
  int count() const { return static_cast<int>(q().size() / 3); }
  const Eigen::VectorXd& q() const;
  /// The structural springs' end points (a0, b0, a1, b1, ...): the lines the page draws.
  const std::vector<int>& springs() const { return springs_; }
  const std::vector<int>& pins() const { return pins_; }
  /// Which kernels step the cloth, for the page.
  std::string kernels() const;

  /// Test hooks: make the state diverge, either with a particle so far away that the next
  /// step's forces are not finite ("nan": the kernels refuse a NaN state itself) or with a
  /// velocity that makes the energy explode ("explode").
  void corrupt(bool nan);

 private:
  void build(const wb::Scene& scene, const Eigen::VectorXd* q, const Eigen::VectorXd* v);
  void watch();
  void pull();
  template <class F>
  void guarded(F&& body);

  Kernels kind_;
  ImplicitParams asked_;  ///< the sliders' last values: what the next scene is built from
  std::unique_ptr<ClothKernels> kernels_;
  std::vector<int> springs_, pins_;
  double energy_limit_ = 0;
  int grabbed_ = -1;
  Eigen::Vector3d cursor_ = Eigen::Vector3d::Zero();
  Status status_;
  long steps_ = 0;
};

}  // namespace demo
