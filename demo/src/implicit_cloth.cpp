#include "implicit_cloth.h"

#include "wb/core.h"
#include "wb/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace demo {
namespace {

double bound(double value, double lo, double hi, double fallback) {
  return std::isfinite(value) ? std::clamp(value, lo, hi) : fallback;
}

const Eigen::Vector3d kGravity(0, -9.81, 0);  // the cloth hangs in the x-y plane, y up

// Energy past this many times the scene's own scale (its weight lifted by its size, and the
// mouse spring stretched across the view) means the simulation has diverged.
constexpr double kEnergyBound = 100;
constexpr double kViewSize = 2.0;  // metres: about the width of the view

}  // namespace

ImplicitParams ImplicitParams::bounded() const {
  const ImplicitParams d;
  ImplicitParams p;
  p.k = bound(k, kMin, kMax, d.k);
  p.damping = bound(damping, kDampingMin, kDampingMax, d.damping);
  p.dt = bound(dt, kDtMin, kDtMax, d.dt);
  p.mass = bound(mass, kMassMin, kMassMax, d.mass);
  p.n = std::clamp(n, kNMin, kNMax);
  return p;
}

wb::Scene cloth_scene(const ImplicitParams& p) {
  const int n = p.n;
  const double side = ImplicitCloth::kSide;
  wb::Mesh mesh = wb::grid_cloth(n, n, side, side, {p.k, p.k / 10, 0}, p.mass);
  mesh.X.col(0).array() -= side / 2;
  mesh.X.col(1).array() -= side;
  return wb::Scene(std::move(mesh), wb::top_corners(n, n), kGravity, p.dt, p.damping,
                   wb::Hessian::projected);
}

// ---------------------------------------------------------------- the scene and its kernels
ImplicitCloth::ImplicitCloth(Kernels kernels, const ImplicitParams& params)
    : kind_(kernels), asked_(params.bounded()) {
  reset();
}

void ImplicitCloth::set_params(const ImplicitParams& params) {
  const ImplicitParams p = params.bounded();
  const bool rebuild = p.n != asked_.n || !kernels_;
  asked_ = p;
  if (rebuild) {
    reset();
  } else {
    const Eigen::VectorXd q = kernels_->q(), v = kernels_->v();
    guarded([&] { build(cloth_scene(asked_), &q, &v); });
  }
}

ImplicitParams ImplicitCloth::params() const {
  if (!kernels_) return asked_;
  const wb::Scene& s = kernels_->scene();  // the slider values as the step reads them
  ImplicitParams p;
  p.k = s.mesh.k[0], p.damping = s.damping, p.dt = s.dt, p.mass = s.mesh.m.sum(), p.n = asked_.n;
  return p;
}

// The cloth at rest: its springs and pins for the page, and the kernels.
void ImplicitCloth::reset() {
  status_ = Status();
  steps_ = 0;
  grabbed_ = -1;
  guarded([&] {
    const wb::Scene scene = cloth_scene(asked_);
    const wb::Mesh& mesh = scene.mesh;  // the drawing's lines: the structural springs
    springs_.clear();
    for (Eigen::Index j = 0; j < mesh.springs(); ++j)
      if (mesh.k[j] == asked_.k) springs_.insert(springs_.end(), {mesh.E(j, 0), mesh.E(j, 1)});
    pins_.assign(scene.pinned.data(), scene.pinned.data() + scene.pinned.size());
    build(scene, nullptr, nullptr);
  });
}

// The kernels on `scene`, from the state (q, v), or at rest (may throw: call it guarded).
void ImplicitCloth::build(const wb::Scene& scene, const Eigen::VectorXd* q, const Eigen::VectorXd* v) {
  kernels_.reset();  // no kernels (and q() empty) if the new ones cannot be made
  std::unique_ptr<ClothKernels> next = make_kernels(kind_, scene);
  if (q && v) next->set_state(*q, *v);
  kernels_ = std::move(next);
  energy_limit_ = kEnergyBound * (asked_.mass * kGravity.norm() * kSide + asked_.k * kViewSize * kViewSize);
  pull();
}

