// Random inputs of chapter 1's exercises (see equivalence.h): springs of any mass and
// stiffness, positions and velocities of both signs, times from 0 to a few periods.
#include "spring.h"

namespace wb::equivalence {
namespace {

template <typename F>
Case of_q(F f) {   // an exercise f(s, x) of a spring and one number of either sign
  return [f](Draw& d, std::ostream& in, Numbers& out) {
    const Spring1D s = spring(d);
    const double x = d.coin() ? d.either_sign(0.01, 3) : d.either_sign(0, 0.01);
    in << text(s) << ", x = " << x;
    out << f(s, x);
  };
}

const Register kinetic("kinetic_energy", of_q(kinetic_energy));
const Register potential("potential_energy", of_q(potential_energy));
const Register force_("force", of_q(force));
const Register stiffness_("stiffness", of_q(stiffness));
const Register exact("exact_solution", [](Draw& d, std::ostream& in, Numbers& out) {
  const Spring1D s = spring(d);
  const State1D y0 = state(d);
  const double t = d.uniform(0, 20);
  in << text(s) << ", y0 = " << text(y0) << ", t = " << t;
  out << exact_solution(s, y0, t);
});

}  // namespace
}  // namespace wb::equivalence

int main(int argc, char** argv) { return wb::equivalence::run(argc, argv); }
