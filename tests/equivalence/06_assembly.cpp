// Random inputs of chapter 6's exercises (see equivalence.h and mesh.h). The step's M, K and
// f come from the reference's own assembly (the program calls only the exercise under test
// from the copies: the other exercises are the reference's).
#include "mesh.h"

namespace wb::equivalence {
namespace {

template <typename F>
Case of_mesh(F f) {
  return [f](Draw& d, std::ostream& in, Numbers& out) {
    const Mesh h = mesh(d);
    in << h.text;
    out << f(h.q, h.E, h.l0, h.k);
  };
}

const Register mass("mass_matrix", [](Draw& d, std::ostream& in, Numbers& out) {
  const VectorXd m = d.vector(d.integer(1, 6), 0.1, 3);
  in << "m = " << text(m);
  out << mass_matrix(m);
});
const Register forces("assemble_forces", of_mesh(assemble_forces));
const Register stiffness("assemble_stiffness", of_mesh(assemble_stiffness));
const Register step("linearly_implicit_step", [](Draw& d, std::ostream& in, Numbers& out) {
  const Mesh h = mesh(d);
  const VectorXd v = d.vector(3 * h.n, -1, 1);
  const double dt = d.uniform(0.001, 0.1);
  in << h.text << ", v = " << text(v) << ", dt = " << dt;
  const MeshState next = linearly_implicit_step(h.q, v, mass_matrix(h.m),
                                                assemble_stiffness(h.q, h.E, h.l0, h.k),
                                                assemble_forces(h.q, h.E, h.l0, h.k), dt);
  out << next.q << next.v;
});

}  // namespace
}  // namespace wb::equivalence

int main(int argc, char** argv) { return wb::equivalence::run(argc, argv); }
