"""`verify`: the instructor's proof that the tests tell right from wrong.

For every chapter: each graded test passes on the reference and fails on the untouched skeleton
(chapters/ as shipped), and each mutant (tests/mutants/NN/EXERCISE.MISTAKE.cpp: the reference
with one classic mistake) is caught by at least one graded test.

It also proves the grader's verdict from observations (observations.py) agrees with the test
programs' own on the reference, the skeleton and every mutant, and that every graded test has
an observed check; and it records the mutants' signatures (chapters/NN/mistakes.json, checked
against the committed file, rewritten with --write-signatures) and diagnoses each mutant from
them: each must be named as itself, and as no other."""
import subprocess

from . import diagnosis, observations, runner, skeleton
from .common import (DEFAULT_BUILD, ROOT, WorkbookError, chapters, cmake_build, exe, say,
                     select_chapters, write_json)


def register(sub):
    p = sub.add_parser("verify", help="prove every graded test fails on the skeleton, passes on "
                       "the reference, and every mutant is caught")
    p.add_argument("chapters", nargs="*", help="chapters to verify (default: all)")
    p.add_argument("--json", metavar="FILE", help="write the per-chapter result as JSON")
    p.add_argument("--build-dir", default=str(DEFAULT_BUILD))
    p.add_argument("--no-build", action="store_true", help="use what is already built")
    p.add_argument("-j", "--jobs", type=int, default=None)
    p.add_argument("--repairs", action="store_true",
                   help="also measure the repair search (leave_one_out: each mutant as an unseen "
                   "student file) and the public tests against the error model's mutants of the "
                   "reference (mutation_score); about 30 min on 2 cores")
    p.add_argument("--repair-budget", type=float, default=60.0,
                   help="seconds of repair search per mutant (with --repairs)")
    p.add_argument("--write-signatures", action="store_true",
                   help="rewrite chapters/NN/mistakes.json from this run (after changing tests "
                   "or mutants) and chapters/skeleton.sha256 (after changing a skeleton)")
    p.set_defaults(func=run)


def mutant_files(chapter):
    return sorted((ROOT / "tests" / "mutants" / chapter.name).glob("*.cpp"))


def mutant_program(chapter, path):
    return f"mutant_{chapter.name}_{path.stem.replace('.', '__')}"


