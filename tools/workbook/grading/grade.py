"""Grading one submission: take its exercise files, build its chapters (one build that keeps
going past a chapter that does not compile), run every test in its own sandboxed process, and
turn the outcomes into Gradescope's results.json."""
import json
import os
import time
import traceback
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from .. import diagnosis, observations, runner
from ..common import ROOT
from ..points import ChapterPoints
from . import checks, sandbox, submission

DEFAULT_TIMEOUT = 30      # seconds per test; the tests are written to take a few in Release
DEFAULT_MEMORY = 2048     # MiB of address space per test
MAX_OUTPUT = 8000         # characters of a test's message in results.json
MAX_LOG = 12000           # characters of a compiler log in results.json


@dataclass
class Options:
    timeout: float = DEFAULT_TIMEOUT
    memory_mb: int = DEFAULT_MEMORY
    jobs: int = 2
    build_untouched: bool = False   # build chapters whose files are the untouched skeleton


@dataclass
class ChapterGrade(ChapterPoints):
    chapter: object
    status: str                 # graded | compile_error | rejected | not_attempted | no_tests
    tests: list = field(default_factory=list)       # runner.TestCase (from the reference)
    outcomes: list = field(default_factory=list)    # runner.Outcome
    log: str = ""
    submitted: list = field(default_factory=list)   # exercise files taken


@dataclass
class Grade:
    student: str
    chapters: list = field(default_factory=list)
    notes: list = field(default_factory=list)
    layout: str = ""
    error: str = ""
    seconds: float = 0.0

    @property
    def points(self):
        return sum(c.points for c in self.chapters)

    @property
    def max_points(self):
        return sum(c.max_points for c in self.chapters)


# ---------------------------------------------------------------- building

def attempted(chapter, files):
    """Did the submission change any exercise file of this chapter from the skeleton?"""
    for e in chapter.exercises:
        data = files.get((chapter.name, e.file))
        skeleton = ROOT / "chapters" / chapter.name / e.file
        if data is not None and (not skeleton.is_file() or data != skeleton.read_bytes()):
            return True
    return False


def check_objects(slot, chapter):
    """'' when the student's objects are acceptable, else the reason (for the student)."""
    student_target = f"wb_{chapter.name}_student"
    objects = [checks.object_path(slot.build, student_target, f"chapters/{chapter.name}/{e.file}")
               for e in chapter.exercises]
    objects = [o for o in objects if o.is_file()]
    reasons = []
    # (the precompiled header's copy, pch/, shows among them only where GCC could not use it)
    for obj, header in checks.includes_outside(slot.build, objects, [slot.src / "chapters", slot.pch]):
        shown = header.replace(str(slot.src) + "/", "")
        reasons.append(f"{Path(obj).name[:-2]} includes {shown}, which is not part of the "
                       "workbook you were given: include only your chapter's headers, "
                       "chapters/common and the standard library or Eigen")
    for obj, symbol, what in checks.interposed_symbols(objects, trusted_symbols(slot, chapter)):
        reasons.append(f"{Path(obj).name[:-2]} defines {symbol}, which belongs to {what}; "
                       "the tests would call yours instead. Rename it, or make it static / put "
                       "it in an unnamed namespace")
    return "\n".join(reasons)


def trusted_symbols(slot, chapter):
    """What the chapter's test program defines besides the exercises (kept in the slot)."""
    reference = [checks.object_path(slot.build, f"wb_{chapter.name}_reference",
                                    f"solutions/{chapter.name}/{e.file}") for e in chapter.exercises]
    return slot.trusted_symbols(chapter, [r for r in reference if r.is_file()])


def prepare_trusted(slot, chosen, manifests, jobs):
    """Makes the trusted side that every submission is judged against (the reference run's
    observations, the test programs' own symbols) ahead of the first submission: Gradescope's
    image does it once in setup.sh, not once per student."""
    for ch in chosen:
        slot.trusted_observations(ch, manifests[ch.name], jobs)
        trusted_symbols(slot, ch)


def build(sub_files, slot, chosen, manifests, options, box, say):
    """Builds the chosen chapters of one submission in `slot` (which the caller holds) and
    installs the student programs into `box`. Returns {chapter name: ChapterGrade}."""
    grades = {}
    slot.swap_in(sub_files)
    builder = sandbox.UserId() if sandbox.ISOLATED else None
    try:
        to_build = []
        for ch in chosen:
            taken = [e.file for e in ch.exercises if (ch.name, e.file) in sub_files]
            tests = manifests.get(ch.name)
            if tests is None:
                tests = runner.tests_from_source(ch)
            g = ChapterGrade(ch, "graded", tests=tests, submitted=taken)
            grades[ch.name] = g
            if not tests:
                g.status = "no_tests"
                continue
            if not options.build_untouched and not attempted(ch, sub_files):
                g.status = "not_attempted"
                continue
            to_build.append(ch)
        if to_build:
            say(f"  building {', '.join(ch.name for ch in to_build)} ...")
            built = slot.build_students(to_build, builder.uid if builder else None)
        for ch in to_build:
            g = grades[ch.name]
            ok, log = built[ch.name]
            if not ok:
                g.status, g.log = "compile_error", log
                continue
            reason = check_objects(slot, ch)
            if reason:
                g.status, g.log = "rejected", reason
                continue
            box.install(slot.student_program(ch))
    finally:
        if builder:
            builder.release()
    return grades


