// The JavaScript face of the workbook's implicit cloth (embind). Every call is safe: the
// kernels' exceptions are caught inside ImplicitCloth and reported by status().
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "implicit_cloth.h"

namespace demo {
namespace {

using emscripten::val;

class WorkbookDemo {
 public:
  /// kernels: "fast" (the fast engine, where this build has it) or "textbook".
  explicit WorkbookDemo(std::string kernels)
      : cloth_(kernels == "textbook" || !have_fast_engine() ? Kernels::textbook : Kernels::fast) {}
  void set_params(double k, double damping, double dt, double mass, double n) {
    ImplicitParams p;
    p.k = k;
    p.damping = damping;
    p.dt = dt;
    p.mass = mass;
    p.n = std::isfinite(n) ? static_cast<int>(std::lround(std::clamp(n, -1e6, 1e6))) : ImplicitParams().n;
    cloth_.set_params(p);
  }
  val params() const {
    const ImplicitParams& p = cloth_.params();
    val out = val::object();
    out.set("k", p.k);
    out.set("damping", p.damping);
    out.set("dt", p.dt);
    out.set("mass", p.mass);
    out.set("n", p.n);
    return out;
  }
  /// Each slider's [min, max, step].
  static val bounds() {
    val out = val::object();
    auto range = [&](const char* name, double lo, double hi, double step) {
      val r = val::array();
      r.call<void>("push", lo);
      r.call<void>("push", hi);
      r.call<void>("push", step);
      out.set(name, r);
    };
    range("k", ImplicitParams::kMin, ImplicitParams::kMax, 50);
    range("damping", ImplicitParams::kDampingMin, ImplicitParams::kDampingMax, 0.05);
    range("dt", ImplicitParams::kDtMin, ImplicitParams::kDtMax, 0);  // 0: any (1/60 is a value)
    range("mass", ImplicitParams::kMassMin, ImplicitParams::kMassMax, 0.5);
    range("n", ImplicitParams::kNMin, ImplicitParams::kNMax, 1);
    return out;
  }

  /// One step; false once the simulation has stopped (see status()).
  bool step() {
    cloth_.step();
    return cloth_.status().state == Status::kOk;
  }
  void reset() { cloth_.reset(); }
  /// Which kernels step the cloth, e.g. "fast engine (sim/, CG, multigrid)".
  std::string kernels() const { return cloth_.kernels(); }
  static bool has_fast_engine() { return have_fast_engine(); }
  double energy() { return cloth_.energy(); }
  /// {state: 'ok' | 'not_implemented' | 'diverged' | 'error', message, exercise, file, steps}
  val status() const {
    static const char* names[] = {"ok", "not_implemented", "diverged", "error"};
    const Status& s = cloth_.status();
    val out = val::object();
    out.set("state", std::string(names[s.state]));
    out.set("message", s.message);
    out.set("exercise", s.exercise);
    out.set("file", s.file);
    out.set("steps", static_cast<double>(cloth_.steps_taken()));
    return out;
  }

  int grab(double x, double y, double radius) { return cloth_.grab(x, y, radius); }
  void drag_to(double x, double y) { cloth_.drag_to(x, y); }
  void release() { cloth_.release(); }
  int grabbed() const { return cloth_.grabbed(); }

  int count() const { return static_cast<int>(cloth_.q().size() / 3); }
  /// Float64Array view of q = (x0, y0, z0, x1, ...) in metres; valid until the next step.
  val positions() const {
    return val(emscripten::typed_memory_view(static_cast<std::size_t>(cloth_.q().size()),
                                             cloth_.q().data()));
  }
  /// Int32Array view of the springs' end points (a0, b0, a1, b1, ...).
  val springs() const {
    return val(emscripten::typed_memory_view(cloth_.springs().size(), cloth_.springs().data()));
  }
  val pins() const {
    return val(emscripten::typed_memory_view(cloth_.pins().size(), cloth_.pins().data()));
  }
  /// Test hook: "nan" makes the state not finite, anything else makes the energy explode.
  void debug_corrupt(std::string how) { cloth_.corrupt(how == "nan"); }

 private:
  ImplicitCloth cloth_;
};

}  // namespace
}  // namespace demo

EMSCRIPTEN_BINDINGS(workbook_demo) {
  using demo::WorkbookDemo;
  emscripten::class_<WorkbookDemo>("WorkbookDemo")
      .constructor<std::string>()
      .function("setParams", &WorkbookDemo::set_params)
      .function("params", &WorkbookDemo::params)
      .class_function("bounds", &WorkbookDemo::bounds)
      .function("step", &WorkbookDemo::step)
      .function("reset", &WorkbookDemo::reset)
      .function("kernels", &WorkbookDemo::kernels)
      .class_function("hasFastEngine", &WorkbookDemo::has_fast_engine)
      .function("energy", &WorkbookDemo::energy)
      .function("status", &WorkbookDemo::status)
      .function("grab", &WorkbookDemo::grab)
      .function("dragTo", &WorkbookDemo::drag_to)
      .function("release", &WorkbookDemo::release)
      .function("grabbed", &WorkbookDemo::grabbed)
      .function("count", &WorkbookDemo::count)
      .function("positions", &WorkbookDemo::positions)
      .function("springs", &WorkbookDemo::springs)
      .function("pins", &WorkbookDemo::pins)
      .function("debugCorrupt", &WorkbookDemo::debug_corrupt);
}
