#include "wb/mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

namespace wb {
namespace {

[[noreturn]] void invalid(const std::string& message) { throw std::invalid_argument(message); }

std::string point(const Eigen::MatrixXd& X, Eigen::Index i) {
  std::ostringstream out;
  out.precision(10);
  out << "(" << X(i, 0) << ", " << X(i, 1) << ", " << X(i, 2) << ")";
  return out.str();
}

std::string spring_name(Eigen::Index j, int a, int b) {
  return "spring " + std::to_string(j) + " (" + std::to_string(a) + ", " + std::to_string(b) +
         ")";
}

}  // namespace

void validate_mesh(const Mesh& mesh) {
  const Eigen::Index n = mesh.X.rows(), s = mesh.E.rows();
  if (mesh.X.cols() != 3)
    invalid("mesh vertex positions X must be #V by 3 (got " + std::to_string(mesh.X.cols()) +
            " columns)");
  if (n < 2) invalid("a mass-spring mesh needs at least 2 vertices (got " + std::to_string(n) + ")");
  if (!mesh.X.allFinite()) invalid("mesh vertex positions X must be finite everywhere");
  if (s == 0) invalid("a mass-spring mesh needs at least one spring (got 0)");
  if (mesh.E.cols() != 2)
    invalid("mesh springs E must be #E by 2 (got " + std::to_string(mesh.E.cols()) + " columns)");
  require_size("rest lengths l0", mesh.l0.size(), s);
  require_size("stiffnesses k", mesh.k.size(), s);
  require_size("masses m", mesh.m.size(), n);
  // Each check names its spring only when it fails: a 64 x 64 cloth has 16,000 springs, and
  // five names a spring made it take as long as building the fast engine's whole system.
  const auto non_negative = [](double x) { return std::isfinite(x) && x >= 0; };
  const auto positive = [](double x) { return std::isfinite(x) && x > 0; };
  std::set<std::pair<int, int>> seen;
  for (Eigen::Index j = 0; j < s; ++j) {
    const int a = mesh.E(j, 0), b = mesh.E(j, 1);
    const auto name = [&] { return spring_name(j, a, b); };
    if (a < 0 || a >= n) require_index((name() + ": vertex a").c_str(), a, n);
    if (b < 0 || b >= n) require_index((name() + ": vertex b").c_str(), b, n);
    if (a == b) invalid(name() + " joins a vertex to itself");
    if (!seen.insert({std::min(a, b), std::max(a, b)}).second) invalid(name() + " is listed twice");
    if ((mesh.X.row(a) - mesh.X.row(b)).norm() == 0)
      invalid(name() + " has zero length: vertices " + std::to_string(a) + " and " +
              std::to_string(b) + " coincide at " + point(mesh.X, a));
    if (!non_negative(mesh.l0[j])) require_non_negative((name() + ": rest length l0").c_str(), mesh.l0[j]);
    if (!positive(mesh.k[j])) require_positive((name() + ": stiffness k").c_str(), mesh.k[j]);
  }
  for (Eigen::Index i = 0; i < n; ++i)
    if (!positive(mesh.m[i])) require_positive(("vertex " + std::to_string(i) + ": mass m").c_str(), mesh.m[i]);
}

Eigen::VectorXd flatten(const Eigen::MatrixXd& X) {
  if (X.cols() != 3)
    invalid("positions X must be #V by 3 (got " + std::to_string(X.cols()) + " columns)");
  Eigen::VectorXd q(3 * X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) q.segment<3>(3 * i) = X.row(i).transpose();
  return q;
}

Eigen::MatrixXd unflatten(const Eigen::VectorXd& q) {
  if (q.size() % 3 != 0)
    invalid("q must have a size that is a multiple of 3 (got " + std::to_string(q.size()) + ")");
  Eigen::MatrixXd X(q.size() / 3, 3);
  for (Eigen::Index i = 0; i < X.rows(); ++i) X.row(i) = q.segment<3>(3 * i).transpose();
  return X;
}

Mesh mesh_from_springs(const Eigen::MatrixXd& X, const Eigen::MatrixXi& E, double k, double m) {
  require_positive("stiffness k", k);
  require_positive("mass m", m);
  Mesh mesh{X, E, Eigen::VectorXd::Zero(E.rows()), Eigen::VectorXd::Constant(E.rows(), k),
            Eigen::VectorXd::Constant(X.rows(), m)};
  if (X.cols() == 3 && E.cols() == 2)
    for (Eigen::Index j = 0; j < E.rows(); ++j)
      if (E(j, 0) >= 0 && E(j, 0) < X.rows() && E(j, 1) >= 0 && E(j, 1) < X.rows())
        mesh.l0[j] = (X.row(E(j, 1)) - X.row(E(j, 0))).norm();
  validate_mesh(mesh);
  return mesh;
}

Mesh chain(int n, double spacing, double k, double m) {
  if (n < 2) invalid("a chain needs at least 2 particles (got " + std::to_string(n) + ")");
  require_positive("chain spacing", spacing);
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, 3);
  Eigen::MatrixXi E(n - 1, 2);
  for (int i = 0; i < n; ++i) X(i, 0) = spacing * i;
  for (int j = 0; j + 1 < n; ++j) E.row(j) << j, j + 1;
  return mesh_from_springs(X, E, k, m);
}

