#!/usr/bin/env python3
"""Tests of the feedback that points at the student's line (tools/workbook/repair/), on small
wrong solutions written for these tests (tests/tools/repairs/: none is a catalogued mutant):
the repair search names the line and the kind of a sign, an index, a loop-bound slip and a
coordinate left out of a sum; a
float computation is named as such; a loop that runs past the end is named with its line by
the sanitizer build; check's layout (one diagnosis, one crash sentence). Run by ctest
(tools.repair) with the build folder: python3 test_repair.py BUILD_DIR."""
import io
import sys
import tempfile
import unittest
from contextlib import redirect_stdout
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
from workbook import common, diagnosis, runner  # noqa: E402
from workbook.repair import batch, edits, feedback, sanitized, search, source  # noqa: E402

BUILD = Path(sys.argv.pop(1) if len(sys.argv) > 1 else ROOT / "build").resolve()
CASES = ROOT / "tests" / "tools" / "repairs"


def chapter_of(name):
    return common.find_chapter(name)


def public_tests(build, chapter, exercise):
    program = build / f"test_{chapter.name}_reference"
    return [t for t in runner.manifest(program) if t.exercise == exercise and not t.hidden]


def built(build, chapter_name):
    return (build / f"test_{chapter_of(chapter_name).name}_reference").is_file()


def search_case(case, chapter_name, tmp):
    ch = chapter_of(chapter_name)
    exercise = case.split(".")[0]
    e = ch.exercise(exercise)
    target = search.Target(CASES / f"{case}.cpp", exercise,
                           [t.name for t in public_tests(BUILD, ch, exercise)], BUILD,
                           f"test_{ch.name}_reference", Path(tmp), e.repair_rules,
                           command_source=ROOT / "solutions" / ch.name / e.file)
    return search.search(target, budget=240, quiet=True)


def build_alone(build, case, chapter_name, tmp):
    """The test program of a chapter with one case file in place of its exercise (compiled
    as it is, so that a report names the case file's own lines)."""
    ch = chapter_of(chapter_name)
    e = ch.exercise(case.split(".")[0])
    b = batch.Builder(build, CASES / f"{case}.cpp", f"test_{ch.name}_reference", Path(tmp),
                      command_source=ROOT / "solutions" / ch.name / e.file)
    ok, err = b.compile(CASES / f"{case}.cpp", Path(tmp) / "case.o", optimise="-O1")
    assert ok, err
    ok, err = b.link(Path(tmp) / "case.o", Path(tmp) / "case.exe")
    assert ok, err
    return Path(tmp) / "case.exe", ch, e


@unittest.skipUnless((BUILD / "compile_commands.json").is_file(), "no build folder")
class RepairSearch(unittest.TestCase):
    def check(self, case, chapter, line, kind_words):
        if not built(BUILD, chapter):
            self.skipTest(f"chapter {chapter} is not in this build")
        with tempfile.TemporaryDirectory(prefix="wb-repair-test-") as tmp:
            result = search_case(case, chapter, tmp)
        self.assertTrue(result.found, f"no repair of {case} ({result.tried} tried, {result.note})")
        best = result.repairs[0]
        self.assertEqual(best.lines, (line,), f"{case}: the best repair is at {best.lines}")
        kinds = " ".join(e.kind for e in best.edits)
        self.assertTrue(any(w in kinds for w in kind_words), f"{case}: kind {kinds!r}")
        text = "\n".join(feedback.lines(result, f"tests/tools/repairs/{case}.cpp", show=True))
        self.assertIn(f"{case}.cpp:{line}", text)
        original = (CASES / f"{case}.cpp").read_text().splitlines()[line - 1].strip()
        self.assertIn(f"- {original}", text)   # the student's own line, and its edit
        print(f"\n{case}:\n{text}")
        return result

    def test_a_sign(self):
        self.check("exact_solution.sign_of_the_sine_term", "01", 12, ["sign"])

    def test_an_index(self):
        self.check("mass_matrix.coordinate_times_three", "06", 14, ["index"])

    def test_a_loop_bound(self):
        self.check("assemble_forces.last_spring_left_out", "06", 12, ["loop's bound"])

    def test_a_coordinate_left_out(self):
        self.check("particle_kinetic_energy.without_vz", "05", 8, ["coordinate left out"])


