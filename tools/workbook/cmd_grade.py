"""`grade` and `grade-all`: the instructor's grader (Gradescope's results.json, a gradebook).

    ./workbook grade SUBMISSION --results results.json
    ./workbook grade-all SUBMISSIONS/ --gradebook grades.csv -j 2

How it works, and what it protects against, is in tools/workbook/grading/__init__.py."""
import csv
import os
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

from . import diagnosis
from .common import ROOT, WorkbookError, chapters, draw_gnuplot, gnuplot_quote, say, \
    select_chapters, stderr
from .grading import grade as grading, sandbox, submission
from .grading.slot import Slot, protect_tree


def add_common(p):
    p.add_argument("--chapters", nargs="+", metavar="NN",
                   help="grade only these chapters (default: every chapter)")
    p.add_argument("--timeout", type=float, default=grading.DEFAULT_TIMEOUT,
                   help=f"seconds per test (default {grading.DEFAULT_TIMEOUT:.0f})")
    p.add_argument("--memory", type=int, default=grading.DEFAULT_MEMORY, metavar="MIB",
                   help=f"address-space limit per test in MiB (default {grading.DEFAULT_MEMORY})")
    p.add_argument("--cache", metavar="DIR",
                   help="keep the grading build in DIR and reuse it next time (much faster; "
                        "default: a fresh temporary build, removed afterwards)")
    p.add_argument("--build-untouched", action="store_true",
                   help="also build chapters whose files are the untouched skeleton (they "
                        "score 0 either way: verify proves every test fails on the skeleton)")


def register(sub):
    p = sub.add_parser("grade", help="grade one submission into Gradescope's results.json")
    p.add_argument("submission", nargs="?",
                   help="a student's workbook folder, or a folder of exercise files")
    p.add_argument("--results", metavar="FILE", help="where to write results.json")
    add_common(p)
    p.add_argument("-j", "--jobs", type=int, default=None, help="parallel builds and tests")
    p.add_argument("--prepare-only", action="store_true",
                   help="only build the reference side into --cache (the Gradescope image "
                        "does this once in setup.sh)")
    p.add_argument("--protect-source", action="store_true",
                   help="as root: close the secret parts of the instructor tree to other "
                        "users even when bubblewrap hides it (without bubblewrap, as root, "
                        "grade always does)")
    p.set_defaults(func=run_grade)

    p = sub.add_parser("grade-all", help="grade every submission in a folder (one sub-folder "
                       "per student) into a CSV gradebook")
    p.add_argument("folder", help="one sub-folder per student (the folder name is the student)")
    p.add_argument("--gradebook", required=True, metavar="CSV", help="the CSV to write")
    p.add_argument("--results-dir", metavar="DIR",
                   help="where each student's results.json goes (default: beside the CSV, in "
                        "NAME-results/)")
    add_common(p)
    p.add_argument("--report", metavar="DIR",
                   help="also write the class-wide mistake report into DIR: per exercise how "
                   "many submissions showed each diagnosed mistake, how many failed "
                   "undiagnosed, and a bar chart of the most common mistakes")
    p.add_argument("-j", "--jobs", type=int, default=None,
                   help="submissions whose tests run at the same time (default: the number "
                        "of cores); builds take turns in one shared build")
    p.set_defaults(func=run_grade_all)


def chosen_chapters(args):
    found = select_chapters(args.chapters or [])
    if not found:
        raise WorkbookError("there is no chapter with an exercises.json under chapters/")
    return found


def configured_for(chosen, cache):
    """The chapters CMake must know: the chosen ones and every earlier one (their reference is
    linked into the later chapters' tests). A kept build (--cache) always knows every chapter:
    the set changes every compile command (include folders), so changing it would rebuild
    everything."""
    if cache:
        return chapters()
    last = max(ch.name for ch in chosen)
    return [ch for ch in chapters() if ch.name <= last]


def prepare(slot, to_build, configured, quiet=False):
    """Builds the reference side of `to_build`; returns {chapter: [TestCase]} from it."""
    with slot.locked():
        slot.prepare(to_build, configured, say=(lambda *a: None) if quiet else say)
    return {ch.name: slot.manifest(ch) for ch in to_build}


