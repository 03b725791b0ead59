"""How good the repair search and the tests are, measured with the error model itself
(`verify --repairs`):

- leave_one_out: each catalogued mutant is treated as a student's file the search has never
  seen (the search reads no catalogue): a hit when its best repair makes every public test of
  the exercise pass by an edit on a line the mutant changed (diffed against the reference), or
  names such a line as the one that computes what the edit changes. A mutant that passes every
  public test has nothing to repair: it is listed (pass_public), not counted.
- mutation_score: every edit the rules make to the reference is a generated mutant, compiled
  as a student's file is (Eigen's checks on); killed when a public test fails on it. A
  survivor is equivalent when nothing tells it from the reference: it observes the reference's
  numbers (to rounding) on every check of the public tests, and gives the reference's results
  on 200 random inputs of the exercise's valid input classes
  (random differential testing: tests/equivalence/, one program per chapter, with the same
  seed for both). The score is killed / (generated - equivalent); the other survivors, the
  tests' gaps, are listed with whether a hidden test kills them and, when the random inputs
  tell them apart, the first input that does."""
import difflib
import os
import re
import statistics
import subprocess
import time
from pathlib import Path

from .. import runner
from ..common import ROOT, say
from . import batch, edits, search, source


def normalised(line):
    return re.sub(r"\s+", "", re.sub(r"//.*", "", line))


def mutated_lines(mutant_text, reference_text):
    """The lines of the mutant (1-based) that are not lines of the reference."""
    a = [normalised(l) for l in reference_text.splitlines()]
    b = [normalised(l) for l in mutant_text.splitlines()]
    out = set()
    for tag, i1, i2, j1, j2 in difflib.SequenceMatcher(None, a, b, autojunk=False).get_opcodes():
        if tag != "equal":
            out.update(j for j in range(j1 + 1, j2 + 1) if b[j - 1])
    return out


def public_tests(build_dir, chapter, exercise):
    program = Path(build_dir) / f"test_{chapter.name}_reference"
    return [t.name for t in runner.manifest(program) if t.exercise == exercise and not t.hidden]


def leave_one_out(chapter, build_dir, mutants, budget=60.0, extra_rules=None):
    """{exercise: {"mutants", "hits", "rate", "median_s", "worst_s", "details"}}."""
    out = {}
    for path in mutants:
        exercise = path.stem.split(".")[0]
        ref = ROOT / "solutions" / chapter.name / f"{exercise}.cpp"
        target = search.Target(path, exercise, public_tests(build_dir, chapter, exercise),
                               Path(build_dir), f"test_{chapter.name}_reference",
                               Path(build_dir) / "repair" / "loo" / path.stem,
                               (extra_rules or {}).get(exercise, []))
        result = search.search(target, budget=budget, quiet=True)
        changed = mutated_lines(path.read_text(), ref.read_text())
        best = result.repairs[0] if result.repairs else None
        hit = best is not None and bool(set(best.lines).union(*best.computed.values()) & changed)
        row = out.setdefault(exercise, {"mutants": 0, "hits": 0, "seconds": [], "details": [],
                                        "pass_public": []})
        if result.passes_already:
            row["pass_public"].append(path.stem)   # nothing to repair: a gap of the public tests
            say(f"    {path.stem:<58} passes every public test (a gap, not a search)")
            continue
        row["mutants"] += 1
        row["hits"] += hit
        row["seconds"].append(round(result.seconds, 1))
        row["details"].append({
            "mutant": path.stem, "hit": hit, "seconds": round(result.seconds, 1),
            "changed_lines": sorted(changed),
            "repair": describe(result.src, best) if best else None,
            "note": result.note})
        say(f"    {path.stem:<58} {'hit ' if hit else 'miss'} {result.seconds:5.1f} s  "
            f"{describe(result.src, best) if best else 'no repair found'}")
    for row in out.values():
        row["rate"] = row["hits"] / row["mutants"] if row["mutants"] else None
        row["median_s"] = statistics.median(row["seconds"]) if row["seconds"] else None
        row["worst_s"] = max(row["seconds"]) if row["seconds"] else None
        del row["seconds"]
    return out


def describe(src, repair):
    return "; ".join(f"line {src.line_of(e.start)} {e.rule}: {src.text[e.start:e.end]!r} -> "
                     f"{e.text!r}" for e in repair.edits)


def same_observations(exe_path, variant, tests):
    """Does copy `variant` observe exactly what copy 0 (the reference) observes on every check
    of these tests? Then no input the tests use tells the two apart: equivalent, by
    differential testing on the tests' own inputs (which cover the exercise's input classes)."""
    for t in tests:
        runs = []
        for k in (0, variant):
            env = dict(os.environ, WB_REPAIR_VARIANT=str(k))
            o = runner.run_one(exe_path, t, observe=True, env=env)
            runs.append({x.key: x.got for x in o.observations or []})
        if runs[0].keys() != runs[1].keys():
            return False
        if any(not close(got, runs[1][key]) for key, got in runs[0].items()):
            return False
    return True


def close(u, v):
    """Two lists of numbers alike to rounding: 1e-10 of their scale (the copies compile alike,
    so an equivalent edit differs by a reassociation at most; the tests' own tolerances are
    1e-12 relative and looser)."""
    if len(u) != len(v):
        return False
    scale = max([abs(t) for t in list(u) + list(v) if t == t and abs(t) != float("inf")] + [1e-300])
    return all(p == q or (p != p and q != q) or abs(p - q) <= 1e-10 * scale for p, q in zip(u, v))


RANDOM_CALLS = 200


