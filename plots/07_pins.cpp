// Chapter 7 figures: the pinned/free constraint picture, frames of a cloth hanging from two
// corners with its energies over time, and a mesh read from an OBJ file (data/meshes/), pinned
// and simulated. All computed with the build's chapters 5-7 through the given driver.
#include "figure.h"
#include "pins.h"
#include "simulate.h"
#include "wb/mesh.h"
#include "wb/obj.h"
#include "wb/scene.h"

#include <cstdlib>
#include <string>
#include <vector>

using wb::plots::num;
using wb::plots::quote;
using wb::plots::Rows;

namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

// The springs of a state as segments "x y z dx dy dz" (the first `count` springs of the mesh).
Rows segments(const wb::Mesh& mesh, const Eigen::VectorXd& q, Eigen::Index count) {
  Rows rows;
  for (Eigen::Index j = 0; j < count; ++j) {
    const Eigen::Vector3d p = q.segment<3>(3 * mesh.E(j, 0)), d = q.segment<3>(3 * mesh.E(j, 1)) - p;
    rows.push_back({p[0], p[1], p[2], d[0], d[1], d[2]});
  }
  return rows;
}

Rows points(const Eigen::VectorXd& q, const Eigen::VectorXi& which) {
  Rows rows;
  for (Eigen::Index p = 0; p < which.size(); ++p)
    rows.push_back({q[3 * which[p]], q[3 * which[p] + 1], q[3 * which[p] + 2]});
  return rows;
}

// The hanging-cloth scene of the chapter: a 1 m square cloth, 15 x 15 vertices, 0.3 kg,
// lying flat (z = 0) and pinned at the two corners of its far edge (y = 1).
constexpr int kNx = 15, kNy = 15;
constexpr double kDt = 1.0 / 30;
const wb::ClothStiffness kCloth{800.0, 200.0, 40.0};
wb::Scene hanging_cloth() {
  // The projected spring Hessian: with the exact one, compressed shear springs make this
  // cloth's step matrix indefinite at step 6, and the driver stops (wb::IndefiniteStep).
  return wb::Scene(wb::grid_cloth(kNx, kNy, 1.0, 1.0, kCloth, 0.3), wb::top_corners(kNx, kNy),
                   kGravity, kDt, 0.0, wb::Hessian::projected);
}
std::string cloth_parameters() {
  return "15 x 15 cloth, 1 m, 0.3 kg, k = 800/200/40 (structural/shear/bend), dt = 1/30 s, "
         "projected spring Hessian";
}

std::string mesh_dir() {
  if (const char* dir = std::getenv("WB_MESH_DIR")) return dir;
  return std::string(WB_DATA_DIR) + "/meshes";
}

}  // namespace

WB_FIGURE(constraints, 7, "pinned nodes (red) and free nodes (blue) of a small mesh") {
  const int nx = 4, ny = 3, n = nx * ny;
  const wb::Mesh mesh = wb::grid_cloth(nx, ny, 1.5, 1.0, {1.0, 1.0, 0.0}, 1.0);
  Eigen::VectorXi pinned(3);
  pinned << wb::top_corners(nx, ny), 5;  // two top corners and one inner vertex
  wb::validate_pins(n, pinned);
  const Eigen::SparseMatrix<double> P = wb::selection_matrix(n, pinned);
  // A vertex is free when P selects its x coordinate: column 3i of P holds a 1.
  const Eigen::VectorXd selected = (Eigen::RowVectorXd::Ones(P.rows()) * P).transpose();
  Rows free_nodes, pinned_nodes, springs;
  for (int i = 0; i < n; ++i)
    (selected[3 * i] > 0 ? free_nodes : pinned_nodes).push_back({mesh.X(i, 0), mesh.X(i, 1),
                                                                  static_cast<double>(i)});
  for (Eigen::Index j = 0; j < mesh.springs(); ++j) {
    const Eigen::RowVector3d p = mesh.X.row(mesh.E(j, 0)), d = mesh.X.row(mesh.E(j, 1)) - p;
    springs.push_back({p[0], p[1], d[0], d[1]});
  }
  ctx.data("constraints_free", free_nodes);
  ctx.data("constraints_pinned", pinned_nodes);
  ctx.data("constraints_springs", springs);
  ctx.render("07_constraints", "07_constraints",
             {{"n", num(n)}, {"dofs", num(3.0 * n)}, {"free", num(static_cast<double>(P.rows()))},
              {"npinned", num(static_cast<double>(pinned_nodes.size()))}},
             900, 640);
}

