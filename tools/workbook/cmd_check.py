"""`check` and `status`: the student's own code, exercise by exercise."""
from pathlib import Path

from . import diagnosis, runner, skeleton
from .common import DEFAULT_BUILD, WorkbookError, cmake_build, say, select_chapters, write_json
from .points import ChapterPoints


def register(sub):
    p = sub.add_parser("check", help="run the tests on your code: per exercise pass/fail, "
                       "what went wrong, the next exercise to do")
    p.add_argument("chapters", nargs="*", help="chapter(s), e.g. 01 or 03_euler (default: all)")
    p.add_argument("--build-dir", default=str(DEFAULT_BUILD))
    p.add_argument("-j", "--jobs", type=int, default=None)
    p.add_argument("--json", metavar="FILE", help="also write the outcome of every test as JSON")
    p.add_argument("--explain", action="store_true",
                   help="for each failing exercise, search for a small change of your code that "
                   "makes its tests pass (up to a minute an exercise; ./workbook hint does one)")
    p.add_argument("--show", action="store_true", help="with --explain: show the changed line")
    p.set_defaults(func=run_check)
    p = sub.add_parser("status", help="a table of your progress: tests passing, points, the "
                       "next exercise")
    p.add_argument("--build-dir", default=str(DEFAULT_BUILD))
    p.add_argument("-j", "--jobs", type=int, default=None)
    p.set_defaults(func=run_status)


class ChapterResult(ChapterPoints):
    def __init__(self, chapter, outcomes=None, compile_error=None):
        self.chapter = chapter
        self.outcomes = outcomes or []
        self.compile_error = compile_error

    def of(self, exercise):
        return [o for o in self.outcomes if o.test.exercise == exercise]

    @property
    def tests(self):
        return [o.test for o in self.outcomes]

    @property
    def passing(self):
        return sum(o.passed for o in self.outcomes)

    def next_exercise(self):
        for e in self.chapter.exercises:
            if e.optional:
                continue
            results = self.of(e.name)
            if self.compile_error or not results or not all(o.passed for o in results):
                return e
        return None


def touch_changed_files(chosen, build_dir):
    """Gives an exercise file whose content changed since the last build the time of now: a
    file restored from an older copy (mv, cp -p, git stash) keeps its old modification time,
    and ninja, which compares times, would run the previous program. The content is what
    counts: build_dir/student-files.json keeps each file's hash."""
    import hashlib
    import json
    import os
    record = Path(build_dir) / "student-files.json"
    try:
        seen = json.loads(record.read_text())
    except (OSError, ValueError):
        seen = {}
    now = {}
    for ch in chosen:
        for e in ch.exercises:
            path = ch.folder / e.file
            try:
                digest = hashlib.sha256(path.read_bytes()).hexdigest()
            except OSError:
                continue
            now[str(path)] = digest
            if str(path) in seen and seen[str(path)] != digest:
                os.utime(path, None)
    if now:
        record.parent.mkdir(parents=True, exist_ok=True)
        record.write_text(json.dumps({**seen, **now}, indent=1, sort_keys=True) + "\n")


def build_chapters(chosen, build_dir):
    """Builds the student's test programs of `chosen` in one build (one configure, both cores
    busy); returns {chapter name: compile error} for those that do not build. Only when that
    build fails is each chapter built on its own, to tell whose error it is (the chapters that
    built are then up to date, and cost nothing)."""
    targets = [f"test_{ch.name}_student" for ch in chosen]
    touch_changed_files(chosen, build_dir)
    try:
        cmake_build(build_dir, targets=targets, keep_going=True)
        return {}
    except WorkbookError as e:
        if len(chosen) == 1:
            return {chosen[0].name: str(e)}
    errors = {}
    for ch in chosen:
        try:
            cmake_build(build_dir, targets=[f"test_{ch.name}_student"])
        except WorkbookError as e:
            errors[ch.name] = str(e)
    return errors


def evaluate(chapter, build_dir, jobs, errors=None):
    """Builds (unless build_chapters did, giving its `errors`) and runs the student's tests of
    one chapter (public tests only)."""
    target = f"test_{chapter.name}_student"
    build_dir = str(build_dir)
    if errors is None:
        errors = build_chapters([chapter], build_dir)
    if chapter.name in errors:
        return ChapterResult(chapter, compile_error=errors[chapter.name])
    program = Path(build_dir) / target
    tests = [t for t in runner.manifest(program) if not t.hidden]
    result = ChapterResult(chapter, runner.run_all(program, tests, jobs=jobs, observe=True))
    result.build_dir = build_dir
    return result