def mistake_of(path):
    """The mistake a mutant models: its first comment after '--', continued over the comment
    lines that follow it."""
    lines = path.read_text().splitlines()
    for i, line in enumerate(lines):
        if "MUTANT" in line:
            text = [line.split("--", 1)[-1].strip() if "--" in line else line.strip("/ ")]
            for more in lines[i + 1:]:
                if not more.startswith("//"):
                    break
                text.append(more.lstrip("/ ").strip())
            return " ".join(t for t in text if t)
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
    from_source = sorted((t.name, t.points, t.exercise, t.hidden) for t in runner.tests_from_source(chapter))
    if from_source != sorted((t.name, t.points, t.exercise, t.hidden) for t in tests):
        problems.append("the tests read from the sources (WB_TEST lines: what status and grade "
                        "count for a chapter they do not build) are not the ones the program lists: "
                        "keep every graded test a literal WB_TEST(Suite, Name, points, \"exercise\")")
    known = {e.name for e in chapter.exercises}
    for t in tests:
        if t.exercise not in known:
            problems.append(f"{t.name} grades '{t.exercise}', which is not an exercise in "
                            f"chapters/{chapter.name}/exercises.json")
    unobserved = []   # graded tests with no observed check: decided by their report alone
    on_reference = runner.run_all(reference, tests, jobs=jobs, observe=True)
    on_skeleton = runner.run_all(skeleton, tests, jobs=jobs, observe=True)
    trusted = {o.test.name: o.observations for o in on_reference}
    for o in on_reference:
        if not o.passed:
            problems.append(f"{o.test.name} does not pass on the reference ({o.status}): "
                            f"{o.message.splitlines()[0] if o.message else ''}")
        elif not trusted[o.test.name]:
            unobserved.append(o.test.name)
            problems.append(f"{o.test.name} observes no check, so the grader would decide it "
                            "from GoogleTest's report alone, which the student's code can "
                            "forge: write its checks with compare.h's helpers (near, bounded, "
                            "ordered, each_step, has_size, all_finite, throws)")
    for o in on_skeleton:
        if o.passed:
            problems.append(f"{o.test.name} passes on the untouched skeleton: it cannot fail")
        problems += disagreements("the skeleton", {o.test.name: not o.passed},
                                  {o.test.name: o.observations}, trusted)

    mutants, mistakes = [], []
    public_tests = [t for t in tests if not t.hidden]
    for path in mutant_files(chapter):
        program = exe(build_dir, mutant_program(chapter, path))
        finished, failed, message, observed = runner.run_together(program, observe=True)
        # The signature as check sees it: the public tests one process each (a mistake that
        # keeps state between calls fails different tests when they share a process).
        alone = {o.test.name: o for o in runner.run_all(program, public_tests, jobs=jobs,
                                                        observe=True)}
        for name, o in alone.items():
            failed[name] = failed.get(name, False) or not o.passed
        caught_by = sorted(n for n, f in failed.items() if f and n in graded)
        caught = bool(caught_by) or not finished
        mutants.append({"name": path.stem, "mistake": mistake_of(path), "caught": caught,
                        "caught_by": caught_by if finished else [message]})
        if not caught:
            problems.append(f"mutant {path.stem} is caught by no test ({mistake_of(path)})")
        problems += disagreements(f"mutant {path.stem}", failed, observed, trusted)
        problems += borrowed_expectations(path.stem, observed, trusted)
        mistakes.append(diagnosis.Mistake(
            path.stem, path.stem.split(".")[0], mistake_of(path),
            {t: o.observations or [] for t, o in alone.items() if o.status == "failed"}))
    problems += diagnose_mutants(chapter, tests, mutants, mistakes)
    return {
        "graded_tests": len(tests),
        "points": sum(t.points for t in tests),
        "passing_on_reference": sum(o.passed for o in on_reference),
        "failing_on_skeleton": sum(not o.passed for o in on_skeleton),
        "mutants": len(mutants),
        "mutants_caught": sum(m["caught"] for m in mutants),
        "mutants_diagnosed": sum(m["diagnosed_as"] == [m["name"]] for m in mutants),
        "mutant_details": mutants,
        "decided_by_report_only": unobserved,
        "problems": problems,
        "signatures": mistakes,
    }


def disagreements(who, failed, observed, trusted):
    """Where the grader's verdict from observations would differ from the test's own: a test
    that passes in its process but whose observed numbers fail the trusted run's checks."""
    out = []
    for name, f in failed.items():
        if f or name not in trusted:
            continue
        ok, why = observations.verdict(trusted[name], observed.get(name, []))
        if ok is False:
            out.append(f"{name} passes on {who} but the grader's verdict from observations "
                       f"fails it ({why}): its checks must not depend on the code under test "
                       "for their expected values or labels")
    return out


def borrowed_expectations(mutant, observed, trusted):
    """Checks whose expected value changed with the code under test (this mutant's differs
    from the reference's) although they are not written as relations (agree_rel,
    matrices_agree): the grader would judge them against the reference's value."""
    out = []
    for name, obs in observed.items():
        by_key = {t.key: t for t in trusted.get(name, [])}
        for o in obs:
            t = by_key.get(o.key)
            if t is None or t.relation or observations.same_expected(t, o):
                continue
            out.append(f"{name}: the expected value of '{t.label}' comes from the code under "
                       f"test (mutant {mutant} changes it): compare with an oracle, or write the "
                       "check with agree_rel / matrices_agree")
    return out


def diagnose_mutants(chapter, tests, mutants, mistakes):
    """Each mutant, as a student who made that mistake: fills m['diagnosed_as'] and returns the
    problems (not named as itself; named as another: a pair no public check tells apart)."""
    public = [t for t in tests if not t.hidden]
    tests_of = {}
    for t in public:
        tests_of.setdefault(t.exercise, set()).add(t.name)
    problems, pairs = [], set()
    for m, mistake in zip(mutants, mistakes):
        found = diagnosis.diagnose(mistake.exercise, set(mistake.tests), mistake.tests, mistakes,
                                   tests_of) if mistake.tests else []
        m["diagnosed_as"] = [f.name for f in found]
        if not mistake.tests:
            problems.append(f"mutant {m['name']} fails no public test: a student who makes this "
                            "mistake cannot be told which it is")
        elif m["name"] not in m["diagnosed_as"]:
            problems.append(f"mutant {m['name']} is not diagnosed as itself")
        for other in m["diagnosed_as"]:
            if other != m["name"]:
                pairs.add(tuple(sorted((m["name"], other))))
    for a, b in sorted(pairs):
        problems.append(f"mutants {a} and {b} give the same numbers on every public check: "
                        "add a check that tells them apart")
    return problems


