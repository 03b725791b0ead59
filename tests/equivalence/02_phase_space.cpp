// Random inputs of chapter 2's exercises (see equivalence.h): springs, states (v, q) in every
// quadrant, energy levels and phases of any size.
#include "phase_space.h"
#include "spring.h"

namespace wb::equivalence {
namespace {

template <typename F>
Case of_state(F f) {   // an exercise f(s, y) of a spring and a state (v, q)
  return [f](Draw& d, std::ostream& in, Numbers& out) {
    const Spring1D s = spring(d);
    const Vector2d y(d.either_sign(0, 3), d.either_sign(0, 3));
    in << text(s) << ", y = " << equivalence::text(y);
    out << f(s, y);
  };
}

const Register matrix("phase_matrix", [](Draw& d, std::ostream& in, Numbers& out) {
  const Spring1D s = spring(d);
  in << text(s);
  out << phase_matrix(s);
});
const Register rhs("phase_rhs", of_state([](const Spring1D& s, const Vector2d& y) { return phase_rhs(s, y); }));
const Register field("vector_field", of_state([](const Spring1D& s, const Vector2d& y) { return vector_field(s, y); }));
const Register energy("total_energy", of_state([](const Spring1D& s, const Vector2d& y) { return total_energy(s, y); }));
const Register level("level_set_point", [](Draw& d, std::ostream& in, Numbers& out) {
  const Spring1D s = spring(d);
  const double E = d.integer(0, 7) == 0 ? 0.0 : d.uniform(0, 10);   // the rest point too
  const double theta = d.uniform(-20, 20);
  in << text(s) << ", E = " << E << ", theta = " << theta;
  out << level_set_point(s, E, theta);
});

}  // namespace
}  // namespace wb::equivalence

int main(int argc, char** argv) { return wb::equivalence::run(argc, argv); }