std::string ImplicitCloth::kernels() const {
  return kernels_ ? kernels_->description() : describe(kind_);
}

const Eigen::VectorXd& ImplicitCloth::q() const {
  static const Eigen::VectorXd none;
  return kernels_ ? kernels_->q() : none;
}

// ---------------------------------------------------------------- one time step
void ImplicitCloth::step() {
  if (status_.state != Status::kOk || !kernels_) return;
  guarded([&] {
    kernels_->step();
    ++steps_;
    watch();
  });
}

// A state that is not finite, or whose energy ran far past anything the scene can hold, stops
// the simulation with a message instead of being drawn.
void ImplicitCloth::watch() {
  const double E = kernels_->energy();
  if (std::abs(E) <= energy_limit_) return;
  char text[240];
  if (!std::isfinite(E))
    std::snprintf(text, sizeof text,
                  "The cloth diverged at step %ld (dt = %g s): its state is no longer finite.",
                  steps_, params().dt);
  else
    std::snprintf(text, sizeof text,
                  "The cloth diverged at step %ld (dt = %g s): its energy reached %.3g J, far past "
                  "the %.3g J this scene can hold.",
                  steps_, params().dt, E, energy_limit_);
  status_ = {Status::kDiverged, text, "", ""};
}

template <class F>
void ImplicitCloth::guarded(F&& body) {
  try {
    body();
  } catch (const wb::NotImplemented& e) {
    // e.what(): "NAME is not implemented yet: write it in chapters/NN_name/FILE.cpp"
    const std::string what = e.what(), marker = "write it in ";
    const auto at = what.rfind(marker);
    status_ = {Status::kNotImplemented, what, e.function(),
               at == std::string::npos ? "" : what.substr(at + marker.size())};
  } catch (const wb::Diverged& e) {
    status_ = {Status::kDiverged, std::string("The cloth diverged: ") + e.what() + ".", "", ""};
  } catch (const std::exception& e) {
    status_ = {Status::kError, e.what(), "", ""};
  }
}

double ImplicitCloth::energy() {
  double E = std::numeric_limits<double>::quiet_NaN();
  if (status_.state == Status::kOk && kernels_) guarded([&] { E = kernels_->energy(); });
  return E;
}

// ---------------------------------------------------------------- mouse
int ImplicitCloth::grab(double x, double y, double radius) {
  grabbed_ = -1;
  if (!kernels_ || !std::isfinite(x) || !std::isfinite(y)) return -1;
  const Eigen::VectorXd& q = kernels_->q();
  double best = radius * radius;
  for (int i = 0; i < count(); ++i) {
    if (std::find(pins_.begin(), pins_.end(), i) != pins_.end()) continue;  // pins never move
    const double dx = q[3 * i] - x, dy = q[3 * i + 1] - y;
    if (dx * dx + dy * dy <= best) {
      best = dx * dx + dy * dy;
      grabbed_ = i;
    }
  }
  drag_to(x, y);
  return grabbed_;
}

void ImplicitCloth::drag_to(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  cursor_ = Eigen::Vector3d(x, y, 0);
  pull();
}

void ImplicitCloth::release() {
  grabbed_ = -1;
  pull();
}

// The mouse as the kernels' anchor: the grabbed particle on a spring of stiffness k to the cursor.
void ImplicitCloth::pull() {
  if (!kernels_) return;
  if (grabbed_ < 0) return kernels_->set_anchors({});
  kernels_->set_anchors({wb::Anchor{grabbed_, cursor_, params().k}});
}

void ImplicitCloth::corrupt(bool nan) {
  if (!kernels_ || count() == 0) return;
  const int i = 0;  // the bottom-left particle: never pinned
  Eigen::VectorXd q = kernels_->q(), v = kernels_->v();
  if (nan)
    q[3 * i] = 1e200;  // its springs' l^2 overflows: the next step's forces are not finite
  else
    v[3 * i] = 1e6;
  guarded([&] { kernels_->set_state(q, v); });
}

}  // namespace demo
