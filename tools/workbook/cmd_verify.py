"""`verify`: the instructor's proof that the tests tell right from wrong.

For every chapter: each graded test passes on the reference and fails on the untouched skeleton
(chapters/ as shipped), and each mutant (tests/mutants/NN/EXERCISE.MISTAKE.cpp: the reference
with one classic mistake) is caught by at least one graded test."""
import subprocess

from . import runner
from .common import DEFAULT_BUILD, ROOT, WorkbookError, cmake_build, exe, say, select_chapters, write_json


def register(sub):
    p = sub.add_parser("verify", help="prove every graded test fails on the skeleton, passes on "
                       "the reference, and every mutant is caught")
    p.add_argument("chapters", nargs="*", help="chapters to verify (default: all)")
    p.add_argument("--json", metavar="FILE", help="write the per-chapter result as JSON")
    p.add_argument("--build-dir", default=str(DEFAULT_BUILD))
    p.add_argument("--no-build", action="store_true", help="use what is already built")
    p.add_argument("-j", "--jobs", type=int, default=None)
    p.set_defaults(func=run)


def mutant_files(chapter):
    return sorted((ROOT / "tests" / "mutants" / chapter.name).glob("*.cpp"))


def mutant_program(chapter, path):
    return f"mutant_{chapter.name}_{path.stem.replace('.', '__')}"


def mistake_of(path):
    for line in path.read_text().splitlines():
        if "MUTANT" in line:
            return line.split("--", 1)[-1].strip() if "--" in line else line.strip("/ ")
    return "(no '// MUTANT name -- mistake' comment)"


def verify_chapter(chapter, build_dir, jobs):
    problems = []
    reference = exe(build_dir, f"test_{chapter.name}_reference")
    skeleton = exe(build_dir, f"test_{chapter.name}_student")
    tests = runner.manifest(reference)
    graded = {t.name for t in tests}
    for name in runner.listed_tests(reference):
        if name not in graded:
            problems.append(f"{name} is not a graded test (use WB_TEST with points and exercise)")
    known = {e.name for e in chapter.exercises}
    for t in tests:
        if t.exercise not in known:
            problems.append(f"{t.name} grades '{t.exercise}', which is not an exercise in "
                            f"chapters/{chapter.name}/exercises.json")
    on_reference = runner.run_all(reference, tests, jobs=jobs)
    on_skeleton = runner.run_all(skeleton, tests, jobs=jobs)
    for o in on_reference:
        if not o.passed:
            problems.append(f"{o.test.name} does not pass on the reference ({o.status}): "
                            f"{o.message.splitlines()[0] if o.message else ''}")
    for o in on_skeleton:
        if o.passed:
            problems.append(f"{o.test.name} passes on the untouched skeleton: it cannot fail")

    mutants = []
    for path in mutant_files(chapter):
        program = exe(build_dir, mutant_program(chapter, path))
        finished, failed, message = runner.run_together(program)
        caught_by = sorted(n for n, f in failed.items() if f and n in graded)
        caught = bool(caught_by) or not finished
        mutants.append({"name": path.stem, "mistake": mistake_of(path), "caught": caught,
                        "caught_by": caught_by if finished else [message]})
        if not caught:
            problems.append(f"mutant {path.stem} is caught by no test ({mistake_of(path)})")
    return {
        "graded_tests": len(tests),
        "points": sum(t.points for t in tests),
        "passing_on_reference": sum(o.passed for o in on_reference),
        "failing_on_skeleton": sum(not o.passed for o in on_skeleton),
        "mutants": len(mutants),
        "mutants_caught": sum(m["caught"] for m in mutants),
        "mutant_details": mutants,
        "problems": problems,
    }


def skeleton_is_untouched():
    result = subprocess.run(["git", "-C", str(ROOT), "diff", "--quiet", "HEAD", "--", "chapters"],
                            capture_output=True)
    return result.returncode != 1


def run(args):
    chosen = select_chapters(args.chapters)
    if not args.no_build:   # only the programs verify runs: the two suites and the mutants
        cmake_build(args.build_dir, targets=[t for ch in chosen for t in
                                             [f"test_{ch.name}_reference", f"test_{ch.name}_student"]
                                             + [mutant_program(ch, m) for m in mutant_files(ch)]])
    if not skeleton_is_untouched():
        say("warning: chapters/ has local changes; verify treats it as the untouched skeleton")
    report, ok = {}, True
    say(f"{'chapter':<20} {'tests':>5} {'points':>6} {'ref pass':>9} {'skel fail':>10} {'mutants caught':>15}")
    for ch in chosen:
        r = verify_chapter(ch, args.build_dir, args.jobs)
        report[ch.name] = r
        n = r["graded_tests"]
        say(f"{ch.name:<20} {n:>5} {r['points']:>6} {r['passing_on_reference']:>4}/{n:<4} "
            f"{r['failing_on_skeleton']:>5}/{n:<4} {r['mutants_caught']:>9}/{r['mutants']:<5}")
        for m in r["mutant_details"]:
            by = ", ".join(m["caught_by"][:3]) + (" ..." if len(m["caught_by"]) > 3 else "")
            say(f"    mutant {m['name']:<45} {'caught by ' + by if m['caught'] else 'NOT CAUGHT'}")
        for p in r["problems"]:
            say(f"    PROBLEM: {p}")
        ok = ok and not r["problems"] and n > 0
    if args.json:
        write_json(args.json, {"ok": ok, "chapters": report})
        say(f"wrote {args.json}")
    if not ok:
        raise WorkbookError("verify found problems (listed above)")
    say("verify: every graded test fails on the skeleton and passes on the reference; "
        "every mutant is caught")
    return 0