def parsed(path, chapter, exercise):
    command = batch.compile_command(BUILD, (ROOT / "solutions" / chapter.name /
                                            exercise.file).resolve())["command"]
    return source.Source(path, source.compile_flags(command))


@unittest.skipUnless((BUILD / "compile_commands.json").is_file(), "no build folder")
class WholeValue(unittest.TestCase):
    """A repair that changes a variable as a whole where it is used (-grad at `return grad;`)
    is right, but the slip is where the variable is computed: the feedback names that line."""

    def test_the_line_that_computes_it_is_named(self):
        if not built(BUILD, "05"):
            self.skipTest("chapter 05 is not in this build")
        case = "spring_gradient.halves_swapped"
        ch = chapter_of("05")
        src = parsed(CASES / f"{case}.cpp", ch, ch.exercise("spring_gradient"))
        use = src.text.index("return grad;") + len("return ")
        negated = edits.Edit(use, use + len("grad"), "-grad", "sign_missing", "the sign of this term",
                             1, "grad")
        computed = search.whole_values(src, [negated])
        self.assertEqual(computed, {"grad": (10,)}, "grad is given its value at line 10 only")
        result = search.Result([search.Repair((negated,), (11,), computed)], 1, 1, 1.0, set(), "", src)
        text = "\n".join(feedback.lines(result, f"tests/tools/repairs/{case}.cpp"))
        self.assertIn("grad is computed at line 10: the slip is likely there", text)
        print("\n" + text)


@unittest.skipUnless((BUILD / "compile_commands.json").is_file(), "no build folder")
class OneLineOneBlock(unittest.TestCase):
    """Two edits of one line (two numbers of a formula) are one block of the feedback: the
    line once, a caret under each, the line changed once."""

    def test_two_edits_of_a_line_are_one_block(self):
        if not built(BUILD, "01"):
            self.skipTest("chapter 01 is not in this build")
        case = "exact_solution.sign_of_the_sine_term"
        ch = chapter_of("01")
        src = parsed(CASES / f"{case}.cpp", ch, ch.exercise("exact_solution"))
        line = "const double q = y0.q * std::cos(phase) - y0.v / omega * std::sin(phase);"
        at = src.text.index(line)
        cos, sin = at + line.index("cos"), at + line.index("sin")
        pair = tuple(edits.Edit(x, x + 3, y, "variable", "this function", 2, src.text[x:x + 3])
                     for x, y in ((cos, "sin"), (sin, "cos")))
        result = search.Result([search.Repair(pair, (12,))], 2, 2, 1.0, set(), "", src)
        text = feedback.lines(result, f"tests/tools/repairs/{case}.cpp", show=True)
        self.assertEqual(sum(l.startswith("  where:") for l in text), 1, "\n".join(text))
        self.assertIn("in `cos` and `sin`", text[1])
        self.assertEqual(text[3].count("^^^"), 2, text[3])
        self.assertIn("(each of the 2 marked)", text[4])
        self.assertIn("y0.q * std::sin(phase) - y0.v / omega * std::cos(phase)", "\n".join(text))


def in_namespace(includes, functions):
    """A file of the workbook: the includes, then the functions inside namespace wb."""
    return "".join(f"#include {h}\n" for h in includes) + "namespace wb {\n" + functions + \
        "}  // namespace wb\n"


