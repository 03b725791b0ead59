// Random inputs of chapter 5's exercises (see equivalence.h): end points apart, rest lengths
// shorter and longer than the spring (0 too: a linear spring), gravity in any direction, so
// that g . x takes both signs.
#include "equivalence.h"
#include "springs_3d.h"

namespace wb::equivalence {
namespace {

struct Spring {
  Vector3d x0, x1;
  double l0, k;
};

Spring spring(Draw& d, std::ostream& in) {
  Spring s{d.point(2), d.point(2), d.integer(0, 7) == 0 ? 0.0 : d.uniform(0.1, 3), d.uniform(0.5, 50)};
  while ((s.x1 - s.x0).norm() < 0.1) s.x1 = d.point(2);
  in << "x0 = " << text(s.x0) << ", x1 = " << text(s.x1) << ", l0 = " << s.l0 << ", k = " << s.k;
  return s;
}

template <typename F>
Case of_spring(F f) {
  return [f](Draw& d, std::ostream& in, Numbers& out) {
    const Spring s = spring(d, in);
    out << f(s.x0, s.x1, s.l0, s.k);
  };
}

template <typename F>
Case of_particle(F f) {   // f(x, m, g)
  return [f](Draw& d, std::ostream& in, Numbers& out) {
    const Vector3d x = d.point(3), g = d.point(10);
    const double m = d.uniform(0.1, 5);
    in << "x = " << text(x) << ", m = " << m << ", g = " << text(g);
    out << f(x, m, g);
  };
}

const Register kinetic("particle_kinetic_energy", [](Draw& d, std::ostream& in, Numbers& out) {
  const Vector3d v = d.point(3);
  const double m = d.uniform(0.1, 5);
  in << "v = " << text(v) << ", m = " << m;
  out << particle_kinetic_energy(v, m);
});
const Register length("spring_length", [](Draw& d, std::ostream& in, Numbers& out) {
  const Spring s = spring(d, in);
  out << spring_length(s.x0, s.x1);
});
const Register energy("spring_potential_energy", of_spring(spring_potential_energy));
const Register gradient("spring_gradient", of_spring([](const Vector3d& a, const Vector3d& b, double l0, double k) {
  return Vector6d(spring_gradient(a, b, l0, k));
}));
const Register hessian("spring_hessian", of_spring([](const Vector3d& a, const Vector3d& b, double l0, double k) {
  return Matrix6d(spring_hessian(a, b, l0, k));
}));
const Register gravity_energy("gravity_potential_energy", of_particle(gravity_potential_energy));
const Register gravity_grad("gravity_gradient", of_particle([](const Vector3d& x, double m, const Vector3d& g) {
  return Vector3d(gravity_gradient(x, m, g));
}));

}  // namespace
}  // namespace wb::equivalence

int main(int argc, char** argv) { return wb::equivalence::run(argc, argv); }