WB_FIGURE(hanging_cloth, 7, "frames of a cloth pinned at two corners, falling and swinging to rest") {
  wb::Simulation sim(hanging_cloth());
  const wb::Mesh& mesh = sim.scene().mesh;
  const Eigen::Index structural = (kNx - 1) * kNy + kNx * (kNy - 1);  // grid_cloth lists them first
  const std::vector<int> at = {0, 6, 12, 21, 36, 150};                 // steps of 1/30 s
  std::vector<Rows> frames, pins;
  wb::MeshState s = wb::rest_state(sim.scene());
  std::string times;
  for (int step = 0, k = 0; k < static_cast<int>(at.size()); ++step) {
    if (step == at[static_cast<std::size_t>(k)]) {
      frames.push_back(segments(mesh, s.q, structural));
      pins.push_back(points(s.q, sim.scene().pinned));
      times += (k ? " " : "") + num(step * kDt);
      ++k;
    }
    s = sim.step(s);
  }
  ctx.data_blocks("hanging_cloth", frames);
  ctx.data_blocks("hanging_cloth_pins", pins);
  ctx.render("07_hanging_cloth", "07_hanging_cloth",
             {{"times", quote(times)}, {"parameters", quote(cloth_parameters())}}, 1200, 760);
}

WB_FIGURE(cloth_energy, 7, "kinetic, spring and gravitational energy of the hanging cloth over time") {
  wb::Simulation sim(hanging_cloth());
  wb::MeshState s = wb::rest_state(sim.scene());
  Rows rows;
  const int steps = 180;  // 6 s
  for (int step = 0; step <= steps; ++step) {
    const wb::MeshEnergy e = wb::mesh_energy(sim.scene(), s);
    rows.push_back({step * kDt, e.T, e.V_springs, e.V_gravity, e.total()});
    if (step < steps) s = sim.step(s);
  }
  const double residual = sim.free_force(s.q).norm();
  ctx.data("cloth_energy", rows);
  ctx.render("07_cloth_energy", "07_cloth_energy",
             {{"parameters", quote(cloth_parameters())}, {"residual", num(residual)}});
}

WB_FIGURE(obj_cloth, 7, "a hexagonal cloth read from data/meshes/hexagon_cloth.obj, pinned at three corners") {
  const std::string path = mesh_dir() + "/hexagon_cloth.obj";
  const wb::TriangleMesh obj = wb::read_obj(path);
  const double k = 20.0;
  const wb::Mesh mesh = wb::mesh_from_triangles(obj.V, obj.F, k, 0.2);
  // Three alternate corners of the outer ring: the vertices farthest from the centre at
  // angles 0, 120 and 240 degrees.
  Eigen::VectorXi pinned(3);
  for (int c = 0; c < 3; ++c) {
    const double angle = 2 * M_PI * c / 3;
    const Eigen::RowVector3d corner(0.5 * std::cos(angle), 0.5 * std::sin(angle), 0.0);
    Eigen::Index best = 0;
    (mesh.X.rowwise() - corner).rowwise().squaredNorm().minCoeff(&best);
    pinned[c] = static_cast<int>(best);
  }
  wb::Simulation sim(wb::Scene(mesh, pinned, kGravity, kDt, 0.0, wb::Hessian::projected));
  const wb::MeshState start = wb::rest_state(sim.scene());
  const auto frames = sim.run(start, 90, 90);  // 3 s
  ctx.data_blocks("obj_cloth", {segments(mesh, start.q, mesh.springs()),
                                segments(mesh, frames.back().q, mesh.springs())});
  ctx.data("obj_cloth_pins", points(start.q, pinned));
  ctx.render("07_obj_cloth", "07_obj_cloth",
             {{"file", quote("data/meshes/hexagon_cloth.obj")},
              {"nv", num(static_cast<double>(mesh.vertices()))},
              {"ns", num(static_cast<double>(mesh.springs()))},
              {"nf", num(static_cast<double>(obj.F.rows()))}, {"k", num(k)}},
             1000, 700);
}