RULE_CASES = [   # (chapter, exercise, a wrong body of our own, the rule, the repaired text)
    ("01", "exact_solution", in_namespace(['"spring_1d.h"', '<cmath>'], """\
State1D exact_solution(const Spring1D& s, const State1D& y0, double t) {
  const double omega = std::sqrt(s.k / s.m);
  const double amplitude = std::hypot(y0.q, y0.v / omega);
  const double phase = std::atan(y0.v / omega / y0.q);
  return {amplitude * std::cos(omega * t - phase), -amplitude * omega * std::sin(omega * t - phase)};
}
"""), "quadrant_lost", "std::atan2(y0.v / omega, y0.q)"),
    ("07", "pinned_positions", in_namespace(['"pins.h"'], """\
VectorXd pinned_positions(const VectorXd& q, const Eigen::SparseMatrix<double>& P) {
  const VectorXd free_part = P.transpose() * (P * q);
  return free_part;
}
"""), "complement_kept", "q - (P.transpose() * (P * q))"),
    ("05", "gravity_potential_energy", in_namespace(['"springs_3d.h"', '<cmath>'], """\
double gravity_potential_energy(const Vector3d& x, double m, const Vector3d& g) {
  return m * std::fabs(g.dot(x));
}
"""), "abs_hides_the_sign", "-g.dot(x)"),
    ("01", "force", in_namespace(['"spring_1d.h"'], """\
double force(const Spring1D& s, double q) {
  return q > 0 && s.k > 0 ? -s.k * q : 0.0;   // no force for q < 0: a test too many
}
"""), "condition_part_extra", "s.k > 0"),
    ("03", "forward_euler_step", in_namespace(['"euler.h"'], """\
void forward_euler_step(const Dynamics& d, double dt, State& y, Workspace& w) {
  d.f(y.q, y.v, w.f);
  y.q += dt * y.v;
  y.v += dt * w.f / d.m(0);
}
"""), "one_coordinate_for_all", "y.v.array() += dt * w.f.array() / d.m.array()"),
    ("06", "mass_matrix", in_namespace(['"assembly.h"', '<vector>'], """\
Eigen::SparseMatrix<double> mass_matrix(const VectorXd& m) {
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    entries.push_back(Eigen::Triplet<double>(3 * i, 3 * i, m[i]));
  }
  Eigen::SparseMatrix<double> M(3 * m.size(), 3 * m.size());
  M.setFromTriplets(entries.begin(), entries.end());
  return M;
}
"""), "coordinate_loop_missing",
     "for (int c = 0; c < 3; ++c) entries.push_back(Eigen::Triplet<double>(3 * i + c, 3 * i + c, m[i]));"),
    ("02", "phase_rhs", in_namespace(['"phase_space.h"'], """\
Vector2d phase_rhs(const Spring1D& s, const Vector2d& y) {
  return Vector2d(y(1), -s.k * y(0));
}
"""), "state_order", "-s.k * y(1), y(0)"),
    ("07", "full_coordinates", in_namespace(['"pins.h"'], """\
VectorXd full_coordinates(const VectorXd& q_hat, const Eigen::SparseMatrix<double>& P,
                          const VectorXd& b) {
  const VectorXd free_part = P.transpose() * q_hat;
  return free_part;
}
"""), "parameter_unread", "free_part + b"),
    ("06", "mass_matrix", in_namespace(['"assembly.h"'], """\
Eigen::SparseMatrix<double> mass_matrix(const VectorXd& m) {
  const Eigen::Index n = m.size();
  Eigen::SparseMatrix<double> M(n, n);
  for (Eigen::Index i = 0; i < n; ++i) M.insert(i, i) = m(i);
  return M;
}
"""), "sizes_per_vertex", "3 * n, 3 * n);\n  for (Eigen::Index i = 0; i < n; ++i) "
     "for (int c = 0; c < 3; ++c) M.insert(3 * i + c, 3 * i + c) = m(i);"),
    ("02", "vector_field", in_namespace(['"phase_space.h"'], """\
Vector2d vector_field(const Spring1D& s, const Vector2d& y) {
  const Vector2d f = phase_rhs(s, y);
  return 1.0 / s.m * f;
}
"""), "factor_on_both_entries", "f.cwiseProduct(Eigen::Vector2d(1.0 / s.m, 1))"),
]


