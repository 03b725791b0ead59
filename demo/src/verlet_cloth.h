// The article's "Try building this" cloth: a 2D Verlet cloth held together by position-based
// distance constraints (docs/ARCHITECTURE.md, "The demo").
//
// Units are the canvas's: pixels and animation frames. There is no dt: one step() is one frame.
// The y axis points down the canvas, so gravity is +y.
#pragma once

#include <vector>

namespace demo {

struct Point {
  double x = 0, y = 0;
};

/// The four sliders of the article, with their meanings, defaults and bounds.
struct VerletParams {
  double stiffness = 0.8;  ///< fraction of each constraint's correction applied per pass
  double damping = 0.99;   ///< factor on the implicit velocity x - x_old, each frame
  double gravity = 0.3;    ///< "External Force": pixels / frame^2, downwards
  double spacing = 25;     ///< rest length of every link and spacing of the grid, pixels

  static constexpr double kStiffnessMin = 0.05, kStiffnessMax = 1.0;
  static constexpr double kDampingMin = 0.8, kDampingMax = 1.0;
  static constexpr double kGravityMin = 0.0, kGravityMax = 2.0;
  static constexpr double kSpacingMin = 10, kSpacingMax = 40;

  /// The same parameters, each clamped into its slider's range (a non-finite value keeps the
  /// default), so nothing from the page can push the simulation outside what it was made for.
  VerletParams bounded() const;
};

/// One distance constraint between particles a and b: keep |x_b - x_a| = rest.
struct Link {
  int a, b;
};

class VerletCloth {
 public:
  static constexpr int kColumns = 20;  ///< particles per row
  static constexpr int kRows = 15;     ///< rows
  static constexpr int kPasses = 3;    ///< relaxation passes per frame
  static constexpr double kGrabRadius = 30;  ///< pixels: how near the cursor a particle is grabbed

  /// A cloth hanging from the top of a width x height canvas, three particles of its top row
  /// pinned (the two corners and the middle).
  VerletCloth(double width, double height, const VerletParams& params = VerletParams());

  /// Sets the sliders (bounded). A new spacing rebuilds the grid at rest; the others take effect
  /// at the next frame without disturbing the cloth.
  void set_params(const VerletParams& params);
  const VerletParams& params() const { return params_; }

  /// Builds the cloth anew at rest, hanging from its pins.
  void reset();

  /// One animation frame of the article's algorithm.
  void step();

  /// Mouse: grabs the nearest free particle within kGrabRadius of (x, y); returns its index or -1.
  int grab(double x, double y);
  /// Moves the grabbed particle's target to the cursor.
  void drag_to(double x, double y);
  void release();
  int grabbed() const { return grabbed_; }

  const std::vector<Point>& positions() const { return x_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<int>& pins() const { return pins_; }
  bool is_pinned(int i) const { return pinned_[i] != 0; }
  /// Where pin i is held.
  Point pin_position(int i) const { return pin_at_[i]; }

  /// Puts particle i at p, at rest (tests use it to poison the state with NaN).
  void place(int i, Point p);

  /// False once a position stopped being finite (the page then stops and offers a reset).
  bool finite() const;

 private:
  void integrate();          // Verlet: x += damping (x - x_old) + g
  void relax_constraints();  // one pass over every link, moving both ends towards rest length
  void hold_pins();          // pinned particles back to their pins, the grabbed one to the cursor
  void keep_inside();        // walls and floor: particles stay inside the canvas

  double width_, height_;
  VerletParams params_;
  std::vector<Point> x_, x_old_;
  std::vector<Link> links_;
  std::vector<int> pins_;
  std::vector<char> pinned_;
  std::vector<Point> pin_at_;
  int grabbed_ = -1;
  Point cursor_;
};

}  // namespace demo
