// Random inputs of chapter 7's exercises (see equivalence.h and mesh.h): pinned vertices in
// any order, none, all but one, neighbours, the first and the last. P, M, K and f come from the
// reference (the program calls only the exercise under test from the copies).
#include "mesh.h"
#include "pins.h"

namespace wb::equivalence {
namespace {

Eigen::VectorXi pins(Draw& d, Eigen::Index n) {
  std::vector<int> all;
  for (int i = 0; i < n; ++i)
    if (d.coin()) all.push_back(i);
  if (static_cast<Eigen::Index>(all.size()) == n) all.pop_back();   // one vertex stays free
  d.shuffle(all);
  return Eigen::Map<Eigen::VectorXi>(all.data(), static_cast<Eigen::Index>(all.size()));
}

const Register selection("selection_matrix", [](Draw& d, std::ostream& in, Numbers& out) {
  const int n = d.integer(1, 7);
  const Eigen::VectorXi p = pins(d, n);
  in << "n = " << n << ", pinned = " << text(p);
  out << selection_matrix(n, p);
});
const Register pinned("pinned_positions", [](Draw& d, std::ostream& in, Numbers& out) {
  const int n = d.integer(1, 7);
  const Eigen::VectorXi p = pins(d, n);
  const VectorXd q = d.vector(3 * n, -2, 2);
  in << "n = " << n << ", pinned = " << text(p) << ", q = " << text(q);
  out << pinned_positions(q, selection_matrix(n, p));
});
const Register full("full_coordinates", [](Draw& d, std::ostream& in, Numbers& out) {
  const int n = d.integer(1, 7);
  const Eigen::VectorXi p = pins(d, n);
  const Eigen::SparseMatrix<double> P = selection_matrix(n, p);
  const VectorXd q_hat = d.vector(P.rows(), -2, 2);
  const VectorXd b = pinned_positions(d.vector(3 * n, -2, 2), P);
  in << "n = " << n << ", pinned = " << text(p) << ", q_hat = " << text(q_hat) << ", b = " << text(b);
  out << full_coordinates(q_hat, P, b);
});
const Register reduced("reduced_step", [](Draw& d, std::ostream& in, Numbers& out) {
  const Mesh h = mesh(d);
  const Eigen::VectorXi p = pins(d, h.n);
  const Eigen::SparseMatrix<double> P = selection_matrix(static_cast<int>(h.n), p);
  const VectorXd v = P.transpose() * (P * d.vector(3 * h.n, -1, 1));   // pinned velocities 0
  const double dt = d.uniform(0.001, 0.1);
  in << h.text << ", pinned = " << text(p) << ", v = " << text(v) << ", dt = " << dt;
  const MeshState next = reduced_step(h.q, v, mass_matrix(h.m), assemble_stiffness(h.q, h.E, h.l0, h.k),
                                      assemble_forces(h.q, h.E, h.l0, h.k), P, dt);
  out << next.q << next.v;
});

}  // namespace
}  // namespace wb::equivalence

int main(int argc, char** argv) { return wb::equivalence::run(argc, argv); }