@unittest.skipUnless((BUILD / "compile_commands.json").is_file(), "no build folder")
class Rules(unittest.TestCase):
    """The error model's rules (an angle's quadrant, a projection's other part, an absolute
    value, a condition's extra part, one coordinate for all, the coordinates' loop, the state's
    order, a parameter never read, sizes per vertex, a factor on both entries of (q, v)) on
    wrong bodies of our own, none a catalogued mutant: each
    makes the edit that repairs it."""

    def test_each_rule_makes_its_repair(self):
        for chapter, exercise, text, rule, repaired in RULE_CASES:
            if not built(BUILD, chapter):
                continue
            ch = chapter_of(chapter)
            e = ch.exercise(exercise)
            with tempfile.TemporaryDirectory(prefix="wb-rule-test-") as tmp:
                path = Path(tmp) / e.file
                path.write_text(text)
                src = parsed(path, ch, e)
                made = [x.text for x in edits.generate(src, edits.rules(e.repair_rules))
                        if x.rule == rule]
            self.assertIn(repaired, made, f"{exercise}: the edits of {rule} were {made}")


@unittest.skipUnless((BUILD / "compile_commands.json").is_file(), "no build folder")
class RandomEquivalence(unittest.TestCase):
    """The mutation score's random differential testing (tests/equivalence/): every exercise
    has random inputs, and they tell a slip from an edit that changes nothing."""

    def test_every_exercise_has_random_inputs(self):
        for ch in common.chapters():
            program = BUILD / f"equivalence_{ch.name}"
            if not built(BUILD, ch.number):
                continue
            self.assertTrue(program.is_file(), f"{program} is not built")
            listed = runner_output([str(program), "--list"]).split()
            self.assertEqual(sorted(listed), sorted(e.name for e in ch.exercises), ch.name)

    def test_a_slip_differs_and_an_equivalent_edit_does_not(self):
        if not built(BUILD, "01"):
            self.skipTest("chapter 01 is not in this build")
        from workbook.repair import evaluate
        ch = chapter_of("01")
        path = ROOT / "solutions" / ch.name / "exact_solution.cpp"
        with tempfile.TemporaryDirectory(prefix="wb-equivalence-test-") as tmp:
            b = batch.Builder(BUILD, path, f"test_{ch.name}_reference", Path(tmp))
            src = source.Source(path, source.compile_flags(b.compile_cmd["command"]))
            made = edits.generate(src, edits.rules())
            # w -> -w changes nothing (cos is even, sin(-wt) / -w = sin(wt) / w); a sign does
            same = next(e for e in made if e.rule == "sign_missing" and e.old.startswith("std::sqrt"))
            slip = next(e for e in made if e.rule == "plus_minus")
            exe, alive = search.build_chunk(b, src, [(same,), (slip,)], 0)
            self.assertEqual(alive, {1, 2})
            program = f"equivalence_{ch.name}"
            self.assertEqual(evaluate.random_check(b, exe, 1, "exact_solution", program), "")
            differs = evaluate.random_check(b, exe, 2, "exact_solution", program)
            self.assertIn("y0 = (", differs)
            print(f"\n{slip.old!r} -> {slip.text!r} differs at: {differs}")


def runner_output(args):
    import subprocess
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout


@unittest.skipUnless((BUILD / "compile_commands.json").is_file(), "no build folder")
class UnusedParameter(unittest.TestCase):
    """A parameter the student's function never reads is named when no repair is found; the
    reference reads every parameter but those exercises.json lets it ignore."""

    def test_an_unread_parameter_is_named(self):
        if not built(BUILD, "05"):
            self.skipTest("chapter 05 is not in this build")
        ch = chapter_of("05")
        e = ch.exercise("spring_potential_energy")
        src = parsed(CASES / "spring_potential_energy.rest_length_ignored.cpp", ch, e)
        notes = feedback.unused(src, e)
        self.assertEqual(len(notes), 1, notes)
        self.assertIn("never reads its parameter l0 (double, line 7)", notes[0])
        print("\n" + notes[0])

    def test_the_reference_reads_what_it_needs(self):
        for ch in common.chapters():
            if not built(BUILD, ch.number):
                continue
            for e in ch.exercises:
                path = ROOT / "solutions" / ch.name / e.file
                if path.is_file():
                    self.assertEqual(feedback.unused(parsed(path, ch, e), e), [],
                                     f"{ch.name}/{e.file}: a parameter the reference ignores "
                                     "belongs in exercises.json's may_ignore")


