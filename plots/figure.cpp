#include "figure.h"

#include <gnuplot-iostream.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace wb::plots {

Context::Context(std::string out_dir, std::string script_dir, std::string build)
    : out_dir_(std::move(out_dir)), script_dir_(std::move(script_dir)), build_(std::move(build)) {
  fs::create_directories(out_dir_);  // (data/ when the first data file is written)
}

std::string Context::data(const std::string& name, const Rows& rows) {
  return data_blocks(name, {rows});
}

std::string Context::data_blocks(const std::string& name, const std::vector<Rows>& blocks) {
  fs::create_directories(fs::path(out_dir_) / "data");
  const std::string path = (fs::path(out_dir_) / "data" / (name + ".dat")).string();
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (b) out << "\n\n";
    out.precision(12);
    for (const auto& row : blocks[b]) {
      for (std::size_t c = 0; c < row.size(); ++c) out << (c ? " " : "") << row[c];
      out << '\n';
    }
  }
  return path;
}

std::string Context::script_path(const std::string& script) const {
  const fs::path path = fs::path(script_dir_) / (script + ".gp");
  if (!fs::exists(path)) throw std::runtime_error("no gnuplot script " + path.string());
  return path.string();
}

std::string Context::preamble(const std::map<std::string, std::string>& vars) const {
  std::ostringstream gp;
  gp << "reset\n";
  gp << "datadir = " << quote((fs::path(out_dir_) / "data").string() + "/") << "\n";
  gp << "build = " << quote(build_ == "student" ? "your code" : "reference") << "\n";
  for (const auto& [key, value] : vars) gp << key << " = " << value << "\n";
  return gp.str();
}

namespace {

std::string png_terminal(int width, int height) {
  return "pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
         " enhanced font 'DejaVu Sans,12'";
}

void require_written(const std::string& file) {
  if (!fs::exists(file) || fs::file_size(file) == 0)
    throw std::runtime_error("gnuplot did not write " + file +
                             " (is gnuplot installed? apt-get install gnuplot-nox)");
}

}  // namespace

void Context::render(const std::string& figure, const std::string& script,
                     const std::map<std::string, std::string>& vars, int width, int height) {
  const std::string script_file = script_path(script);
  const std::string png = (fs::path(out_dir_) / (figure + ".png")).string();
  const std::string svg = (fs::path(out_dir_) / (figure + ".svg")).string();
  for (const auto& f : {png, svg}) fs::remove(f);
  {
    Gnuplot gp("gnuplot");
    const std::string size = std::to_string(width) + "," + std::to_string(height);
    const std::pair<std::string, std::string> terminals[] = {
        {png_terminal(width, height), png},
        {"svg size " + size + " dynamic enhanced font 'DejaVu Sans,12' background rgb 'white'",
         svg}};
    for (const auto& [terminal, path] : terminals) {
      gp << preamble(vars);
      gp << "set terminal " << terminal << "\nset output " << quote(path) << "\n";
      gp << "load " << quote(script_file) << "\nunset output\n";
    }
  }  // gnuplot-iostream waits for gnuplot here
  for (const auto& f : {png, svg}) require_written(f);
}

void Context::render_sequence(const std::string& prefix, const std::string& script, int count,
                              std::map<std::string, std::string> vars, int width, int height) {
  const std::string script_file = script_path(script);
  const std::string outprefix = (fs::path(out_dir_) / prefix).string();
  const auto frame = [&](int f) {
    char number[16];
    std::snprintf(number, sizeof number, "%04d", f);
    return outprefix + number + ".png";
  };
  for (int f = 0; f < count; ++f) fs::remove(frame(f));
  vars["frames"] = std::to_string(count);
  vars["outprefix"] = quote(outprefix);
  {
    Gnuplot gp("gnuplot");
    gp << preamble(vars) << "set terminal " << png_terminal(width, height) << "\n";
    gp << "load " << quote(script_file) << "\nunset output\n";
  }  // gnuplot-iostream waits for gnuplot here
  for (int f = 0; f < count; ++f) require_written(frame(f));
}

namespace {
std::vector<FigureEntry>& registry() {
  static std::vector<FigureEntry> entries;
  return entries;
}
}  // namespace

bool register_figure(const char* name, int chapter, const char* description, FigureFunction f) {
  registry().push_back({name, chapter, description, f});
  return true;
}

const std::vector<FigureEntry>& figures() { return registry(); }

std::string num(double x) {
  std::ostringstream out;
  out.precision(12);
  out << x;
  return out.str();
}

std::string quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace wb::plots