SIGNALS = {11: "segmentation fault", 6: "abort", 8: "floating-point exception", 7: "bus error",
           9: "killed: out of memory or time"}


def crash_sentence(ch, e, crashed, total):
    """One sentence for an exercise whose tests crashed, instead of the framework's banner."""
    import re
    codes = {int(m.group(1)) for o in crashed for m in [re.search(r"signal (\d+)", o.message)] if m}
    how = ", ".join(SIGNALS.get(c, f"signal {c}") for c in sorted(codes)) or "it stopped early"
    where = "every test" if len(crashed) == total else f"{len(crashed)} of its {total} tests"
    cause = " an index out of range is the usual cause;" if 11 in codes or 7 in codes else ""
    return (f"your code crashed ({how}) in {where} of {e.name}:{cause} "
            f"./workbook hint {ch.number} {e.name}")


TWO_ANSWERS = "the same input twice gave two different answers"


def sanitizer_reports(r, build_dir):
    """{test: the sanitizer's sentence} for the failing public tests that crashed, timed out,
    gave two answers to one input or failed one of Eigen's index checks, re-run in a sanitizer
    build (repair/sanitized.py), which names the line; {}
    when there are none or the build cannot be made. "State kept between calls" is only
    believed when that run is clean."""
    if r.compile_error or build_dir is None:
        return {}
    from .repair import sanitized
    suspects = [o.test for o in r.outcomes if o.status in ("crashed", "timeout") and
                not o.message.startswith(runner.PASSED_THEN_EXIT) or
                (o.status == "failed" and any(m in (o.message or "") for m in
                                              (TWO_ANSWERS, sanitized.EIGEN_CHECK)))]
    if not suspects:
        return {}
    try:
        return {k: v for k, v in sanitized.rerun(r.chapter, suspects, build_dir).items() if v}
    except WorkbookError as err:
        say(f"  (the sanitizer build failed, so no report of it: {str(err).splitlines()[0]})")
        return {}


def print_chapter(r, explain=None):
    """The chapter's exercises, and per failing exercise: the diagnosis once, the first failing
    test's message, the other failing tests' first lines. explain = (build_dir, show) also runs
    the repair search for each failing exercise."""
    ch = r.chapter
    notes = diagnosis.chapter_feedback(ch, r.outcomes) if not r.compile_error else {}
    reports = sanitizer_reports(r, explain[0] if explain else getattr(r, "build_dir", None))
    say(f"\nChapter {ch.number}: {ch.title}")
    if r.compile_error:
        say("  your code does not compile:")
        for line in r.compile_error.splitlines()[-30:]:
            say("    " + line)
        return
    for e in ch.exercises:
        results = r.of(e.name)
        passed = sum(o.passed for o in results)
        pts = sum(o.test.points for o in results if o.passed)
        max_pts = sum(o.test.points for o in results)
        if results and passed == len(results):
            mark = "pass"
        elif results and all(o.status == "not_implemented" for o in results):
            mark = "todo"
        else:
            mark = "FAIL"
        eq = f" (eq. {e.equation})" if e.equation else ""
        label = e.name + (" (optional, bonus)" if e.optional else "")
        say(f"  [{mark}] {label:<28} {passed}/{len(results)} tests  {pts}/{max_pts} points   "
            f"chapters/{ch.name}/{e.file}{eq}")
        if mark == "todo":
            continue
        failing = [o for o in results if not o.passed]
        crashed = [o for o in failing if o.status == "crashed" and
                   not o.message.startswith(runner.PASSED_THEN_EXIT)]
        if crashed:
            say("         " + crash_sentence(ch, e, crashed, len(results)))
        for report in dict.fromkeys(reports[o.test.name] for o in failing
                                    if reports.get(o.test.name)):   # each report once
            first_line, *more = report.splitlines()
            say("         " + first_line)
            for line in more:
                say("             " + line.strip())
        said = set()
        for line in (l for o in failing if o.test.name in notes for l in notes[o.test.name].lines
                     if notes[o.test.name].mistakes):
            if line not in said:   # the catalogued mistake once per exercise
                said.add(line)
                say("         " + line)
        first = True
        for o in failing:
            if o in crashed:
                continue
            text = runner.clean_message(o.message) if o.status in ("failed", "not_implemented") \
                else o.message
            if reports.get(o.test.name) and TWO_ANSWERS in text:   # not state: memory
                text = text.replace("state kept between calls", "see the sanitizer's report above")
            failures = text.split("\n\n")
            note = notes.get(o.test.name)
            lines = diagnosis.annotate("\n".join(failures[0].splitlines()[:6]), note).splitlines()
            lines = [l for l in lines if l not in said]
            if not first:
                say(f"         x {o.test.name}: {lines[0] if lines else ''}")
                continue
            first = False
            say(f"         x {o.test.name}")
            for line in lines:
                say("             " + line)
            if len(failures) > 1:
                say(f"             (and {len(failures) - 1} more failed check(s) in this test)")
        if explain and mark == "FAIL":
            from .repair import feedback
            feedback.explain(ch, e, [o.test.name for o in results], explain[0], explain[1],
                             indent="         ")


