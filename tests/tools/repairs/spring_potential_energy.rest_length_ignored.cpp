// A wrong solution for tests/tools/test_repair.py (not a catalogued mutant): the energy of a
// zero-rest-length spring, whatever l0 is.
#include "springs_3d.h"

namespace wb {

double spring_potential_energy(const Vector3d& x0, const Vector3d& x1, double l0, double k) {
  return 0.5 * k * (x1 - x0).squaredNorm();
}

}  // namespace wb
