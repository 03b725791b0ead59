// Eigen's own size and index checks, on and throwing, in the build of the student's files
// (the workbook's student build, the grading build, the demo's student page): an index past
// the end of a vector (v[n], E(E.rows(), 0)) or a 6-vector where a 3-vector goes throws
// std::logic_error naming the check, where a Release build would read past the end silently
// and a wrong answer could pass by luck. Included before Eigen itself (the precompiled header
// of the student's files begins with it; CMakeLists.txt), so that Eigen's eigen_assert is this.
// The reference and the tests keep Eigen's Release behaviour (no checks).
#pragma once

#include <stdexcept>

#define eigen_assert(x)                                                                   \
  do {                                                                                    \
    if (!(x))                                                                             \
      throw std::logic_error("an index past the end of a vector or matrix, or two sizes " \
                             "that do not match (Eigen's check failed: " #x ")");          \
  } while (false)
