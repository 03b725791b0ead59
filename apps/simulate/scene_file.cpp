// Reading a scene file (see scene_file.h).
#include "scene_file.h"

#include "wb/obj.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace wb::simulate {

using nlohmann::json;
namespace fs = std::filesystem;

SceneError::SceneError(const std::string& field, const std::string& message)
    : std::invalid_argument(field + ": " + message) {}

namespace {

// ---------------------------------------------------------------------------------------------
// Fields: each read names its path and what it expected
// ---------------------------------------------------------------------------------------------

std::string path_of(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

const json& required(const json& object, const std::string& parent, const std::string& key) {
  if (!object.contains(key)) throw SceneError(path_of(parent, key), "missing (a required field)");
  return object.at(key);
}

double number(const json& j, const std::string& path, double lower, bool strict) {
  if (!j.is_number()) throw SceneError(path, "expected a number, got " + j.dump());
  const double x = j.get<double>();
  if (!std::isfinite(x) || (strict ? !(x > lower) : !(x >= lower)))
    throw SceneError(path, std::string("expected a number ") + (strict ? "> " : ">= ") +
                               json(lower).dump() + ", got " + j.dump());
  return x;
}

double positive(const json& object, const std::string& parent, const std::string& key) {
  return number(required(object, parent, key), path_of(parent, key), 0, true);
}

double optional_number(const json& object, const std::string& parent, const std::string& key,
                       double fallback, bool strict = false) {
  return object.contains(key) ? number(object.at(key), path_of(parent, key), 0, strict) : fallback;
}

int count(const json& j, const std::string& path) {
  if (!j.is_number_integer() || j.get<long>() < 2 || j.get<long>() > 1000000)
    throw SceneError(path, "expected a whole number >= 2, got " + j.dump());
  return j.get<int>();
}

std::string choice(const json& j, const std::string& path, const std::set<std::string>& names) {
  std::string listing;
  for (const auto& n : names) listing += (listing.empty() ? "" : ", ") + n;
  if (!j.is_string() || !names.count(j.get<std::string>()))
    throw SceneError(path, "expected one of " + listing + ", got " + j.dump());
  return j.get<std::string>();
}

// ---------------------------------------------------------------------------------------------
// The mesh, from the given builders
// ---------------------------------------------------------------------------------------------

Eigen::MatrixXi grid_triangles(int nx, int ny) {
  Eigen::MatrixXi F(2 * (nx - 1) * (ny - 1), 3);
  int t = 0;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int v00 = j * nx + i, v10 = v00 + 1, v01 = v00 + nx, v11 = v01 + 1;
      F.row(t++) << v00, v10, v11;
      F.row(t++) << v00, v11, v01;
    }
  return F;
}

// {"total": kg} or {"per_vertex": kg}, as the total mass of n vertices.
double total_mass(const json& mass, long n) {
  if (!mass.is_object() || mass.size() != 1 || !(mass.contains("total") || mass.contains("per_vertex")))
    throw SceneError("mass", "expected {\"total\": kg} or {\"per_vertex\": kg}, got " + mass.dump());
  return mass.contains("total") ? positive(mass, "mass", "total")
                                : positive(mass, "mass", "per_vertex") * static_cast<double>(n);
}

void structural_only(const json& k, const std::string& kind) {
  for (const char* key : {"shear", "bend"})
    if (optional_number(k, "stiffness", key, 0) != 0)
      throw SceneError(std::string("stiffness.") + key,
                       "a " + kind + " has structural springs only: leave " + key + " out (or 0)");
}

void read_mesh(const json& root, const fs::path& folder, SceneFile& s) {
  const json& mesh = required(root, "", "mesh");
  const json& k = required(root, "", "stiffness");
  const json& mass = required(root, "", "mass");
  const std::string type = choice(required(mesh, "mesh", "type"), "mesh.type", {"grid", "chain", "obj"});
  const double k_structural = positive(k, "stiffness", "structural");
  if (type == "grid") {
    const json& size = required(mesh, "mesh", "size");
    if (!size.is_array() || size.size() != 2)
      throw SceneError("mesh.size", "expected [nx, ny], two whole numbers >= 2, got " + size.dump());
    const int nx = count(size[0], "mesh.size[0]"), ny = count(size[1], "mesh.size[1]");
    const double h = positive(mesh, "mesh", "spacing");
    const ClothStiffness stiffness{k_structural, optional_number(k, "stiffness", "shear", 0),
                                   optional_number(k, "stiffness", "bend", 0)};
    s.mesh = grid_cloth(nx, ny, (nx - 1) * h, (ny - 1) * h, stiffness, total_mass(mass, long(nx) * ny));
    s.F = grid_triangles(nx, ny);
    s.drawn_springs = (nx - 1) * ny + nx * (ny - 1);  // grid_cloth lists the structural ones first
  } else if (type == "chain") {
    structural_only(k, "chain");
    const int n = count(required(mesh, "mesh", "particles"), "mesh.particles");
    s.mesh = chain(n, positive(mesh, "mesh", "spacing"), k_structural, total_mass(mass, n) / n);
    s.drawn_springs = s.mesh.springs();
  } else {
    structural_only(k, "mesh read from an OBJ file");
    const json& file = required(mesh, "mesh", "file");
    if (!file.is_string()) throw SceneError("mesh.file", "expected a file name, got " + file.dump());
    const fs::path obj_path = folder / file.get<std::string>();
    try {
      const TriangleMesh obj = read_obj(obj_path.string());
      s.mesh = mesh_from_triangles(obj.V, obj.F, k_structural, total_mass(mass, obj.V.rows()));
      s.F = obj.F;
    } catch (const SceneError&) {
      throw;
    } catch (const std::exception& e) {
      throw SceneError("mesh.file", e.what());
    }
    s.drawn_springs = s.mesh.springs();
  }
}

// ---------------------------------------------------------------------------------------------
// Pins: indices and named sets of the rest shape
// ---------------------------------------------------------------------------------------------

// The vertices of a named set: top = largest y, left = smallest x (to a relative 1e-9).
std::vector<int> named_set(const Eigen::MatrixXd& X, const std::string& name) {
  const double eps = 1e-9 * std::max(1.0, (X.colwise().maxCoeff() - X.colwise().minCoeff()).maxCoeff());
  const auto edge = [&](int axis, bool high) {
    const double bound = high ? X.col(axis).maxCoeff() : X.col(axis).minCoeff();
    std::vector<int> out;
    for (int i = 0; i < X.rows(); ++i)
      if (std::abs(X(i, axis) - bound) <= eps) out.push_back(i);
    return out;
  };
  const auto ends = [&](const std::vector<int>& row) {  // its smallest-x and largest-x vertex
    const auto [lo, hi] = std::minmax_element(row.begin(), row.end(), [&](int a, int b) { return X(a, 0) < X(b, 0); });
    return std::vector<int>{*lo, *hi};
  };
  if (name == "top_edge") return edge(1, true);
  if (name == "bottom_edge") return edge(1, false);
  if (name == "left_edge") return edge(0, false);
  if (name == "right_edge") return edge(0, true);
  if (name == "top_corners") return ends(edge(1, true));
  std::vector<int> corners = ends(edge(1, true)), bottom = ends(edge(1, false));
  corners.insert(corners.end(), bottom.begin(), bottom.end());
  return corners;  // "corners"
}

Eigen::VectorXi read_pins(const json& root, const Mesh& mesh) {
  if (!root.contains("pins")) return {};
  const json& pins = root.at("pins");
  if (!pins.is_array()) throw SceneError("pins", "expected a list of vertex indices and set names, got " + pins.dump());
  const long n = mesh.vertices();
  std::set<int> pinned;
  for (std::size_t p = 0; p < pins.size(); ++p) {
    const std::string path = "pins[" + std::to_string(p) + "]";
    if (pins[p].is_string()) {
      for (int i : named_set(mesh.X, choice(pins[p], path, {"top_corners", "top_edge", "bottom_edge",
                                                            "left_edge", "right_edge", "corners"})))
        pinned.insert(i);
    } else if (pins[p].is_number_integer()) {
      const long i = pins[p].get<long>();
      if (i < 0 || i >= n)
        throw SceneError(path, "expected a vertex index in [0, " + std::to_string(n - 1) + "] (the mesh has " +
                                   std::to_string(n) + " vertices), got " + std::to_string(i));
      pinned.insert(static_cast<int>(i));
    } else {
      throw SceneError(path, "expected a vertex index or a set name such as \"top_corners\", got " + pins[p].dump());
    }
  }
  Eigen::VectorXi out(static_cast<Eigen::Index>(pinned.size()));
  std::copy(pinned.begin(), pinned.end(), out.data());
  try {
    validate_pins(n, out);
  } catch (const std::invalid_argument& e) {
    throw SceneError("pins", e.what());
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Forces, integrator and the run
// ---------------------------------------------------------------------------------------------

// The scene file's integrators: wb::Integrator's (the workbook's list of the fixed-step ones,
// stepped by the step driver), and the fast engine's adaptive pairs (sim/adaptive.h).
const std::map<std::string, Integrator> kFixedStep = {
    {"forward_euler", Integrator::forward_euler}, {"backward_euler", Integrator::backward_euler},
    {"symplectic_euler", Integrator::symplectic_euler}, {"heun", Integrator::heun},
    {"rk4", Integrator::rk4}, {"linearly_implicit", Integrator::linearly_implicit}};
const std::set<std::string> kAdaptivePairs = {"dopri54", "rk87"};

std::set<std::string> integrator_names() {
  std::set<std::string> names = kAdaptivePairs;
  for (const auto& [key, integrator] : kFixedStep) names.insert(key);
  return names;
}

// Chapter 3's backward Euler solves a dense 6n x 6n system each step.
void check_backward_euler_size(const SceneFile& s) {
  if (s.integrator == "backward_euler" && s.mesh.vertices() > 1000)
    throw SceneError("integrator", "backward_euler is chapter 3's dense 6n x 6n solve: expected at most 1000 "
                                   "vertices, got " + std::to_string(s.mesh.vertices()) +
                                   "; use linearly_implicit, its sparse form");
}

void read_run(const json& root, double duration_override, SceneFile& s) {
  if (root.contains("gravity")) {
    const json& g = root.at("gravity");
    if (!g.is_array() || g.size() != 3 || !std::all_of(g.begin(), g.end(), [](const json& x) { return x.is_number(); }))
      throw SceneError("gravity", "expected [gx, gy, gz], three numbers in m/s^2, got " + g.dump());
    s.g = {g[0].get<double>(), g[1].get<double>(), g[2].get<double>()};
  }
  s.damping = optional_number(root, "", "damping", 0);
  s.integrator = choice(required(root, "", "integrator"), "integrator", integrator_names());
  check_backward_euler_size(s);
  if (root.contains("hessian"))
    s.hessian = choice(root.at("hessian"), "hessian", {"exact", "projected"}) == "projected"
                    ? Hessian::projected : Hessian::exact;
  if (root.contains("solver")) s.solver = choice(root.at("solver"), "solver", {"ldlt", "cg", "automatic"});
  s.tolerance = optional_number(root, "", "tolerance", 1e-6, true);
  s.dt = positive(root, "", "dt");
  s.duration = duration_override > 0 ? duration_override : positive(root, "", "duration");
  s.fps = optional_number(root, "", "fps", 30, true);
  if (!s.adaptive() && 1 / s.fps < s.dt * (1 - 1e-9))
    throw SceneError("fps", "expected at most 1/dt = " + json(1 / s.dt).dump() +
                                " frames a second (one frame a step at most), got " + json(s.fps).dump());
  if (s.duration < s.dt) throw SceneError("duration", "expected at least one step dt = " + json(s.dt).dump() +
                                                          ", got " + json(s.duration).dump());
  if (s.duration * s.fps > 20000)
    throw SceneError("fps", "expected at most 20000 frames in all, got duration x fps = " +
                                json(s.duration * s.fps).dump());
}

}  // namespace

Scene SceneFile::scene() const {
  Scene s(mesh, pinned, g, dt, damping, hessian);
  if (const auto I = fixed_step_integrator()) s.integrator = *I;
  return s;
}

std::optional<Integrator> SceneFile::fixed_step_integrator() const {
  const auto it = kFixedStep.find(integrator);
  return it == kFixedStep.end() ? std::nullopt : std::optional<Integrator>(it->second);
}

bool SceneFile::adaptive() const { return kAdaptivePairs.count(integrator) > 0; }

long SceneFile::steps() const { return std::lround(duration / dt); }

Eigen::VectorXd SceneFile::frame_times() const {
  const long frames = static_cast<long>(std::floor(duration * fps * (1 + 1e-12))) + 1;
  return Eigen::VectorXd::LinSpaced(frames, 0, static_cast<double>(frames - 1) / fps);
}

SceneFile read_scene_file(const std::string& path, double duration_override) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the scene file " + path);
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    throw SceneError(path, std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) throw SceneError("(the file)", "expected a JSON object {...}, got " + root.dump());
  SceneFile s;
  s.name = fs::path(path).stem().string();
  if (root.contains("description") && root.at("description").is_string())
    s.description = root.at("description").get<std::string>();
  read_mesh(root, fs::path(path).parent_path(), s);
  s.pinned = read_pins(root, s.mesh);
  read_run(root, duration_override, s);
  return s;
}

}  // namespace wb::simulate
