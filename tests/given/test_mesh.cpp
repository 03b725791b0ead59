// Tests of the given mesh code (not graded): the builders make the meshes they promise, OBJ
// files are read into triangles and unique edges, and bad input of every kind is a clear
// std::invalid_argument (or std::runtime_error for a file that cannot be read).
#include "wb/mesh.h"
#include "wb/obj.h"
#include "wb/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

namespace {

template <class F>
std::string message_of(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (const std::runtime_error& e) {
    return std::string("runtime_error: ") + e.what();
  }
  return "(no exception thrown)";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

#define EXPECT_MESSAGE(call, part)                                                   \
  do {                                                                               \
    const std::string msg = message_of([&] { call; });                               \
    EXPECT_TRUE(contains(msg, part)) << "message: " << msg << "\nexpected to contain: " << part; \
  } while (0)

std::string data_dir() {
  return std::string(WB_DATA_DIR) + "/meshes";
}

wb::Mesh two_springs() {
  Eigen::MatrixXd X(3, 3);
  X << 0, 0, 0, 1, 0, 0, 1, 2, 0;
  Eigen::MatrixXi E(2, 2);
  E << 0, 1, 1, 2;
  return wb::mesh_from_springs(X, E, 10.0, 0.5);
}

}  // namespace

TEST(Mesh, FromSpringsMeasuresRestLengthsInX) {
  const wb::Mesh mesh = two_springs();
  EXPECT_EQ(mesh.vertices(), 3);
  EXPECT_EQ(mesh.springs(), 2);
  EXPECT_DOUBLE_EQ(mesh.l0[0], 1.0);
  EXPECT_DOUBLE_EQ(mesh.l0[1], 2.0);
  EXPECT_DOUBLE_EQ(mesh.k[1], 10.0);
  EXPECT_DOUBLE_EQ(mesh.m[2], 0.5);
}

TEST(Mesh, ValidationNamesTheFirstProblem) {
  wb::Mesh mesh = two_springs();
  EXPECT_NO_THROW(wb::validate_mesh(mesh));
  auto bad = mesh;
  bad.E(1, 1) = 7;
  EXPECT_MESSAGE(wb::validate_mesh(bad), "spring 1 (1, 7): vertex b must be an index in [0, 3) (got 7)");
  bad = mesh;
  bad.E(0, 1) = 0;
  EXPECT_MESSAGE(wb::validate_mesh(bad), "spring 0 (0, 0) joins a vertex to itself");
  bad = mesh;
  bad.E.row(1) << 1, 0;
  EXPECT_MESSAGE(wb::validate_mesh(bad), "spring 1 (1, 0) is listed twice");
  bad = mesh;
  bad.X.row(2) = bad.X.row(1);
  EXPECT_MESSAGE(wb::validate_mesh(bad), "spring 1 (1, 2) has zero length: vertices 1 and 2 coincide");
  bad = mesh;
  bad.k[0] = -3;
  EXPECT_MESSAGE(wb::validate_mesh(bad), "spring 0 (0, 1): stiffness k must be > 0 (got -3)");
  bad = mesh;
  bad.l0[1] = -0.5;
  EXPECT_MESSAGE(wb::validate_mesh(bad), "spring 1 (1, 2): rest length l0 must be >= 0 (got -0.5)");
  bad = mesh;
  bad.m[2] = 0;
  EXPECT_MESSAGE(wb::validate_mesh(bad), "vertex 2: mass m must be > 0 (got 0)");
  bad = mesh;
  bad.m.resize(2);
  EXPECT_MESSAGE(wb::validate_mesh(bad), "masses m must have size 3 (got 2)");
  bad = mesh;
  bad.X(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_MESSAGE(wb::validate_mesh(bad), "must be finite");
  EXPECT_MESSAGE(wb::mesh_from_springs(mesh.X, mesh.E, 0.0, 1.0), "stiffness k must be > 0 (got 0)");
  EXPECT_MESSAGE(wb::mesh_from_springs(mesh.X, mesh.E, 1.0, -2.0), "mass m must be > 0 (got -2)");
}

TEST(Mesh, FlattenStacksTheRowsOfX) {
  Eigen::MatrixXd X(2, 3);
  X << 1, 2, 3, 4, 5, 6;
  const Eigen::VectorXd q = wb::flatten(X);
  EXPECT_EQ(q, (Eigen::VectorXd(6) << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_EQ(wb::unflatten(q), X);
  EXPECT_MESSAGE(wb::unflatten(Eigen::VectorXd::Zero(4)), "multiple of 3 (got 4)");
}

TEST(Chain, HasNMinusOneSpringsOfTheSpacing) {
  const wb::Mesh c = wb::chain(5, 0.25, 100.0, 0.2);
  EXPECT_EQ(c.vertices(), 5);
  EXPECT_EQ(c.springs(), 4);
  for (Eigen::Index j = 0; j < 4; ++j) {
    EXPECT_EQ(c.E(j, 0), j);
    EXPECT_EQ(c.E(j, 1), j + 1);
    EXPECT_NEAR(c.l0[j], 0.25, 1e-15);
  }
  EXPECT_MESSAGE(wb::chain(1, 1.0, 1.0, 1.0), "at least 2 particles (got 1)");
}

TEST(GridCloth, HasStructuralShearAndBendSprings) {
  const int nx = 5, ny = 4;
  const wb::Mesh cloth = wb::grid_cloth(nx, ny, 2.0, 1.5, {300.0, 100.0, 10.0}, 0.6);
  EXPECT_EQ(cloth.vertices(), nx * ny);
  const int structural = (nx - 1) * ny + nx * (ny - 1), shear = 2 * (nx - 1) * (ny - 1),
            bend = (nx - 2) * ny + nx * (ny - 2);
  ASSERT_EQ(cloth.springs(), structural + shear + bend);
  EXPECT_NEAR(cloth.m.sum(), 0.6, 1e-14);
  const double dx = 2.0 / (nx - 1), dy = 1.5 / (ny - 1);
  std::set<std::pair<int, int>> unique;
  for (Eigen::Index j = 0; j < cloth.springs(); ++j) {
    EXPECT_LT(cloth.E(j, 0), cloth.E(j, 1));
    unique.insert({cloth.E(j, 0), cloth.E(j, 1)});
    const double expected_k = j < structural ? 300.0 : j < structural + shear ? 100.0 : 10.0;
    EXPECT_DOUBLE_EQ(cloth.k[j], expected_k) << "spring " << j;
  }
  EXPECT_EQ(static_cast<long>(unique.size()), cloth.springs());
  EXPECT_NEAR(cloth.l0[0], dx, 1e-14);                                   // structural along x
  EXPECT_NEAR(cloth.l0[structural], std::hypot(dx, dy), 1e-14);         // shear
  EXPECT_NEAR(cloth.l0[structural + shear], 2 * dx, 1e-14);             // bend along x
  EXPECT_EQ(wb::grid_cloth(3, 3, 1, 1, {1.0, 0.0, 0.0}, 1.0).springs(), 12);  // structural only
  EXPECT_EQ(cloth.X.row(wb::top_corners(nx, ny)[0]), Eigen::RowVector3d(0.0, 1.5, 0.0));
  EXPECT_EQ(cloth.X.row(wb::top_corners(nx, ny)[1]), Eigen::RowVector3d(2.0, 1.5, 0.0));
  EXPECT_MESSAGE(wb::grid_cloth(1, 4, 1, 1, {1, 1, 1}, 1), "at least 2 by 2 vertices (got 1 by 4)");
  EXPECT_MESSAGE(wb::grid_cloth(3, 3, 1, 1, {0, 1, 1}, 1), "structural stiffness must be > 0");
  EXPECT_MESSAGE(wb::grid_cloth(3, 3, 1, 1, {1, 1, 1}, 0), "cloth total mass must be > 0");
}

TEST(MeshFromTriangles, MakesOneSpringPerUniqueEdgeAndLumpsMassByArea) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  const wb::Mesh mesh = wb::mesh_from_triangles(V, F, 50.0, 2.0);
  EXPECT_EQ(mesh.springs(), 5);  // 4 sides and the shared diagonal once
  EXPECT_NEAR(mesh.m.sum(), 2.0, 1e-14);
  EXPECT_NEAR(mesh.m[0], 2.0 / 3, 1e-14);  // corners 0 and 2 touch both triangles
  EXPECT_NEAR(mesh.m[1], 1.0 / 3, 1e-14);
  EXPECT_NEAR(mesh.l0.maxCoeff(), std::sqrt(2.0), 1e-14);
}

TEST(MeshFromTriangles, RejectsBadTriangleMeshes) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 4;
  EXPECT_MESSAGE(wb::mesh_from_triangles(V, F, 1, 1), "face 0: vertex index must be an index in [0, 4) (got 4)");
  F << 0, 1, 1;
  EXPECT_MESSAGE(wb::mesh_from_triangles(V, F, 1, 1), "face 0 uses vertex 1 twice");
  F << 0, 1, 2;
  EXPECT_MESSAGE(wb::mesh_from_triangles(V, F, 1, 1), "vertex 3 at (0, 1, 0) is in no triangle");
  Eigen::MatrixXd W = V;
  W.row(3) = W.row(1);
  Eigen::MatrixXi G(2, 3);
  G << 0, 1, 2, 0, 2, 3;
  EXPECT_MESSAGE(wb::mesh_from_triangles(W, G, 1, 1), "vertices 1 and 3 coincide at (1, 0, 0)");
  EXPECT_MESSAGE(wb::mesh_from_triangles(V, G, -1, 1), "stiffness k must be > 0 (got -1)");
  EXPECT_MESSAGE(wb::mesh_from_triangles(V, Eigen::MatrixXi(0, 3), 1, 1), "at least one face");
}

TEST(Obj, ParsesTrianglesQuadsAndRelativeIndices) {
  const wb::TriangleMesh mesh = wb::parse_obj(
      "# a unit square and a triangle on top\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
      "f 1//1 2//1 3//1 4//1\n"
      "v 0.5 1.5 0.25\n"
      "f -3 -2 -1\n");
  ASSERT_EQ(mesh.V.rows(), 5);
  ASSERT_EQ(mesh.F.rows(), 3);  // the quad split into two triangles
  EXPECT_EQ(mesh.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(mesh.F.row(2), Eigen::RowVector3i(2, 3, 4));
  EXPECT_DOUBLE_EQ(mesh.V(4, 2), 0.25);
  EXPECT_EQ(wb::mesh_from_triangles(mesh.V, mesh.F, 1.0, 1.0).springs(), 7);
}

TEST(Obj, RejectsMalformedFilesClearly) {
  EXPECT_MESSAGE(wb::read_obj("/nonexistent/cloth.obj"),
                 "runtime_error: cannot open OBJ file '/nonexistent/cloth.obj'");
  EXPECT_MESSAGE(wb::parse_obj("v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n"),
                 "malformed OBJ OBJ text: line 2 is a vertex without three numbers: 'v 1 0'");
  EXPECT_MESSAGE(wb::parse_obj("v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n"),
                 "line 2 is a vertex without three numbers");
  EXPECT_MESSAGE(wb::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
                 "face 0 refers to vertex 4 (1-based), but there are only 3 vertices");
  EXPECT_MESSAGE(wb::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -7\n"),
                 "face 0 refers to vertex");
  EXPECT_MESSAGE(wb::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "malformed OBJ");
  EXPECT_MESSAGE(wb::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "it has no face");
  EXPECT_MESSAGE(wb::parse_obj("# nothing\n"), "it has no vertex");
  EXPECT_MESSAGE(wb::parse_obj("v 0 0 0\nv 1 0 0\nf 1 2\n"), "malformed OBJ");
  EXPECT_MESSAGE(wb::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "file 'x.obj'"),
                 "(no exception thrown)");
}

TEST(Obj, ReadsTheShippedHexagonCloth) {
  const wb::TriangleMesh mesh = wb::read_obj(data_dir() + "/hexagon_cloth.obj");
  EXPECT_EQ(mesh.V.rows(), 91);
  EXPECT_EQ(mesh.F.rows(), 150);
  EXPECT_NEAR(mesh.V.col(0).maxCoeff(), 0.5, 1e-12);
  const wb::Mesh cloth = wb::mesh_from_triangles(mesh.V, mesh.F, 200.0, 0.3);
  EXPECT_EQ(cloth.springs(), 91 + 150 - 1);  // Euler: a disc has V - E + F = 1
  EXPECT_NEAR(cloth.m.sum(), 0.3, 1e-14);
}

TEST(Scene, RejectsBadPinsGravityAndTimeSteps) {
  const wb::Mesh mesh = two_springs();
  const Eigen::Vector3d g(0, 0, -9.81);
  EXPECT_NO_THROW(wb::Scene(mesh, Eigen::VectorXi::Zero(0), g, 0.01));
  EXPECT_MESSAGE(wb::Scene(mesh, Eigen::VectorXi::Zero(0), g, 0.0), "time step dt must be > 0 (got 0)");
  EXPECT_MESSAGE(wb::Scene(mesh, Eigen::VectorXi::Zero(0), g, -0.1), "time step dt must be > 0");
  EXPECT_MESSAGE(wb::Scene(mesh, (Eigen::VectorXi(1) << 3).finished(), g, 0.01),
                 "pinned vertex must be an index in [0, 3) (got 3)");
  EXPECT_MESSAGE(wb::Scene(mesh, (Eigen::VectorXi(2) << 1, 1).finished(), g, 0.01),
                 "pinned vertex 1 is listed twice");
  EXPECT_MESSAGE(wb::Scene(mesh, (Eigen::VectorXi(3) << 0, 2, 1).finished(), g, 0.01),
                 "every vertex is pinned (3 of 3)");
  EXPECT_MESSAGE(wb::Scene(mesh, Eigen::VectorXi::Zero(0),
                           Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0), 0.01),
                 "gravity g must be finite everywhere");
  auto bad = mesh;
  bad.k[0] = 0;
  EXPECT_MESSAGE(wb::Scene(bad, Eigen::VectorXi::Zero(0), g, 0.01), "stiffness k must be > 0");
}
