// render_figure: one gnuplot script to PNG and SVG through the figures' own renderer
// (Context::render), for the drawings made outside a figure program: the benchmarks' plots
// (`./workbook bench`) and the class's mistake chart (`./workbook grade-all --report`).
//
//   render_figure SCRIPT.gp OUT_DIR FIGURE WIDTH HEIGHT [NAME=VALUE ...]
//
// draws OUT_DIR/FIGURE.png and OUT_DIR/FIGURE.svg; each NAME = VALUE (a gnuplot expression,
// strings quoted by the caller) is set before the script runs. Exit status 1, with the reason on
// stderr, when gnuplot drew nothing.
#include "figure.h"

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

int main(int argc, char** argv) {
  if (argc < 6) {
    std::cerr << "usage: " << argv[0] << " SCRIPT.gp OUT_DIR FIGURE WIDTH HEIGHT [NAME=VALUE ...]\n";
    return 2;
  }
  try {
    const std::filesystem::path script = argv[1];
    if (script.extension() != ".gp") throw std::invalid_argument("the script must be a .gp file: " + script.string());
    std::map<std::string, std::string> vars;
    for (int i = 6; i < argc; ++i) {
      const std::string arg = argv[i];
      const auto eq = arg.find('=');
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument("expected NAME=VALUE, got " + arg);
      vars[arg.substr(0, eq)] = arg.substr(eq + 1);
    }
    wb::plots::Context ctx(argv[2], script.parent_path().string(), "reference");
    ctx.render(argv[3], script.stem().string(), vars, std::stoi(argv[4]), std::stoi(argv[5]));
  } catch (const std::exception& e) {
    std::cerr << "render_figure: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