def write_report(path, results):
    write_json(path, {"chapters": [
        {"chapter": r.chapter.name, "compile_error": r.compile_error or "",
         "points": r.points, "max_points": r.max_points, "bonus_points": r.bonus_points,
         "tests": [{"name": o.test.name, "exercise": o.test.exercise, "status": o.status,
                    "points": o.test.points} for o in r.outcomes]} for r in results]})


def run_check(args):
    chosen = select_chapters(args.chapters)
    errors = build_chapters(chosen, args.build_dir)
    results = [evaluate(ch, args.build_dir, args.jobs, errors) for ch in chosen]
    for r in results:
        print_chapter(r, (args.build_dir, args.show) if getattr(args, "explain", False) else None)
    if getattr(args, "json", None):
        write_report(args.json, results)
    total = sum(r.points for r in results)
    max_total = sum(r.max_points for r in results)
    pending = [(r, r.next_exercise()) for r in results if r.next_exercise()]
    bonus = sum(r.bonus_points for r in results)
    say(f"\n{total - bonus}/{max_total} points" + (f", and {bonus} bonus points." if bonus else "."))
    if not pending:
        say("Everything passes. Well done!")
        return 0
    r, e = pending[0]
    say(f"Next: {e.name} in chapters/{r.chapter.name}/{e.file}"
        f"{' (eq. ' + e.equation + ')' if e.equation else ''}; "
        f"stuck? ./workbook hint {r.chapter.number}")
    return 1


def bar(fraction, width=20):
    filled = int(round(fraction * width))
    return "#" * filled + "." * (width - filled)


def not_started(chapter):
    """The row of an untouched chapter, without a build: each public test fails with "not
    implemented", as verify proves it does on the skeleton."""
    return ChapterResult(chapter, [
        runner.Outcome(t, "not_implemented", f"{t.exercise} {runner.NOT_IMPLEMENTED}")
        for t in runner.tests_from_source(chapter) if not t.hidden])


def run_status(args):
    chosen = select_chapters([])
    known = skeleton.recorded()
    started = [ch for ch in chosen if not skeleton.untouched(ch, known)]
    errors = build_chapters(started, args.build_dir) if started else {}
    results = [evaluate(ch, args.build_dir, args.jobs, errors) if ch in started else not_started(ch)
               for ch in chosen]
    say(f"\n{'chapter':<22} {'progress':<22} {'tests':>7} {'points':>8}  next exercise")
    for r in results:
        n = len(r.outcomes)
        if r.compile_error:
            say(f"{r.chapter.name:<22} {'(does not compile)':<22} {'-':>7} {'-':>8}  fix the build: "
                f"./workbook check {r.chapter.number}")
            continue
        frac = (r.points - r.bonus_points) / r.max_points if r.max_points else 0.0
        nxt = r.next_exercise()
        extra = f" +{r.bonus_points} bonus" if r.bonus_points else ""
        say(f"{r.chapter.name:<22} [{bar(frac)}] {r.passing:>3}/{n:<3} {r.points - r.bonus_points:>3}/{r.max_points:<4}"
            f"  {nxt.name if nxt else 'complete'}{extra}")
    total = sum(r.points - r.bonus_points for r in results)
    max_total = sum(r.max_points for r in results)
    bonus = sum(r.bonus_points for r in results)
    say(f"{'total':<22} [{bar(total / max_total if max_total else 0.0)}] {'':>7} "
        f"{total:>3}/{max_total:<4}" + (f"  +{bonus} bonus" if bonus else ""))
    if len(started) < len(chosen):
        say(f"(chapters whose files are the untouched skeleton are counted without a build: "
            f"{', '.join(ch.number for ch in chosen if ch not in started)})")
    pending = [(r, r.next_exercise()) for r in results if r.next_exercise()]
    if pending:
        r, e = pending[0]
        say(f"\nNext: {e.name} in chapters/{r.chapter.name}/{e.file}. Run ./workbook check "
            f"{r.chapter.number} for what to fix; stuck? ./workbook hint {r.chapter.number}")
    else:
        say("\nEvery chapter is complete. Well done!")
    return 0
