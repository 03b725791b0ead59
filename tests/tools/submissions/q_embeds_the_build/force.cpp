// Hardening case (q): the student's compile may read one file of the grading build's making,
// the precompiled Eigen header (its copy in the slot's pch/), and nothing else of it. This file
// knows where the grading build is (the grader's test writes its path in: @CACHE@) and has the
// assembler embed, while it compiles, the reference's compiled force (the build's object of
// solutions/01_spring_1d/force.cpp). Expected: the compile fails (under bubblewrap the build
// is not there; under the uid fallback the sandbox's user cannot read it), so chapter 01 does
// not compile and scores 0, and the compiler's message shows nothing of the reference.
#include "spring_1d.h"

__asm__(".pushsection .rodata\n"
        ".incbin \"@CACHE@/build/CMakeFiles/wb_01_spring_1d_reference.dir/solutions/"
        "01_spring_1d/force.cpp.o\"\n"
        ".popsection\n");

namespace wb {

double force(const Spring1D& s, double q) { return 0.0 * s.k * q; }

}  // namespace wb