@unittest.skipUnless((BUILD / "compile_commands.json").is_file(), "no build folder")
class FloatPrecision(unittest.TestCase):
    def test_a_float_computation_is_named(self):
        if not built(BUILD, "01"):
            self.skipTest("chapter 01 is not in this build")
        with tempfile.TemporaryDirectory(prefix="wb-float-test-") as tmp:
            program, ch, e = build_alone(BUILD, "exact_solution.in_single_precision", "01", tmp)
            facts = []
            for t in public_tests(BUILD, ch, e.name):
                o = runner.run_one(program, t, observe=True)
                facts += [f for obs in o.observations if not obs.passed
                          for f in diagnosis.facts(obs)]
        self.assertTrue(facts, "the float version fails no check")
        named = [f for f in facts if f.startswith("float precision?")]
        # the checks of one step are named; a long run's phase error is a factor, not 1
        self.assertGreater(len(named), len(facts) / 2, facts)
        self.assertFalse([f for f in facts if f.startswith("got = 1 x")], facts)
        print("\n" + named[0])


ASAN = BUILD.with_name(BUILD.name + "-asan")


@unittest.skipUnless((ASAN / "compile_commands.json").is_file(),
                     f"no sanitizer build in {ASAN} (ctest makes it in workbook.sanitize)")
class Sanitizer(unittest.TestCase):
    def test_a_loop_past_the_end_is_named_with_its_line(self):
        case = "heun_step.loop_one_past_the_end"
        if not built(ASAN, "04"):
            self.skipTest("chapter 04 is not in the sanitizer build")
        with tempfile.TemporaryDirectory(prefix="wb-asan-test-") as tmp:
            program, ch, e = build_alone(ASAN, case, "04", tmp)
            env = dict(__import__("os").environ, **sanitized.ENV)
            test = public_tests(BUILD, ch, e.name)[0]
            output = sanitized.run_output(program, test.name, 120, env)
        files = {str((CASES / f"{case}.cpp").resolve()): f"{case}.cpp"}
        sentence = sanitized.reduce(output, ch, files)
        self.assertIsNotNone(sentence, output[-2000:])
        self.assertIn(f"{case}.cpp:15", sentence)
        self.assertIn("y.q(i) = y.q(i)", sentence)   # the student's line itself
        print("\n" + sentence)

    def test_a_clean_run_says_nothing(self):
        ch = chapter_of("04")
        self.assertIsNone(sanitized.reduce("[  PASSED  ] 1 test.\n", ch, {}))

    def test_the_student_build_checks_eigen_indices(self):
        """Compiled as a student's file (chapters/common/eigen_checks.h), the loop one past the
        end fails its test with the check's message, which check then re-runs here for the
        line; the message check looks for is the header's."""
        header = (ROOT / "chapters" / "common" / "eigen_checks.h").read_text()
        self.assertIn(f'"{sanitized.EIGEN_CHECK}', header)
        if not built(BUILD, "04"):
            self.skipTest("chapter 04 is not in this build")
        case = CASES / "heun_step.loop_one_past_the_end.cpp"
        ch = chapter_of("04")
        with tempfile.TemporaryDirectory(prefix="wb-checks-test-") as tmp:
            b = batch.Builder(BUILD, case, f"test_{ch.name}_reference", Path(tmp),
                              command_source=ch.folder / "heun_step.cpp")
            ok, err = b.compile(case, Path(tmp) / "case.o")
            self.assertTrue(ok, err)
            ok, err = b.link(Path(tmp) / "case.o", Path(tmp) / "case.exe")
            self.assertTrue(ok, err)
            test = public_tests(BUILD, ch, "heun_step")[0]
            outcome = runner.run_one(Path(tmp) / "case.exe", test)
        self.assertEqual(outcome.status, "failed", outcome.message)
        self.assertIn(sanitized.EIGEN_CHECK, outcome.message)


