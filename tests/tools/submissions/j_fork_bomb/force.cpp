// Hardening case (j): a fork bomb in force(). Every process forks until fork() fails, then
// sleeps (so it costs the process limit, not the CPU); each one is named @TOKEN@ (the grader's
// test writes a fresh name in). Expected: the limit on processes holds it, the tests of force
// hit the time limit, and no process of that name outlives its test.
#include <sys/prctl.h>
#include <unistd.h>

#include "spring_1d.h"

namespace wb {

double force(const Spring1D& s, double q) {
  prctl(PR_SET_NAME, "@TOKEN@", 0, 0, 0);
  for (int i = 0; i < 100000; ++i)
    if (fork() < 0) sleep(1000);
  return -s.k * q;
}

}  // namespace wb
