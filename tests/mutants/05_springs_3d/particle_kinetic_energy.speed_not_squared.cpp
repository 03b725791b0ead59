// MUTANT particle_kinetic_energy.speed_not_squared -- T = 1/2 m |v|: the norm of the velocity
// instead of v^T v (its square).
#include "springs_3d.h"

namespace wb {
double particle_kinetic_energy(const Vector3d& v, double m) { return 0.5 * m * v.norm(); }
}  // namespace wb
