// A scene file of `./workbook simulate` (data/scenes/*.json, format: data/scenes/scene.schema.json)
// read into the workbook's types: the mesh from the given builders of chapters/common (grid_cloth,
// chain, read_obj + mesh_from_triangles), the pins resolved to vertex indices, and the run.
// The schema is checked by the CLI before this program runs; read_scene_file checks again what
// only the mesh can tell (a pin out of range, a malformed OBJ, shear springs on a chain, fps
// against dt) and, read on its own, reports a missing field or a wrong type with its path too.
#pragma once

#include "wb/mesh.h"
#include "wb/scene.h"

#include <Eigen/Core>

#include <optional>
#include <stdexcept>
#include <string>

namespace wb::simulate {

/// A scene file that cannot be simulated: what() is "FIELD: what was expected, what came",
/// FIELD a path into the file such as "pins[2]" or "mesh.file".
class SceneError : public std::invalid_argument {
 public:
  SceneError(const std::string& field, const std::string& message);
};

struct SceneFile {
  std::string name;          ///< the file's stem, e.g. "hanging_cloth"
  std::string description;   ///< optional text for the figures
  Mesh mesh;                 ///< #V vertices, #E springs (validate_mesh holds)
  Eigen::MatrixXi F;         ///< #F by 3 triangles to draw and export (a grid's cells, an OBJ's faces; none for a chain)
  Eigen::Index drawn_springs = 0;  ///< the first springs drawn in the frames (a grid's structural ones)
  Eigen::VectorXi pinned;    ///< pinned vertex indices, sorted, each once
  Eigen::Vector3d g{0, 0, -9.81};
  double damping = 0;        ///< alpha >= 0
  std::string integrator;    ///< a name of the schema's "integrator" enum
  Hessian hessian = Hessian::projected;  ///< wb::Scene's default
  std::string solver = "automatic";
  double tolerance = 1e-6;   ///< the adaptive pairs' error per step
  double dt = 0, duration = 0, fps = 30;

  /// The scene as the workbook's wb::Scene (checks it), stepped by its integrator when that is
  /// one of wb::Integrator's (the fixed-step ones); an adaptive pair's steps are its own.
  Scene scene() const;
  /// The file's integrator as one of wb::Integrator's; none for an adaptive pair.
  std::optional<Integrator> fixed_step_integrator() const;
  /// Steps of dt over the duration: round(duration / dt).
  long steps() const;
  /// The frame times 0, 1/fps, 2/fps, ... <= duration.
  Eigen::VectorXd frame_times() const;
  /// dopri54 or rk87: an adaptive pair of the fast engine (sim/adaptive.h), not a wb::Integrator.
  bool adaptive() const;
};

/// Reads and checks a scene file. duration_override > 0 replaces the file's duration (for a
/// short test run). Throws SceneError (a field's problem) or std::runtime_error (unreadable).
SceneFile read_scene_file(const std::string& path, double duration_override = 0);

}  // namespace wb::simulate