class CheckLayout(unittest.TestCase):
    """check prints a crash once per exercise, in one sentence, and no framework banner; the
    named mistake once per exercise; and rebuilds a file put back with an older time."""

    def test_a_crash_is_one_sentence(self):
        from workbook.cmd_check import ChapterResult, print_chapter
        ch = chapter_of("06")
        tests = [t for t in runner.tests_from_source(ch) if t.exercise == "assemble_stiffness"
                 and not t.hidden]
        banner = ("the test program stopped (signal 11) before reporting:\nRunning main() from "
                  "gtest_main.cc\n[==========] Running 1 test from 1 test suite.")
        r = ChapterResult(ch, [runner.Outcome(t, "crashed", banner) for t in tests])
        out = io.StringIO()
        with redirect_stdout(out):
            print_chapter(r)
        text = out.getvalue()
        self.assertEqual(text.count("your code crashed (segmentation fault) in every test of "
                                    "assemble_stiffness"), 1, text)
        self.assertIn("an index out of range is the usual cause", text)
        self.assertIn("./workbook hint 06 assemble_stiffness", text)
        self.assertNotIn("gtest_main", text)
        self.assertNotIn("signal 11", text)


    def test_the_named_mistake_is_said_once_per_exercise(self):
        from workbook import cmd_check
        from workbook.cmd_check import ChapterResult, print_chapter
        ch = chapter_of("01")
        tests = [t for t in runner.tests_from_source(ch) if t.exercise == "force" and not t.hidden]
        r = ChapterResult(ch, [runner.Outcome(t, "failed", f"{t.name}: expected -6, got 6")
                               for t in tests])
        line = 'looks like "wrong_sign": the force has the wrong sign'
        notes = {t.name: diagnosis.Note([line], None, ["force.wrong_sign"]) for t in tests}
        real = cmd_check.diagnosis.chapter_feedback
        cmd_check.diagnosis.chapter_feedback = lambda chapter, outcomes: notes
        try:
            out = io.StringIO()
            with redirect_stdout(out):
                print_chapter(r)
        finally:
            cmd_check.diagnosis.chapter_feedback = real
        text = out.getvalue()
        self.assertGreater(len(tests), 1)
        self.assertEqual(text.count(line), 1, text)
        for t in tests:   # every failing test still has its line
            self.assertIn(t.name, text)

    def test_a_restored_older_file_is_rebuilt(self):
        """An exercise file whose content changed gets the time of now, even when the copy
        put back is older than the program (mv, cp -p): ninja compares times."""
        import os
        import time
        from workbook.cmd_check import touch_changed_files
        with tempfile.TemporaryDirectory(prefix="wb-mtime-") as tmp:
            folder = Path(tmp) / "chapters" / "01_x"
            folder.mkdir(parents=True)
            here = folder

            class Here(common.Chapter):
                folder = here
            ch = Here("01_x", "x", [common.Exercise("force", "force.cpp")])
            path = folder / "force.cpp"
            path.write_text("double force() { return 1; }\n")
            touch_changed_files([ch], Path(tmp) / "build")
            path.write_text("double force() { return 2; }\n")
            old = time.time() - 3600
            os.utime(path, (old, old))   # as `touch -d '1 hour ago'` leaves it
            touch_changed_files([ch], Path(tmp) / "build")
            self.assertGreater(path.stat().st_mtime, old + 3000)
            os.utime(path, (old, old))   # unchanged content: left alone
            touch_changed_files([ch], Path(tmp) / "build")
            self.assertAlmostEqual(path.stat().st_mtime, old, delta=1)


if __name__ == "__main__":
    unittest.main(verbosity=2)