# ---------------------------------------------------------------- running

def explain(outcome, run):
    """A clearer message for the ways a program can stop without reporting."""
    if outcome.status == "crashed" and run.returncode == 0:
        outcome.message = ("the test program exited with code 0 before this test finished "
                           "(does your code call exit()?); a test that did not finish is not "
                           "passed.\n" + outcome.message.split("\n", 1)[-1])
    elif outcome.status == "timeout":
        outcome.message += (" and was stopped: an endless loop, or a loop whose end condition "
                            "is never met (check how your loop counts its steps)")
    elif outcome.status == "crashed" and run.returncode < 0:
        outcome.message = (f"the test program was killed by signal {-run.returncode} "
                           "(a crash: out-of-range access, abort, or the memory limit).\n"
                           + outcome.message.split("\n", 1)[-1])
    return outcome


def trusted_verdict(outcome, run, trusted):
    """The outcome as the grader decides it: GoogleTest's report (which the student's process
    could forge) AND the checks' observed numbers against the trusted reference run's."""
    try:
        observed = observations.parse(run.observations, outcome.test.name).get(outcome.test.name, [])
    except observations.Tampered as e:
        observed = None
        why = f"its record of what the checks observed was not written by the tests ({e})"
    outcome.observations = observations.with_trusted_expectations(observed or [], trusted)
    claims_a_pass = outcome.passed or outcome.message.startswith(runner.PASSED_THEN_EXIT)
    outcome.message = observations.graded_message(outcome.message, trusted, outcome.observations)
    if not claims_a_pass:
        return outcome
    if observed is not None:
        ok, why = observations.verdict(trusted, observed)
        if ok is not False:
            return outcome
    return runner.Outcome(outcome.test, "failed",
                          "GoogleTest's report says this test passed, but the grader does not "
                          f"accept it: {why}.", outcome.seconds, outcome.observations)


def run_chapter(g, box, options, trusted):
    name = f"test_{g.chapter.name}_student"
    probe = box.run(name, ["--gtest_list_tests"], timeout=options.timeout,
                    memory_mb=options.memory_mb, report=False)
    if probe.timed_out:
        g.outcomes = [runner.Outcome(t, "timeout",
                                     f"the test program did not even start within "
                                     f"{options.timeout:.0f} s (an endless loop that runs "
                                     "before main, e.g. in a global variable's initialiser?)",
                                     options.timeout) for t in g.tests]
        return

    def one(test):
        run = box.run(name, [f"--gtest_filter={test.name}"], timeout=options.timeout,
                      memory_mb=options.memory_mb, observe=True)
        try:
            report = runner.parse_report(run.report)
        except (AttributeError, TypeError):
            report = None
        if report is not None and set(report) != {test.name}:
            report = None       # a report must be about the one test we asked for
        outcome = runner.classify(test, run.returncode, report, run.output, run.timed_out,
                                  options.timeout if run.timed_out else run.seconds)
        return trusted_verdict(explain(outcome, run), run, trusted.get(test.name, []))

    with ThreadPoolExecutor(max_workers=max(1, options.jobs)) as pool:
        g.outcomes = list(pool.map(one, g.tests))


def grade(submission_dir, slot, chosen, manifests, options, student=None, say=print):
    """Grades one submission. The slot must be prepared (Slot.prepare) for `chosen`."""
    start = time.monotonic()
    result = Grade(student or Path(submission_dir).name)
    sub = submission.collect(submission_dir, chosen)
    result.layout, result.notes = sub.layout, list(sub.notes)
    if not sub.files:
        result.notes.append("no exercise file was found in the submission: submit your "
                            "chapters/NN_name/*.cpp files (or the whole workbook folder)")
    with sandbox.TestBox() as box:
        with slot.locked():
            grades = build(sub.files, slot, chosen, manifests, options, box, say)
        for ch in chosen:
            g = grades[ch.name]
            if g.status == "graded":
                say(f"  running {len(g.tests)} tests of {ch.name} ...")
                run_chapter(g, box, options,
                            slot.trusted_observations(ch, g.tests, options.jobs))
            result.chapters.append(g)
    result.seconds = time.monotonic() - start
    return result


# ---------------------------------------------------------------- results.json

def _cut(text, limit):
    text = text.strip()
    return text if len(text) <= limit else "[... cut ...]\n" + text[-limit:]


def test_entry(o, g, note=None):
    chapter = g.chapter
    bonus = g.is_bonus(o.test)
    status_words = {"passed": "", "failed": "", "not_implemented": "",
                    "timeout": "TIME LIMIT: ", "crashed": "CRASHED: "}
    if o.status in ("failed", "not_implemented"):
        message = diagnosis.annotate(runner.clean_message(o.message), note)
    else:
        message = o.message
    return {
        # a bonus test is worth 0 of the maximum: Gradescope adds its score as extra credit
        "name": f"{chapter.name}: {o.test.name} ({o.test.exercise}{', bonus' if bonus else ''})",
        "score": o.test.points if o.passed else 0,
        "max_score": 0 if bonus else o.test.points,
        "status": "passed" if o.passed else "failed",
        "output": _cut(status_words.get(o.status, "") + message, MAX_OUTPUT),
        "visibility": "after_due_date" if o.test.hidden else "visible",
    }


