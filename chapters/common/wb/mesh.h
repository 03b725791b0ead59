// Mass-spring meshes (chapters 5-7): the arrays a simulation needs, the builders of the scenes
// the workbook uses (a chain, a grid cloth with structural, shear and bend springs, a triangle
// mesh turned into springs), and their argument checks. Students are given this file whole.
//
// Conventions (libigl style): vertex positions are a #V by 3 matrix X, one row a vertex; the
// generalised coordinates stack them, q = (x_0, y_0, z_0, x_1, y_1, z_1, ...) in R^{3n}.
#pragma once

#include "wb/core.h"

#include <Eigen/Core>

#include <string>

namespace wb {

/// A mass-spring mesh. Build one with the functions below; they check it with validate_mesh.
struct Mesh {
  Eigen::MatrixXd X;   ///< #V by 3 vertex positions in the rest configuration
  Eigen::MatrixXi E;   ///< #E by 2 springs: row j holds the vertex indices (a, b) of spring j
  Eigen::VectorXd l0;  ///< #E rest lengths, >= 0 (0: a linear spring, f = -k (x_a - x_b) on a)
  Eigen::VectorXd k;   ///< #E stiffnesses, > 0
  Eigen::VectorXd m;   ///< #V vertex masses, > 0

  long vertices() const { return static_cast<long>(X.rows()); }
  long springs() const { return static_cast<long>(E.rows()); }
};

/// Throws std::invalid_argument naming the first problem: X not #V by 3 or not finite, fewer
/// than 2 vertices, no spring, a spring index out of range, a spring from a vertex to itself,
/// a spring listed twice, a spring of zero length in X, l0, k or m of the wrong size or not
/// finite, l0 < 0, k or m not > 0.
void validate_mesh(const Mesh& mesh);

/// q = (x_0, y_0, z_0, x_1, ...): the #V by 3 positions X as one 3#V vector.
Eigen::VectorXd flatten(const Eigen::MatrixXd& X);
/// The inverse of flatten: a 3n vector as an n by 3 matrix (throws if the size is not 3n).
Eigen::MatrixXd unflatten(const Eigen::VectorXd& q);

/// A mesh on given vertices and springs, rest lengths measured in X: every spring has
/// stiffness k, every vertex mass m. Checked with validate_mesh.
Mesh mesh_from_springs(const Eigen::MatrixXd& X, const Eigen::MatrixXi& E, double k, double m);

/// n particles on the x axis, spacing `spacing`, joined by n - 1 springs of stiffness k;
/// every particle has mass m. n >= 2.
Mesh chain(int n, double spacing, double k, double m);

/// Stiffnesses of the three kinds of cloth spring (0 leaves that kind out; structural > 0).
struct ClothStiffness {
  double structural;  ///< (i, j)-(i+1, j) and (i, j)-(i, j+1): stretch
  double shear;       ///< (i, j)-(i+1, j+1) and (i+1, j)-(i, j+1): shear
  double bend;        ///< (i, j)-(i+2, j) and (i, j)-(i, j+2): bending (a crude, in-plane one)
};

/// An nx by ny grid cloth in the plane z = 0, from (0, 0, 0) to (width, height, 0). Vertex
/// (i, j), i < nx along x and j < ny along y, has index j * nx + i. The total mass is shared
/// equally among the vertices. nx, ny >= 2. Springs are listed structural first, then shear,
/// then bend; Mesh::E rows are (a, b) with a < b.
Mesh grid_cloth(int nx, int ny, double width, double height, const ClothStiffness& k,
                double total_mass);

/// A triangle mesh (vertices V, #V by 3; faces F, #F by 3, 0-based) as a mass-spring mesh:
/// every vertex a mass, every unique edge a spring of stiffness k at its length in V. The
/// total mass is lumped to the vertices by area (each triangle gives a third of its share to
/// each corner). Throws std::invalid_argument on a face index out of range, a face that
/// repeats a vertex, coincident vertices, a vertex in no face, a face of zero area only, or
/// non-positive k or total_mass.
Mesh mesh_from_triangles(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double k,
                         double total_mass);

}  // namespace wb