def secure(slot, force=False, also=()):
    """Before any student code runs: say how it is isolated and, where the instructor tree
    would be visible to it, close the tree's secret parts to other users (or refuse).

    With bubblewrap the tree is not mounted in the sandbox at all, so nothing is changed (unless
    --protect-source). As root without it, the sandbox is a throw-away uid, which is an "other"
    user: the secret parts (slot.PUBLIC_TOP says what is not secret) lose their permissions for
    others. The owner's and the group's stay as they were, so the instructor's own use of the
    tree is unchanged; the change is kept afterwards and said once (a second run changes
    nothing). The folders in `also` (grade-all's submissions and results: the other students'
    work) are closed to other users in the same way."""
    try:
        iso = sandbox.isolation()
    except RuntimeError as e:     # WB_GRADER_ISOLATION=bwrap where bubblewrap cannot run
        raise WorkbookError(str(e))
    say(f"isolation: {iso.describe()}")
    if not sandbox.ISOLATED:
        if force:
            raise WorkbookError("--protect-source needs root")
        if not iso.bwrap:
            say("warning: not running as root and without bubblewrap, so the student's code "
                "runs as you and can read what you can read (solutions/ included). Install "
                "bubblewrap, or grade untrusted code as root in a container (or on "
                "Gradescope, where run_autograder does this).")
        return
    if iso.bwrap and not force:
        return
    keep = [slot.path, tempfile.gettempdir()]
    try:
        changed = protect_tree(ROOT, keep, also)
    except OSError as e:
        raise WorkbookError(
            f"refusing to grade: the student's code would run as another user on this machine, "
            f"and {ROOT} could not be closed to other users ({e}). Run `chmod o-rwx "
            f"{ROOT}/solutions {ROOT}/tests/hidden {ROOT}/.git` (and your build folders) "
            "yourself, or install bubblewrap.")
    if changed:
        shown = ", ".join(str(p.relative_to(ROOT)) if ROOT in p.parents else str(p)
                          for p in changed[:8]) + \
            (f" and {len(changed) - 8} more" if len(changed) > 8 else "")
        say(f"protected the instructor tree: other users (the sandbox's) can no longer read "
            f"{shown}; its owner and group keep their access (undo: chmod o+rX on them)")


def results_json(result):
    """grade.results_json, with the isolation the student's code ran in (extra_data)."""
    data = grading.results_json(result)
    data["extra_data"]["isolation"] = isolation_data()
    return data


def isolation_data():
    try:
        return sandbox.isolation().extra_data()
    except Exception as e:   # WB_GRADER_ISOLATION=bwrap where it cannot run: said as the error
        return {"name": "unknown", "error": str(e)}


def summary(result):
    return grading.summary(result) + f"\n  isolation: {isolation_data()['name']}"


def run_grade(args):
    jobs = args.jobs or os.cpu_count() or 2
    chosen = chosen_chapters(args)
    options = grading.Options(timeout=args.timeout, memory_mb=args.memory, jobs=jobs,
                              build_untouched=args.build_untouched)
    if args.prepare_only:
        if not args.cache:
            raise WorkbookError("--prepare-only needs --cache DIR (where to keep the build)")
        slot = Slot(args.cache, jobs=jobs)
        manifests = prepare(slot, chosen, configured_for(chosen, True))
        with slot.locked():
            grading.prepare_trusted(slot, chosen, manifests, jobs)
        say(f"prepared {args.cache}: {sum(len(t) for t in manifests.values())} graded tests in "
            f"{len(manifests)} chapter(s)")
        return 0
    if not args.submission or not args.results:
        raise WorkbookError("usage: ./workbook grade SUBMISSION --results results.json")
    student = Path(args.submission).resolve().name
    start = time.monotonic()
    result = None
    slot = None
    try:
        if not Path(args.submission).is_dir():
            raise WorkbookError(f"{args.submission} is not a folder. Give the student's "
                                "workbook folder, or a folder holding their exercise files")
        if args.cache:
            slot = Slot(args.cache, jobs=jobs)
            to_build = chosen
        else:
            slot = Slot(None, jobs=jobs)
            sub = submission.collect(args.submission, chosen)
            to_build = [ch for ch in chosen
                        if args.build_untouched or grading.attempted(ch, sub.files)]
        secure(slot, args.protect_source)
        say(f"grading {args.submission} ...")
        manifests = prepare(slot, to_build, configured_for(chosen, args.cache)) if to_build else {}
        result = grading.grade(args.submission, slot, chosen, manifests, options,
                               student=student, say=say)
    except Exception as e:  # results.json is written whatever happens
        message = str(e) if isinstance(e, WorkbookError) else grading.format_exception()
        result = grading.failed_grade(student, message)
        result.seconds = time.monotonic() - start
    finally:
        if slot is not None and not args.cache:
            slot.remove()
    grading.write_results(args.results, results_json(result))
    say("")
    say(summary(result))
    text = grading.details(result)
    if text:
        say(text)
    say(f"\nwrote {args.results} ({result.points}/{result.max_points} points, "
        f"{result.seconds:.0f} s)")
    if result.error:
        stderr("workbook grade: grading did not happen (see GRADER ERROR above); results.json "
               "records that, with 0 points. Fix the cause and grade again.")
        return 2
    return 0