Mesh grid_cloth(int nx, int ny, double width, double height, const ClothStiffness& k,
                double total_mass) {
  if (nx < 2 || ny < 2)
    invalid("a grid cloth needs at least 2 by 2 vertices (got " + std::to_string(nx) + " by " +
            std::to_string(ny) + ")");
  require_positive("cloth width", width);
  require_positive("cloth height", height);
  require_positive("structural stiffness", k.structural);
  require_non_negative("shear stiffness", k.shear);
  require_non_negative("bend stiffness", k.bend);
  require_positive("cloth total mass", total_mass);
  const int n = nx * ny;
  Eigen::MatrixXd X(n, 3);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) X.row(j * nx + i) << width * i / (nx - 1), height * j / (ny - 1), 0;
  std::vector<std::pair<int, int>> springs;
  std::vector<double> stiffness;
  const auto add = [&](int i0, int j0, int i1, int j1, double kj) {
    if (kj <= 0 || std::max(i0, i1) >= nx || std::max(j0, j1) >= ny) return;
    const int a = j0 * nx + i0, b = j1 * nx + i1;
    springs.emplace_back(std::min(a, b), std::max(a, b));
    stiffness.push_back(kj);
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) add(i, j, i + 1, j, k.structural), add(i, j, i, j + 1, k.structural);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) add(i, j, i + 1, j + 1, k.shear), add(i + 1, j, i, j + 1, k.shear);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) add(i, j, i + 2, j, k.bend), add(i, j, i, j + 2, k.bend);
  Mesh mesh;
  mesh.X = X;
  mesh.E.resize(static_cast<Eigen::Index>(springs.size()), 2);
  mesh.l0.resize(mesh.E.rows());
  mesh.k.resize(mesh.E.rows());
  for (Eigen::Index s = 0; s < mesh.E.rows(); ++s) {
    const auto [a, b] = springs[static_cast<std::size_t>(s)];
    mesh.E.row(s) << a, b;
    mesh.l0[s] = (X.row(b) - X.row(a)).norm();
    mesh.k[s] = stiffness[static_cast<std::size_t>(s)];
  }
  mesh.m = Eigen::VectorXd::Constant(n, total_mass / n);
  validate_mesh(mesh);
  return mesh;
}

Mesh mesh_from_triangles(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double k,
                         double total_mass) {
  require_positive("stiffness k", k);
  require_positive("total mass", total_mass);
  if (V.cols() != 3) invalid("triangle mesh vertices V must be #V by 3");
  if (F.cols() != 3) invalid("triangle mesh faces F must be #F by 3");
  if (F.rows() == 0) invalid("a triangle mesh needs at least one face (got 0)");
  if (!V.allFinite()) invalid("triangle mesh vertices V must be finite everywhere");
  const Eigen::Index n = V.rows();
  // Coincident vertices: sort by x, compare neighbours within a tiny tolerance.
  const double scale = std::max(1.0, V.cwiseAbs().maxCoeff());
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return V(a, 0) < V(b, 0); });
  for (std::size_t s = 0; s < order.size(); ++s)
    for (std::size_t t = s + 1; t < order.size() && V(order[t], 0) - V(order[s], 0) <= 1e-12 * scale;
         ++t)
      if ((V.row(order[s]) - V.row(order[t])).norm() <= 1e-12 * scale)
        invalid("vertices " + std::to_string(std::min(order[s], order[t])) + " and " +
                std::to_string(std::max(order[s], order[t])) + " coincide at " +
                point(V, order[s]) + ": merge them before building springs");
  std::set<std::pair<int, int>> edges;
  Eigen::VectorXd area_share = Eigen::VectorXd::Zero(n);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const std::string face = "face " + std::to_string(f);
    for (int c = 0; c < 3; ++c) require_index((face + ": vertex index").c_str(), F(f, c), n);
    for (int c = 0; c < 3; ++c) {
      const int a = F(f, c), b = F(f, (c + 1) % 3);
      if (a == b) invalid(face + " uses vertex " + std::to_string(a) + " twice");
      edges.insert({std::min(a, b), std::max(a, b)});
    }
    const Eigen::Vector3d e1 = (V.row(F(f, 1)) - V.row(F(f, 0))).transpose();
    const Eigen::Vector3d e2 = (V.row(F(f, 2)) - V.row(F(f, 0))).transpose();
    const double area = 0.5 * e1.cross(e2).norm();
    for (int c = 0; c < 3; ++c) area_share[F(f, c)] += area / 3;
  }
  for (Eigen::Index i = 0; i < n; ++i)
    if (area_share[i] <= 0)
      invalid("vertex " + std::to_string(i) + " at " + point(V, i) +
              " is in no triangle of non-zero area, so it would get no mass");
  Eigen::MatrixXi E(static_cast<Eigen::Index>(edges.size()), 2);
  Eigen::Index j = 0;
  for (const auto& [a, b] : edges) E.row(j++) << a, b;
  Mesh mesh = mesh_from_springs(V, E, k, 1.0);
  mesh.m = total_mass * area_share / area_share.sum();
  validate_mesh(mesh);
  return mesh;
}

}  // namespace wb
