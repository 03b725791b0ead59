// Random inputs of chapter 3's exercises (see equivalence.h and dynamics.h).
#include "dynamics.h"
#include "euler.h"
#include "spring.h"

namespace wb::equivalence {
namespace {

const Register forward("forward_euler_step", step_case(forward_euler_step));
const Register backward("backward_euler_step", step_case(backward_euler_step));
const Register symplectic("symplectic_euler_step", step_case(symplectic_euler_step));
const Register backward_1d("backward_euler_1d", [](Draw& d, std::ostream& in, Numbers& out) {
  const Spring1D s = spring(d);
  const State1D y = state(d);
  const double dt = d.uniform(0.001, 0.5);
  in << text(s) << ", (q, v) = " << text(y) << ", dt = " << dt;
  out << backward_euler_1d(s, y, dt);
});

}  // namespace
}  // namespace wb::equivalence

int main(int argc, char** argv) { return wb::equivalence::run(argc, argv); }