# ---------------------------------------------------------------- grade-all

class Progress:
    """A one-line progress bar on a terminal; one line per finished submission otherwise."""

    def __init__(self, total):
        self.total, self.done, self.start = total, 0, time.monotonic()
        self.tty = sys.stderr.isatty()
        self.lock = threading.Lock()
        self.draw()

    def draw(self, last=""):
        elapsed = time.monotonic() - self.start
        eta = (elapsed / self.done * (self.total - self.done)) if self.done else 0
        width = 30
        filled = int(width * self.done / self.total) if self.total else width
        bar = "#" * filled + "." * (width - filled)
        line = (f"[{bar}] {self.done}/{self.total} graded  {elapsed:5.0f} s"
                + (f"  ~{eta:.0f} s left" if self.done and self.done < self.total else ""))
        if self.tty:
            sys.stderr.write("\r" + line + (f"  {last}"[:40] if last else "") + "\033[K")
            sys.stderr.flush()
        elif last:
            print(f"{line}  {last}", file=sys.stderr, flush=True)

    def finished(self, text):
        with self.lock:
            self.done += 1
            self.draw(text)
            if self.tty and self.done == self.total:
                sys.stderr.write("\n")


def run_grade_all(args):
    folder = Path(args.folder)
    if not folder.is_dir():
        raise WorkbookError(f"{folder} is not a folder (expected one sub-folder per student)")
    gradebook = Path(args.gradebook)
    results_dir = Path(args.results_dir or gradebook.with_name(gradebook.stem + "-results"))
    ours = {Path(x).resolve() for x in (args.cache, results_dir) if x}
    students = sorted(p for p in folder.iterdir() if p.is_dir() and not p.name.startswith(".")
                      and p.resolve() not in ours)
    if not students:
        raise WorkbookError(f"{folder} has no sub-folders: put each student's submission in a "
                            "folder of its own, named after the student")
    chosen = chosen_chapters(args)
    cores = os.cpu_count() or 2
    workers = max(1, args.jobs or cores)
    options = grading.Options(timeout=args.timeout, memory_mb=args.memory,
                              jobs=max(1, cores // workers), build_untouched=args.build_untouched)
    results_dir.mkdir(parents=True, exist_ok=True)
    slot = Slot(args.cache, jobs=cores)
    try:
        secure(slot, also=[folder, results_dir])
        say(f"preparing the grading build for {len(chosen)} chapter(s) ...")
        manifests = prepare(slot, chosen, configured_for(chosen, args.cache))
        say(f"grading {len(students)} submissions, {workers} at a time ...")
        progress = Progress(len(students))
        results = {}

        def one(path):
            start = time.monotonic()
            try:
                r = grading.grade(path, slot, chosen, manifests, options, student=path.name,
                                  say=lambda *a: None)
            except Exception:
                r = grading.failed_grade(path.name, grading.format_exception())
                r.seconds = time.monotonic() - start
            grading.write_results(results_dir / f"{path.name}.json", results_json(r))
            return r

        with ThreadPoolExecutor(max_workers=workers) as pool:
            futures = {pool.submit(one, s): s for s in students}
            for f in as_completed(futures):
                r = f.result()
                results[r.student] = r
                progress.finished(f"{r.student}: {r.points}/{r.max_points}"
                                  + (" (grader error)" if r.error else ""))
    finally:
        slot.remove()
    write_gradebook(gradebook, chosen, [results[s.name] for s in students], manifests)
    if args.report:
        write_mistake_report(Path(args.report), [results[s.name] for s in students])
    errors = [r for r in results.values() if r.error]
    say(f"wrote {gradebook} ({len(results)} students) and their results.json files in "
        f"{results_dir}/")
    for r in errors:
        stderr(f"grader error for {r.student}: {r.error.strip().splitlines()[-1]}")
    return 2 if errors else 0


def write_gradebook(path, chosen, results, manifests):
    maxima, bonus = {}, {}
    for r in results:
        for g in r.chapters:
            maxima[g.chapter.name] = max(maxima.get(g.chapter.name, 0), g.max_points)
            bonus[g.chapter.name] = max(bonus.get(g.chapter.name, 0), g.bonus_max_points)

    def of(points, extra):  # "of 30" or "of 30, +5 bonus"
        return f"of {points}" + (f", +{extra} bonus" if extra else "")

    header = ["student"] + [f"{ch.name} ({of(maxima.get(ch.name, 0), bonus.get(ch.name, 0))})"
                            for ch in chosen] + \
             [f"total ({of(sum(maxima.values()), sum(bonus.values()))})", "notes"]
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in results:
            by = {g.chapter.name: g for g in r.chapters}
            notes = [f"{n}: {by[n].status.replace('_', ' ')}" for n in by
                     if by[n].status in ("compile_error", "rejected")]
            if r.error:
                notes.append("grader error (see its results.json)")
            w.writerow([r.student] + [by[ch.name].points if ch.name in by else 0 for ch in chosen]
                       + [r.points, "; ".join(notes)])


def mistake_counts(results):
    """({(chapter, exercise, mistake): submissions}, {(chapter, exercise): submissions that
    fail it undiagnosed}, {mistake: description}) over the graded chapters of `results`."""
    seen, undiagnosed, described = {}, {}, {}
    for r in results:
        for g in r.chapters:
            if g.status != "graded":
                continue
            catalogue = {m.name: m.description for m in diagnosis.load(g.chapter.folder)}
            notes = diagnosis.chapter_feedback(g.chapter, g.outcomes)
            for e in g.chapter.exercises:
                failed = [o for o in g.outcomes if o.test.exercise == e.name and
                          o.status == "failed" and not o.test.hidden]
                names = {n for o in failed for n in notes.get(o.test.name, diagnosis.Note([])).mistakes}
                for n in names:
                    key = (g.chapter.name, e.name, n)
                    seen[key] = seen.get(key, 0) + 1
                    described[n] = catalogue.get(n, "")
                if failed and not names:
                    key = (g.chapter.name, e.name)
                    undiagnosed[key] = undiagnosed.get(key, 0) + 1
    return seen, undiagnosed, described


def write_mistake_report(folder, results):
    """mistakes.csv, undiagnosed.csv, mistakes.md and mistakes.png/.svg in `folder`."""
    folder.mkdir(parents=True, exist_ok=True)
    seen, undiagnosed, described = mistake_counts(results)
    ranked = sorted(seen.items(), key=lambda kv: (-kv[1], kv[0]))
    with open(folder / "mistakes.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["chapter", "exercise", "mistake", "submissions", "description"])
        for (ch, ex, name), n in ranked:
            w.writerow([ch, ex, name.split(".", 1)[-1], n, described.get(name, "")])
    with open(folder / "undiagnosed.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["chapter", "exercise", "submissions failing it with no diagnosed mistake"])
        for (ch, ex), n in sorted(undiagnosed.items()):
            w.writerow([ch, ex, n])
    lines = [f"# Mistakes of the class ({len(results)} submissions)", "",
             "| chapter | exercise | mistake | submissions |", "|---|---|---|---|"]
    lines += [f"| {ch} | {ex} | {name.split('.', 1)[-1]}: {described.get(name, '')} | {n} |"
              for (ch, ex, name), n in ranked]
    lines += ["", "Failed with no catalogued mistake:", ""]
    lines += [f"- {ch} {ex}: {n}" for (ch, ex), n in sorted(undiagnosed.items())] or ["- none"]
    (folder / "mistakes.md").write_text("\n".join(lines) + "\n")
    top = ranked[:15][::-1]   # the most common at the top of the chart
    data = folder / "mistakes.tsv"
    data.write_text("".join(f"{ex}: {name.split('.', 1)[-1]}\t{n}\n" for (ch, ex, name), n in top)
                    or "none\t0\n")
    draw_gnuplot(Path(grading.__file__).parent / "mistakes.gp", folder / "mistakes.png",
                 folder / "mistakes.svg",
                 {"datafile": gnuplot_quote(data), "n": str(max(1, len(top))),
                  "students": str(len(results))}, size="1200,640")
    say(f"wrote the class-wide mistake report to {folder}/ (mistakes.md, .csv, .png, .svg)")
