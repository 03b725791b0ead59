// Writing a run's frames, OBJ sequence, energies and plots (see output.h).
#include "output.h"

#include "figure.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace wb::simulate {

namespace fs = std::filesystem;
using plots::num;
using plots::quote;
using plots::Rows;

namespace {

std::string numbered(const std::string& prefix, std::size_t f, const std::string& extension) {
  char name[32];
  std::snprintf(name, sizeof name, "%04zu", f);
  return prefix + name + extension;
}

std::ofstream open(const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out.precision(10);
  return out;
}

void write_obj(const fs::path& path, const SceneFile& scene, const Frame& frame) {
  std::ofstream out = open(path);
  out << "# " << scene.name << " at t = " << frame.t << " s (./workbook simulate)\n";
  for (Eigen::Index i = 0; i < scene.mesh.vertices(); ++i)
    out << "v " << frame.q[3 * i] << ' ' << frame.q[3 * i + 1] << ' ' << frame.q[3 * i + 2] << '\n';
  for (Eigen::Index t = 0; t < scene.F.rows(); ++t)  // OBJ counts vertices from 1
    out << "f " << scene.F(t, 0) + 1 << ' ' << scene.F(t, 1) + 1 << ' ' << scene.F(t, 2) + 1 << '\n';
  if (scene.F.rows() == 0)
    for (Eigen::Index j = 0; j < scene.mesh.springs(); ++j)
      out << "l " << scene.mesh.E(j, 0) + 1 << ' ' << scene.mesh.E(j, 1) + 1 << '\n';
}

// The drawn springs of a state as segments "x y z dx dy dz".
Rows segments(const SceneFile& scene, const Eigen::VectorXd& q) {
  Rows rows;
  for (Eigen::Index j = 0; j < scene.drawn_springs; ++j) {
    const Eigen::Vector3d p = q.segment<3>(3 * scene.mesh.E(j, 0)), d = q.segment<3>(3 * scene.mesh.E(j, 1)) - p;
    rows.push_back({p[0], p[1], p[2], d[0], d[1], d[2]});
  }
  return rows;
}

Rows pins(const SceneFile& scene, const Eigen::VectorXd& q) {
  Rows rows;
  for (Eigen::Index p = 0; p < scene.pinned.size(); ++p)
    rows.push_back({q[3 * scene.pinned[p]], q[3 * scene.pinned[p] + 1], q[3 * scene.pinned[p] + 2]});
  if (rows.empty()) rows.push_back({NAN, NAN, NAN});  // gnuplot needs a block to plot
  return rows;
}

// gnuplot's xrange, yrange and zrange: every frame's box, padded, the same for every frame.
std::map<std::string, std::string> ranges(const Run& run) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const Frame& f : run.frames) {
    const Eigen::Map<const Eigen::Matrix3Xd> X(f.q.data(), 3, f.q.size() / 3);
    lo = lo.cwiseMin(X.rowwise().minCoeff());
    hi = hi.cwiseMax(X.rowwise().maxCoeff());
  }
  const double pad = 0.05 * std::max((hi - lo).maxCoeff(), 1e-3);
  std::map<std::string, std::string> vars;
  // one tic step for the three axes (view equal xyz): about 4 tics over the largest, 1, 2 or 5 x 10^k
  const double raw = (hi - lo).maxCoeff() / 4 + pad, decade = std::pow(10, std::floor(std::log10(raw)));
  vars["tic"] = num(raw / decade < 2 ? decade : raw / decade < 5 ? 2 * decade : 5 * decade);
  const char* axes[] = {"x", "y", "z"};
  for (int c = 0; c < 3; ++c) {
    vars[std::string(axes[c]) + "lo"] = num(lo[c] - pad);
    vars[std::string(axes[c]) + "hi"] = num(hi[c] + pad);
  }
  return vars;
}

std::string parameters(const SceneFile& scene) {
  std::ostringstream out;
  out << scene.mesh.vertices() << " vertices, " << scene.mesh.springs() << " springs, "
      << scene.pinned.size() << " pinned, dt = " << scene.dt << " s";
  if (scene.damping != 0) out << ", damping " << scene.damping << "/s";
  const auto integrator = scene.fixed_step_integrator();
  const bool implicit = integrator && !is_explicit(*integrator);
  if (implicit) out << (scene.hessian == Hessian::projected ? ", projected Hessian" : ", exact Hessian");
  return out.str();
}

// A run writes frames 0 ... F-1: the frames of an earlier, longer run in this folder go first.
// (Only files named frame_NNNN.png / .obj: the folder may be one of the user's.)
void remove_old_frames(const fs::path& out) {
  const std::regex frame_file(R"(frame_\d{4}\.(png|obj))");
  for (const char* folder : {"frames", "obj"}) {
    if (!fs::is_directory(out / folder)) continue;
    for (const auto& entry : fs::directory_iterator(out / folder))
      if (std::regex_match(entry.path().filename().string(), frame_file)) fs::remove(entry.path());
  }
}

}  // namespace

void write_files(const std::string& out, const SceneFile& scene, const Run& run) {
  remove_old_frames(out);
  fs::create_directories(fs::path(out) / "obj");
  std::ofstream csv = open(fs::path(out) / "energy.csv");
  csv << "t,T,V_springs,V_gravity,total\n";
  for (std::size_t f = 0; f < run.frames.size(); ++f) {
    const Frame& frame = run.frames[f];
    write_obj(fs::path(out) / "obj" / numbered("frame_", f, ".obj"), scene, frame);
    csv << frame.t << ',' << frame.E.T << ',' << frame.E.V_springs << ',' << frame.E.V_gravity << ','
        << frame.E.total() << '\n';
  }
}

void draw(const std::string& out, const std::string& script_dir, const SceneFile& scene, const Run& run) {
  fs::create_directories(fs::path(out) / "frames");
  plots::Context ctx(out, script_dir, kBuild);
  std::vector<Rows> springs, pinned;
  Rows energy;
  std::string times;
  for (const Frame& f : run.frames) {
    springs.push_back(segments(scene, f.q));
    pinned.push_back(pins(scene, f.q));
    energy.push_back({f.t, f.E.T, f.E.V_springs, f.E.V_gravity, f.E.total()});
  }
  ctx.data_blocks("springs", springs);
  ctx.data_blocks("pins", pinned);
  ctx.data("energy", energy);
  std::map<std::string, std::string> vars = ranges(run);
  vars["name"] = quote(scene.name);
  vars["method"] = quote(run.method);
  vars["parameters"] = quote(parameters(scene));
  vars["fps"] = num(scene.fps);
  ctx.render_sequence("frames/frame_", "frames", static_cast<int>(run.frames.size()), vars, 960, 720);
  ctx.render("energy", "energy", vars, 1000, 640);
}

std::string summary(const SceneFile& scene, const Run& run, double seconds) {
  const MeshEnergy &first = run.frames.front().E, &last = run.frames.back().E;
  std::ostringstream out;
  out.precision(4);
  out << scene.name << ": " << parameters(scene) << "; " << run.method << "; " << run.steps
      << " steps over " << run.frames.back().t << " s, " << run.frames.size() << " frames; energy "
      << first.total() << " J -> " << last.total() << " J (T " << last.T << ", springs " << last.V_springs
      << ", gravity " << last.V_gravity << "); " << seconds << " s";
  return out.str();
}

}  // namespace wb::simulate
