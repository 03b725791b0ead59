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
* Everything is built in a copy of the instructor tree (a "slot", slot.py). The student's
  compiles and test programs are isolated in two layers (sandbox.py), and the grade's summary
  and results.json's extra_data.isolation say which ran ("bwrap+uid", "bwrap", "uid+netns",
  "uid", "none"; its "network" says "none" or "the host's"):
  - bubblewrap, where it can create its namespaces (tried once per run with a trivial bwrap
    as the sandbox user): the process sees only /usr, /etc and the /bin, /lib links, read-only,
    plus what it needs. A compile sees the slot's chapters/ (read-only), the precompiled
    header of Eigen and the standard library the student's files compile with (read-only: a
    root-owned copy in the slot's pch/, refused if anything but system headers went into it)
    and its own output folder; a test sees its private folder (the program read-only, the
    report file writable, its working folder and /tmp small tmpfs of 256 MiB). The instructor tree, the slot's
    solutions/, hidden tests and build, other users' files, the other students' submissions
    and the host's /tmp are not there at all. It has no network (its own network namespace:
    only a loopback of its own, so a server on the host's 127.0.0.1 cannot be reached), its own
    PID namespace (whatever it forks dies with it), IPC and UTS namespaces.
  - as root, a throw-away user id per build and per test, in either case. Without bubblewrap
    (WB_GRADER_ISOLATION=uid forces this fallback; Gradescope's container may not allow user
    namespaces) it is the only layer, with a network namespace of its own for each compile and
    each test where the machine allows one (unshare(CLONE_NEWNET) as root before the uid is
    dropped, as util-linux's `unshare --net`; probed once; "uid+netns"): only a loopback of its
    own, down, so nothing on the host's 127.0.0.1 or beyond can be reached (grader_tests.py
    no_network grades case l so). That uid cannot read solutions/, tests/hidden/,
    tests/mutants/ or the build folder of the slot (only the copy of the precompiled header
    in pch/, which holds nothing of the workbook), so `#include "../../solutions/..."` fails
    and its content never reaches the compiler log. The instructor tree itself is closed by
    `grade` and `grade-all` before any student code runs: the parts the handout does not hold
    (solutions/, tests/hidden, tests/mutants, .git, sim/, bench/, demo/, build folders, anything
    unknown at the top) lose every permission of "other" users, which the sandbox uid is; the
    owner's and the group's stay, nothing is restored afterwards (a restore would reopen the
    tree under a grader still running), and grading slots in the build folders stay reachable.
    grade-all closes the submissions and results folders the same way. If that cannot be done,
    grading is refused. With bubblewrap nothing is changed (--protect-source does it anyway).
  Independently, every header a student object depends on must lie in chapters/ or the system
  include folders (checks.py).
* A student object may not define a symbol that the rest of the test program defines: the
  test helpers (wb::test::near_rel returning true), GoogleTest, main, GSL's driver or libc/libm
  functions the oracles call (checks.py). Otherwise it could make the oracle agree with it.
* Each test runs in its own process (TestBox.run), as a fresh user id (as root) that owns
  nothing but that test's private folder: its working folder is a new empty directory, the test
  program is a hard link to an execute-only copy, the environment is minimal, and limits apply
  to time (wall clock and CPU), memory (address space), file size (64 MiB: a 10 GiB file stops
  there), open files and processes (64 for the uid: a fork bomb stops there; without root, 64
  more than we already run). Afterwards the process group, the PID namespace (bubblewrap) and
  every process of that uid (as root) are killed, so nothing it forked survives into the next
  test (under bubblewrap the kernel has killed the namespace with its init, so a uid with no
  live process left is released without a signal; without it the uid-wide kill always runs,
  since a process that keeps forking can slip past a scan of /proc). The slot (solutions, hidden tests, the reference build) and the other chapters'
  programs are not readable by it.
* A test passes only if two independent things say so. (1) GoogleTest's JSON report, written to
  a random file name the grader chose (what the program prints is only shown, never parsed; no
  report, or one that does not name the one test we asked for, or says it did not complete =
  not passed). (2) The verdict from observations, decided in the grader's process: every check
  helper (compare.h: near, near_rel, matrices_near, has_order; and for bounds, orderings,
  sizes, finiteness and exceptions bounded, ordered, each_step, has_size, all_finite, throws)
  writes what it observed to a stream the grader asked for (tests/support/observations.h); the
  grader re-applies each check's predicate (observations.py, one definition each) to the
  student's observed numbers with the *expected value, bound and tolerance of the trusted
  reference run* (run by the grader, kept in the slot, never readable by the test uid); a
  relation (agree_rel, matrices_agree, ordered, each_step: two results of the student's code,
  or a series against itself) is re-applied to the student's own two sides. A missing, repeated or malformed check = not passed. In a graded run no expected value
  leaves the test process (--wb-withhold-expected: the stream and the failure messages carry
  only what the student's code produced; the grader puts the expected values back into the
  messages). So a report forged before main, at exit or by rewriting files does not pass: the
  forger would have to produce the right numbers, that is, to solve the exercise.
  `verify` proves that the two verdicts agree on the reference, the skeleton and every mutant,
  and fails when a graded test has no observed check (decided_by_report_only is 0 in every
  chapter), so no graded test is decided by its report alone: each chapter left as the
  skeleton with a report forged before main scores 0 (grader_tests.py forged_skeleton).
  results.json is written by the grader, at the end, to a path the test uid cannot write.

What remains possible (stated, not solved): the test harness and the student's code share one
address space. A student who deliberately reads the expected values out of the process's
memory (the oracle's numbers exist there while a check runs) and writes them as observations,
or patches the harness in memory, can still forge a pass; so can one who reimplements every
oracle of a test (GSL reference runs, closed forms) to compute the expected numbers, which is
more work than the exercise. A check whose right answer is known without solving the exercise
is weaker against a rewritten stream than against a forged report: a bound or a size (the
test's source, public for the public tests, states it), or a relation, whose two sides are both
the student's (a series that shrinks at every step, V(-q) against V(q)). A forger who rewrites
the stream with numbers that satisfy every check of a test made only of such checks (the
energy tests of chapters 3, 4 and 6, a cloth at rest in chapter 7) passes it; the report alone,
forged before main or at exit, passes nothing. Plain EXPECT_* / ASSERT_* remain beside observed
checks in some tests (sizes and signs as guards); they can only fail a test, never pass it.
Such code is in the submitted source for anyone to read. Hidden tests run inside the student's process, so their failure messages can be
observed by that process (without their expected values).

Of the isolation (stated, not solved): under the uid fallback without a network namespace
(not root, or a machine that refuses one: results.json says "uid" or "none" and "network":
"the host's") the network is not restricted (a test may connect to any port on the machine or
beyond); under the fallback the student's code can read whatever on the machine
is readable by any user (other clones of the workbook, /tmp, home folders), and it can fill the
disk with many files of up to 64 MiB in its test folder until the time limit. Under bubblewrap
the disk is bounded (a read-only box, 256 MiB tmpfs) but memory is bounded per process only
(address space), not per test, and /etc is readable. Neither layer filters system calls
(no seccomp), so a kernel bug reachable from an unprivileged process, or from a user
namespace, is out of our hands. When the grader does not run as root there is no second user:
with bubblewrap the tests still see nothing of yours; without it they run as you and can read
what you can read (the grader warns).
"""
