// MUTANT phase_matrix.static_initialised_once -- A = diag(m, 1) kept in a static initialised on
// the first call: every later spring gets the first spring's mass on its velocity row.
#include "phase_space.h"

namespace wb {
Matrix2d phase_matrix(const Spring1D& s) {
  static const Matrix2d A = Vector2d(s.m, 1.0).asDiagonal();
  return A;
}
}  // namespace wb