def random_results(exe_path, variant, exercise):
    """[(numbers, input text)] of the chapter's equivalence program for copy `variant` of the
    exercise, or None when the program has no random inputs for it."""
    env = dict(os.environ, WB_REPAIR_VARIANT=str(variant))
    try:
        r = subprocess.run([str(exe_path), "--exercise", exercise, "--count", str(RANDOM_CALLS)],
                           capture_output=True, text=True, timeout=60, env=env,
                           preexec_fn=runner.limits(2048))
    except subprocess.TimeoutExpired:
        return [("timeout", "")]
    if r.returncode == 2 and "no random inputs" in r.stderr:
        return None
    out = []
    for line in r.stdout.splitlines():
        numbers, _, given = line.partition(" | in ")
        out.append((numbers, given))
    if r.returncode != 0:
        out.append((f"exit {r.returncode}", ""))
    return out


def agree(a, b):
    """Two lines of numbers (equivalence.h's `out ...`) alike to rounding (close)."""
    x, y = a.split()[1:], b.split()[1:]
    try:
        return close([float(t) for t in x], [float(t) for t in y])
    except ValueError:
        return x == y


def random_difference(reference, variant):
    """The first input on which the two runs' results differ ('' when all agree)."""
    if len(reference) != len(variant):
        return "a different number of calls"
    for (a, given), (b, _) in zip(reference, variant):
        if not agree(a, b):
            return given or a
    return ""


def mutation_score(chapter, build_dir, exercises, extra_rules=None):
    """{exercise: {"generated", "killed", "score", "survivors": [...]}} for the reference."""
    out = {}
    for e in exercises:
        path = ROOT / "solutions" / chapter.name / e.file
        program = f"test_{chapter.name}_reference"
        own = [t for t in runner.manifest(Path(build_dir) / program) if t.exercise == e.name]
        runner_tests = [t for t in own if not t.hidden]
        tests = [t.name for t in runner_tests]
        hidden = [t.name for t in own if t.hidden]
        builder = batch.Builder(build_dir, path, program, Path(build_dir) / "repair" / "mut" / e.name,
                                chapter.folder / e.file)   # compiled as a student's file is
        equivalence = f"equivalence_{chapter.name}" if (
            ROOT / "tests" / "equivalence" / f"{chapter.name}.cpp").is_file() else None
        src = source.Source(path, source.compile_flags(builder.compile_cmd["command"]))
        generated = edits.generate(src, edits.rules((extra_rules or {}).get(e.name, [])))
        start = time.monotonic()
        killed, survivors, broken = 0, [], 0
        chunk_list = list(search.chunks([(g,) for g in generated], search.CHUNK))
        for chunk, built in search.prebuilt(builder, src, chunk_list, float("inf")):
            if built is None:
                broken += len(chunk)
                continue
            exe_path, alive = built
            broken += len(chunk) - len(alive)
            for k in sorted(alive):
                passed, failed = batch.run_tests(exe_path, k, tests, 20, fail_fast=True)
                if failed:
                    killed += 1
                    continue
                _, hfailed = batch.run_tests(exe_path, k, hidden, 20) if hidden else (set(), set())
                g = chunk[k - 1][0]
                alike = same_observations(exe_path, k, runner_tests)
                differs = random_check(builder, exe_path, k, e.name, equivalence) if alike else ""
                survivors.append({"line": src.line_of(g.start), "rule": g.rule,
                                  "edit": f"{src.text[g.start:g.end]!r} -> {g.text!r}",
                                  "killed_by_hidden": bool(hfailed),
                                  "equivalent": alike and differs == "",
                                  "random_inputs_differ_at": differs or None})
        compiled = len(generated) - broken
        equivalent = sum(s["equivalent"] for s in survivors)
        live = compiled - equivalent
        out[e.name] = {"generated": compiled, "killed": killed, "equivalent": equivalent,
                       "score": killed / live if live else 1.0,
                       "survivors": survivors, "seconds": round(time.monotonic() - start, 1)}
        gaps = [s for s in survivors if not s["equivalent"]]
        say(f"    {e.name:<28} {killed}/{live} non-equivalent generated mutants killed by the "
            f"public tests ({out[e.name]['score']:.0%}); {equivalent} equivalent; "
            f"{len(gaps)} survive ({sum(s['killed_by_hidden'] for s in gaps)} killed by a hidden test)")
        for g in gaps:
            why = f" (random inputs tell it apart: {g['random_inputs_differ_at'][:150]})" \
                if g["random_inputs_differ_at"] else ""
            say(f"        survives: line {g['line']} {g['rule']}: {g['edit']}{why}")
    return out


LINKED = {}   # (chunk object, its mtime) -> (its equivalence program, copy 0's results)


def random_check(builder, exe_path, variant, exercise, program):
    """'' when copy `variant` of the chunk gives copy 0's results on the equivalence
    program's random inputs (or there is no such program), else the first input that differs.
    The chunk is linked into the program once (LINKED: by the chunk's object)."""
    if program is None:
        return ""
    obj = Path(exe_path).with_suffix(".o")
    key = (str(obj), obj.stat().st_mtime)
    if key not in LINKED:
        exe = Path(exe_path).with_suffix(".equivalence")
        ok, err = builder.link(obj, exe, program)
        if not ok:
            raise RuntimeError(f"cannot link {obj} into {program}: {err[-2000:]}")
        LINKED[key] = (exe, random_results(exe, 0, exercise))
    exe, reference = LINKED[key]
    if reference is None:
        return ""
    return random_difference(reference, random_results(exe, variant, exercise))