def measure_repairs(chapter, args, r):
    """The error model's two measures of a chapter into its report (repair/evaluate.py)."""
    from .repair import evaluate
    rules = {e.name: e.repair_rules for e in chapter.exercises if e.repair_rules}
    say(f"  {chapter.name}: the repair search on each mutant as an unseen student file ...")
    r["leave_one_out"] = evaluate.leave_one_out(chapter, args.build_dir, mutant_files(chapter),
                                                args.repair_budget, rules)
    say(f"  {chapter.name}: the public tests against the error model's mutants of the reference ...")
    r["mutation_score"] = evaluate.mutation_score(chapter, args.build_dir, chapter.exercises, rules)


def check_signatures(chapter, mistakes, write):
    """Compares (or, with write, replaces) the committed chapters/NN/mistakes.json."""
    path = diagnosis.path(chapter.folder)
    fresh = diagnosis.dump(mistakes)
    if write:
        path.write_text(fresh)
        return []
    if not path.is_file():
        say(f"    note: chapters/{chapter.name}/{diagnosis.FILE} does not exist yet, so check "
            "cannot name this chapter's mistakes: run ./workbook verify --write-signatures")
        return []
    committed = diagnosis.load(chapter.folder)
    same = len(committed) == len(mistakes) and all(
        a.name == b.name and a.description == b.description and set(a.tests) == set(b.tests) and
        all(diagnosis.same_numbers(b.tests[t], a.tests[t]) for t in a.tests)
        for a, b in zip(committed, mistakes))
    return [] if same else [f"chapters/{chapter.name}/{diagnosis.FILE} is not what the tests "
                            "and mutants observe now: run ./workbook verify --write-signatures "
                            "and commit it"]


def check_fingerprints(write):
    """Compares (or, with write, replaces) chapters/skeleton.sha256 with the exercise files."""
    fresh = skeleton.fingerprints(chapters())
    if write:
        skeleton.FILE.write_text(fresh)
        return []
    if skeleton.FILE.is_file() and skeleton.FILE.read_text() == fresh:
        return []
    return ["chapters/skeleton.sha256 does not match the exercise files (status then builds "
            "chapters nobody started): run ./workbook verify --write-signatures and commit it"]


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
        r["problems"] += check_signatures(ch, r.pop("signatures"), args.write_signatures)
        if args.repairs:
            measure_repairs(ch, args, r)
        report[ch.name] = r
        n = r["graded_tests"]
        say(f"{ch.name:<20} {n:>5} {r['points']:>6} {r['passing_on_reference']:>4}/{n:<4} "
            f"{r['failing_on_skeleton']:>5}/{n:<4} {r['mutants_caught']:>9}/{r['mutants']:<5}")
        for m in r["mutant_details"]:
            by = ", ".join(m["caught_by"][:3]) + (" ..." if len(m["caught_by"]) > 3 else "")
            named = ", ".join(m["diagnosed_as"]) or "nothing"
            say(f"    mutant {m['name']:<45} {'caught by ' + by if m['caught'] else 'NOT CAUGHT'}"
                f"; diagnosed as {named}")
        for p in r["problems"]:
            say(f"    PROBLEM: {p}")
        ok = ok and not r["problems"] and n > 0
    for p in check_fingerprints(args.write_signatures):
        say(f"PROBLEM: {p}")
        ok = False
    if args.json:
        write_json(args.json, {"ok": ok, "chapters": report})
        say(f"wrote {args.json}")
    if not ok:
        raise WorkbookError("verify found problems (listed above)")
    say("verify: every graded test fails on the skeleton and passes on the reference; "
        "every mutant is caught")
    return 0
