// A wrong solution for tests/tools/test_repair.py (not a catalogued mutant): the speed squared
// written out by coordinates, z left out.
#include "springs_3d.h"

namespace wb {

double particle_kinetic_energy(const Vector3d& v, double m) {
  const double speed2 = v.x() * v.x() + v.y() * v.y();
  return 0.5 * m * speed2;
}

}  // namespace wb
