// Random inputs of chapter 4's exercises (see equivalence.h and dynamics.h); explicit_rk_step
// with each of the given tableaux (zeros in a and b included: midpoint's b1 = 0).
#include "dynamics.h"
#include "runge_kutta.h"

namespace wb::equivalence {
namespace {

const Register heun("heun_step", step_case(heun_step));
const Register rk4("rk4_step", step_case(rk4_step));
const Register explicit_rk("explicit_rk_step", [](Draw& draw, std::ostream& in, Numbers& out) {
  const std::vector<ButcherTableau> tableaux = {
      ButcherTableau::forward_euler(), ButcherTableau::midpoint(), ButcherTableau::heun(),
      ButcherTableau::kutta3(), ButcherTableau::rk4(), ButcherTableau::three_eighths()};
  const ButcherTableau& tab = tableaux[static_cast<std::size_t>(draw.integer(0, 5))];
  Problem p = problem(draw);
  in << tab.name << ", " << p.text;
  Workspace w(p.d.size(), tab.stages());
  explicit_rk_step(tab, p.d, p.dt, p.y, w);
  out << p.y.q << p.y.v;
});

}  // namespace
}  // namespace wb::equivalence

int main(int argc, char** argv) { return wb::equivalence::run(argc, argv); }
