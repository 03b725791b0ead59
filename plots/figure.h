// The figure framework: each figure is a function that computes its data with the workbook's
// code (reference or student build), writes it with gnuplot-iostream, and renders one gnuplot
// script (plots/NAME.gp) to PNG and SVG. Register a figure with
//   WB_FIGURE(phase_portrait, 2, "the phase-space vector field with trajectories") { ... }
#pragma once

#include <map>
#include <string>
#include <vector>

namespace wb::plots {

using Rows = std::vector<std::vector<double>>;

class Context {
 public:
  Context(std::string out_dir, std::string script_dir, std::string build);

  /// Writes rows (one record a row, columns separated by blanks) to OUT/data/<name>.dat and
  /// returns its path. Blocks separated by blank-line pairs give gnuplot `index`es.
  std::string data(const std::string& name, const Rows& rows);
  std::string data_blocks(const std::string& name, const std::vector<Rows>& blocks);

  /// Renders plots/<script>.gp to OUT/<figure>.png and OUT/<figure>.svg. Every var is defined
  /// in gnuplot before the script runs (strings quoted by the caller where needed); `datadir`,
  /// `build` ("reference" or "your code") are always defined. Throws when gnuplot wrote nothing.
  void render(const std::string& figure, const std::string& script,
              const std::map<std::string, std::string>& vars = {}, int width = 900,
              int height = 650);

  /// Renders plots/<script>.gp once to `count` PNG files OUT/<prefix>NNNN.png (NNNN = 0000,
  /// 0001, ...): the script draws frame f of `frames` into sprintf('%s%04d.png', outprefix, f)
  /// itself, in a loop. The vars as for render; `frames` and `outprefix` are defined too.
  /// Throws when a frame is missing or empty.
  void render_sequence(const std::string& prefix, const std::string& script, int count,
                       std::map<std::string, std::string> vars, int width, int height);

  const std::string& build() const { return build_; }

 private:
  std::string out_dir_, script_dir_, build_;
  std::string script_path(const std::string& script) const;
  /// gnuplot's commands before a script: reset, datadir, build and the vars.
  std::string preamble(const std::map<std::string, std::string>& vars) const;
};

using FigureFunction = void (*)(Context&);

struct FigureEntry {
  std::string name;
  int chapter;
  std::string description;
  FigureFunction draw;
};

bool register_figure(const char* name, int chapter, const char* description, FigureFunction f);
const std::vector<FigureEntry>& figures();

/// A number as gnuplot reads it.
std::string num(double x);
/// A string literal for gnuplot: 'text'.
std::string quote(const std::string& text);

}  // namespace wb::plots

#define WB_FIGURE(name, chapter, description)                                            \
  static void wb_figure_##name(::wb::plots::Context&);                                   \
  static const bool wb_figure_registered_##name =                                        \
      ::wb::plots::register_figure(#name, chapter, description, &wb_figure_##name);      \
  static void wb_figure_##name(::wb::plots::Context& ctx)