def chapter_entry(g):
    ch = g.chapter
    texts = {
        "compile_error": ("does not compile", "Your code for this chapter does not compile, so "
                          "none of its tests could run (0 points for the chapter; the other "
                          "chapters are graded). The compiler says:\n\n" + _cut(g.log, MAX_LOG)),
        "rejected": ("not accepted", "Your code for this chapter compiles but cannot be graded "
                     "(0 points for the chapter):\n\n" + g.log),
        "not_attempted": ("not attempted", "Your exercise files of this chapter are the "
                          "untouched skeleton (or were not submitted): nothing to grade."),
        "no_tests": ("no graded tests", "This chapter has no graded tests yet."),
    }
    title, text = texts[g.status]
    return {"name": f"{ch.name}: {title}", "score": 0, "max_score": g.max_points,
            "status": "failed", "output": text, "visibility": "visible"}


def summary(result):
    lines = [f"Submission {result.student} ({result.layout or 'nothing found'})"]
    for g in result.chapters:
        label = {"graded": "", "compile_error": "does not compile",
                 "rejected": "not accepted", "not_attempted": "not attempted",
                 "no_tests": "no graded tests"}[g.status]
        if g.status == "graded":
            passed = sum(o.passed for o in g.outcomes)
            label = f"{passed}/{len(g.outcomes)} tests pass"
            if g.bonus_max_points:
                label += f", {g.bonus_points} of {g.bonus_max_points} bonus points included"
        lines.append(f"  {g.chapter.name:<20} {g.points:>4}/{g.max_points:<4} {label}")
    bonus = sum(g.bonus_points for g in result.chapters)
    lines.append(f"  {'total':<20} {result.points:>4}/{result.max_points:<4}"
                 + (f" ({bonus} of them bonus)" if bonus else ""))
    for note in result.notes:
        lines.append(f"  note: {note}")
    if result.error:
        lines.append(f"  GRADER ERROR: {result.error}")
    return "\n".join(lines)


def details(result, hidden=True):
    """What went wrong, per chapter, for the terminal."""
    lines = []
    for g in result.chapters:
        if g.status in ("compile_error", "rejected"):
            lines.append(f"\n{g.chapter.name}: {'the compiler says' if g.status == 'compile_error' else 'not accepted'}:")
            lines += ["    " + l for l in g.log.splitlines()[-25:]]
        for o in g.outcomes:
            if o.passed or (o.test.hidden and not hidden):
                continue
            text = runner.clean_message(o.message) if o.status in ("failed", "not_implemented") \
                else o.message
            first = text.strip().splitlines()[0] if text.strip() else o.status
            tag = " [hidden]" if o.test.hidden else ""
            lines.append(f"  x {g.chapter.name} {o.test.name}{tag}: {o.status}: {first[:160]}")
    return "\n".join(lines)


def results_json(result):
    tests, notes = [], {}
    for g in result.chapters:
        if g.status == "graded":
            notes[g.chapter.name] = diagnosis.chapter_feedback(g.chapter, g.outcomes)
            tests += [test_entry(o, g, notes[g.chapter.name].get(o.test.name)) for o in g.outcomes]
        else:
            tests.append(chapter_entry(g))
    if result.error:
        tests.append({"name": "grader error", "score": 0, "max_score": 0, "status": "failed",
                      "output": "The grader itself failed; your instructor has been shown the "
                                "details. This is not a problem of your code.",
                      "visibility": "visible"})
    return {
        "score": result.points,
        "execution_time": round(result.seconds, 1),
        "output": summary(result),
        "output_format": "text",
        "test_output_format": "text",
        "visibility": "visible",
        "stdout_visibility": "hidden",
        "tests": tests,
        "extra_data": {
            "student": result.student,
            "max_score": result.max_points,
            "chapters": {g.chapter.name: {"status": g.status, "points": g.points,
                                          "max_points": g.max_points,
                                          "bonus_points": g.bonus_points,
                                          "bonus_max_points": g.bonus_max_points,
                                          "submitted": g.submitted,
                                          "diagnosed": diagnosed(notes.get(g.chapter.name, {}))}
                         for g in result.chapters},
            "notes": result.notes,
            "error": result.error,
        },
    }


def diagnosed(notes):
    """The catalogued mistakes the chapter's failed tests were diagnosed as (sorted names)."""
    return sorted({name for note in notes.values() for name in note.mistakes})


def write_results(path, data):
    """Atomically: a reader never sees half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(json.dumps(data, indent=2) + "\n")
    os.replace(tmp, path)


def failed_grade(student, error):
    g = Grade(student)
    g.error = error
    return g


def format_exception():
    return traceback.format_exc(limit=8)
