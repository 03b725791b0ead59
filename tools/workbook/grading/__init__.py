"""The instructor's grader (`./workbook grade`, `grade-all`, `gradescope`).

Threat model (what a submission may try, and what stops it)
-----------------------------------------------------------
A submission is C++ that we compile and then run inside the test programs. We assume a
student may write anything in an exercise file: code that runs before main (static
initialisers), calls exit(0), loops, forks, prints fake GoogleTest lines, writes files, reads
files, or redefines functions the tests use.

* Only the exercise files named in chapters/NN/exercises.json are taken (submission.py), as
  regular files (no symlinks), at most 256 KiB each. CMake files, headers, tests and
  given_*.cpp of a submission are never used.
* Everything is built in a copy of the instructor tree (a "slot", slot.py). When the grader
  runs as root, the student's files are compiled as a throw-away user id that cannot read
  solutions/, tests/hidden/, tests/mutants/ or the build folder (sandbox.compile_main, wired in
  as CMake's compiler launcher), so `#include "../../solutions/..."` fails and its content never
  reaches the compiler log. Independently, every header a student object depends on must lie
  in chapters/ or the system include folders (checks.py).
* A student object may not define a symbol that the rest of the test program defines: the
  test helpers (wb::test::near_rel returning true), GoogleTest, main, GSL's driver or libc/libm
  functions the oracles call (checks.py). Otherwise it could make the oracle agree with it.
* Each test runs in its own process (sandbox.run_test), as a fresh user id that owns nothing
  but that test's private folder: its working folder is a new empty directory, the test program
  is a hard link to an execute-only copy, the environment is minimal, and limits apply to time
  (wall clock and CPU), memory, file size, open files and processes. Afterwards every process of
  that uid is killed, so nothing it forked survives into the next test. The slot (solutions,
  hidden tests, the reference build) and the other chapters' programs are not readable by it;
  nor is the instructor tree itself, provided it is not world-readable (run_autograder makes
  it so on Gradescope; elsewhere `grade` warns and `--protect-source` does it).
* A test passes only if two independent things say so. (1) GoogleTest's JSON report, written to
  a random file name the grader chose (what the program prints is only shown, never parsed; no
  report, or one that does not name the one test we asked for, or says it did not complete =
  not passed). (2) The verdict from observations, decided in the grader's process: every check
  helper (wb::test::near, near_rel, matrices_near, has_order) writes what it observed to a
  stream the grader asked for (tests/support/observations.h); the grader re-applies each
  check's predicate to the student's observed numbers with the *expected value and tolerance of
  the trusted reference run* (run by the grader, kept in the slot, never readable by the test
  uid). A missing, repeated or malformed check = not passed. In a graded run no expected value
  leaves the test process (--wb-withhold-expected: the stream and the failure messages carry
  only what the student's code produced; the grader puts the expected values back into the
  messages). So a report forged before main, at exit or by rewriting files does not pass: the
  forger would have to produce the right numbers, that is, to solve the exercise.
  `verify` proves that the two verdicts agree on the reference, the skeleton and every mutant,
  and that every graded test has at least one observed check.
  results.json is written by the grader, at the end, to a path the test uid cannot write.

What remains possible (stated, not solved): the test harness and the student's code share one
address space. A student who deliberately reads the expected values out of the process's
memory (the oracle's numbers exist there while a check runs) and writes them as observations,
or patches the harness in memory, can still forge a pass; so can one who reimplements every
oracle of a test (GSL reference runs, closed forms) to compute the expected numbers, which is
more work than the exercise. Checks written with plain EXPECT_LT / ASSERT_EQ are decided by the
report alone; a test whose every check is of that kind would be forgeable, which `verify`
rejects. Such code is in the submitted source for anyone to read. Hidden tests run inside the
student's process, so their failure messages can be observed by that process (without their
expected values). When the grader does not run as root there is no second user: tests still
run in a fresh folder with limits, but as you, and can read what you can read (the grader
warns). Network access is not restricted.
"""
