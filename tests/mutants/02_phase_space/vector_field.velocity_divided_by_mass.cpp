// MUTANT vector_field.velocity_divided_by_mass -- ydot = f(y) / m: the whole right-hand side
// divided by the mass, as if A were m I, so qdot = v / m instead of v.
#include "phase_space.h"

namespace wb {
Vector2d vector_field(const Spring1D& s, const Vector2d& y) { return phase_rhs(s, y) / s.m; }
}  // namespace wb
