"""Diagnosis: which mistake a failed test's numbers point at, and what they show.

1. Known mistakes. Every mutant (tests/mutants/NN/EXERCISE.MISTAKE.cpp) is a model of one
   mistake; `verify` records, for each public test a mutant fails, everything that test's checks
   observed (the mutant's signature) into chapters/NN/mistakes.json, which ships in the handout
   (numbers on the tests' fixed inputs, never code). A student's exercise is diagnosed as a
   mistake when the student fails exactly the tests of that exercise the mistake fails, and on
   each of them every check observed the mistake's numbers, to the check's own tolerance.
2. Unknown mistakes. Otherwise the failed check's numbers are described as they are: an exact
   factor to the expected value, which entries differ, where the first non-finite value is.
   The check's fixed hint is kept unless the numbers contradict it: the catalogued mistakes
   that fail that check (what the hint is about) do not match and another mistake does.
"""
import json
import math
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

from .observations import Observation, failing_entries, matches

FILE = "mistakes.json"


@dataclass
class Mistake:
    name: str              # "forward_euler_step.moves_q_with_new_velocity"
    exercise: str
    description: str
    tests: dict = field(default_factory=dict)   # {test: [Observation]} of the tests it fails

    # A signature keeps the numbers of the checks the mistake fails, and of the checks it passes
    # only that they passed: never what a check expected (the reference's answer), nor a
    # passing value, which would be the same answer.
    def to_json(self):
        def signature(o):
            if o.passed:
                return {"check": o.check, "n": o.n, "passed": True}
            return {"check": o.check, "n": o.n, "rows": o.rows, "got": o.got}
        return {"name": self.name, "exercise": self.exercise, "description": self.description,
                "tests": {t: [signature(o) for o in obs] for t, obs in sorted(self.tests.items())}}

    @classmethod
    def from_json(cls, d):
        def signature(test, o):
            passed = bool(o.get("passed", False))
            return Observation(test, o["check"], int(o["n"]), "", [], int(o.get("rows", 0)),
                               [] if passed else [float(x) for x in o["got"]],
                               int(o.get("rows", 0)), 0.0, 0.0, "", passed)
        return cls(d["name"], d["exercise"], d["description"],
                   {t: [signature(t, o) for o in obs] for t, obs in d["tests"].items()})


def path(chapter_folder):
    return Path(chapter_folder) / FILE


def load(chapter_folder):
    """The catalogued mistakes of a chapter ([] when it has no signature file)."""
    try:
        data = json.loads(path(chapter_folder).read_text())
    except (OSError, ValueError):
        return []
    return [Mistake.from_json(d) for d in data.get("mistakes", [])]


def dump(mistakes):
    return json.dumps({"about": "Signatures of the catalogued mistakes: what each public test's "
                       "checks observed on a model of the mistake. Written by "
                       "`./workbook verify`; numbers only.",
                       "mistakes": [m.to_json() for m in mistakes]}, indent=1) + "\n"


# ---------------------------------------------------------------- known mistakes

def same_numbers(observed, signature):
    """A test's checks behaved as in the signature: the same checks, passing where it passed,
    and failing with its numbers (to each check's tolerance) where it failed."""
    if [o.key for o in observed] != [s.key for s in signature]:
        return False
    return all(o.passed if s.passed else (not o.passed and matches(o, o, s))
               for o, s in zip(observed, signature))


def own_tests(mistake, tests_of):
    """The tests a mistake is judged on: those of its own exercise it fails (all it fails when
    it fails none of its own exercise's)."""
    own = {t for t in mistake.tests if t in tests_of.get(mistake.exercise, set())}
    return own or set(mistake.tests)


def diagnose(exercise, failed, observed, mistakes, tests_of):
    """Names of the catalogued mistakes of `exercise` that the student's numbers match.
    failed: the set of tests the student fails; observed: {test: [Observation]};
    tests_of: {exercise: set of test names} (the tests that were run)."""
    found = []
    for m in mistakes:
        if m.exercise != exercise:
            continue
        judged = own_tests(m, tests_of)
        universe = tests_of.get(exercise, set())
        if not judged <= universe:
            universe = set().union(*tests_of.values())
        if failed & universe != judged:
            continue
        if all(same_numbers(observed.get(t, []), m.tests[t]) for t in judged):
            found.append(m)
    return found


# ---------------------------------------------------------------- unknown mistakes

SPECIAL = {Fraction(-1): "-1 (the sign is flipped)", Fraction(2): "2", Fraction(1, 2): "1/2",
           Fraction(-2): "-2", Fraction(-1, 2): "-1/2", Fraction(4): "4", Fraction(1, 4): "1/4",
           Fraction(0): "0"}


def _fmt(x):
    return f"{x:.6g}"


def constant_factor(expected, got):
    """got = r * expected for one r on every entry where expected is not ~0 (and got ~0
    where it is), or None."""
    scale = max([abs(e) for e in expected] + [1e-300])
    pairs = [(e, g) for e, g in zip(expected, got) if abs(e) > 1e-9 * scale]
    if not pairs or any(abs(g) > 1e-9 * scale for e, g in zip(expected, got)
                        if abs(e) <= 1e-9 * scale):
        return None
    r = pairs[0][1] / pairs[0][0]
    if all(abs(g - r * e) <= 1e-7 * max(abs(g), abs(r * e), 1e-300) for e, g in pairs):
        return r
    return None


def describe_factor(r):
    for value, text in SPECIAL.items():
        if abs(r - float(value)) <= 1e-7 * max(1.0, abs(r)):
            return text
    return _fmt(r)


def differing(o):
    """Indices of the entries that fail the check's tolerance (its own predicate's rule)."""
    return failing_entries(o)


def where(o, bad):
    """Words for the failing entries of a vector or matrix."""
    n = len(o.expected)
    rows = o.expected_rows or 1
    cols = n // rows if rows else 1
    if cols == 1 and n % 3 == 0 and n >= 6:
        comps = {i % 3 for i in bad}
        vertices = sorted({i // 3 for i in bad})
        words = []
        if len(comps) < 3:
            words.append("only the " + "/".join("xyz"[c] for c in sorted(comps)) +
                         " components differ")
        if len(vertices) < n // 3:
            words.append("only the entries of vertex " + ", ".join(map(str, vertices[:6])) +
                         (" ..." if len(vertices) > 6 else "") + " differ")
        return "; ".join(words) or f"{len(bad)} of {n} entries differ"
    if cols > 1:
        diag = {i for i in bad if i % rows == i // rows}
        if diag and len(diag) == len(bad):
            return "only diagonal entries differ"
        if not diag and bad:
            return "only off-diagonal entries differ"
    return f"{len(bad)} of {n} entries differ" if n > 1 else ""


def float_precision(o):
    """A sentence when every entry agrees with the expected one to about 6-9 digits and no
    better: the arithmetic of a float (or a value rounded through one), not a wrong formula."""
    if o.predicate not in ("abs", "rel", "matrix") or not o.expected or o.tol >= 1e-6:
        return None
    scale = max(abs(e) for e in o.expected) or 1.0
    rel = [abs(g - e) / max(abs(e), 1e-12 * scale) for e, g in zip(o.expected, o.got)
           if abs(e) > 1e-9 * scale]
    if not rel or max(rel) > 1e-5 or max(rel) < 1e-10:
        return None
    return (f"float precision? every entry agrees to about {-math.log10(max(rel)):.0f} digits "
            f"and no better (the largest difference is {max(rel):.1e} relative): a float, or a "
            "value passed through one, where a double is due")


def facts(o):
    """What a failed observation's numbers show, as short sentences."""
    out = []
    if o.rows != o.expected_rows or len(o.got) != len(o.expected):
        return [f"the result has {len(o.got)} entries where {len(o.expected)} are expected"]
    bad_values = [i for i, g in enumerate(o.got) if not math.isfinite(g)]
    if bad_values:
        i = bad_values[0]
        return [f"the first non-finite value is entry {i} of {len(o.got)}" +
                (" (in a series: step " + str(i) + ")" if o.expected_rows == len(o.got) else "")]
    precision = float_precision(o)
    if precision:
        return [precision]
    r = constant_factor(o.expected, o.got)
    if r is not None:
        out.append(f"got = {describe_factor(r)} x expected" +
                   (" on every entry" if len(o.got) > 1 else ""))
    elif len(o.got) > 1:
        diffs = [g - e for g, e in zip(o.got, o.expected)]
        if max(diffs) - min(diffs) <= 1e-9 * max(1.0, max(abs(d) for d in diffs)):
            out.append(f"every entry is off by the same {_fmt(diffs[0])}")
    bad = differing(o)
    if len(o.got) > 1 and bad:
        text = where(o, bad)
        if text:
            out.append(text)
    rows = o.expected_rows or 1
    if rows > 1 and len(o.got) == rows * rows and not bad == []:
        transposed = [o.got[(i % rows) * rows + i // rows] for i in range(len(o.got))]
        if all(abs(t - e) <= 1e-9 * max(1.0, abs(e)) for t, e in zip(transposed, o.expected)):
            out.append("got is the transpose of the expected matrix")
    if o.check.startswith("order of convergence"):
        out.append("measured order(s) " + ", ".join(_fmt(g) for g in o.got) +
                   f" where {_fmt(o.expected[0])} is due")
    return out


# ---------------------------------------------------------------- what a student reads

@dataclass
class Note:
    lines: list                  # what to print under the failure
    drop_hint: str = None        # the fixed hint to leave out (it contradicts the numbers)
    mistakes: list = field(default_factory=list)   # names of the diagnosed mistakes


def feedback(exercise, failed, observed, mistakes, tests_of):
    """{test: Note} for the failed tests of one exercise."""
    found = diagnose(exercise, failed, observed, mistakes, tests_of)
    out = {}
    for test in sorted(failed & tests_of.get(exercise, set())):
        obs = observed.get(test, [])
        first = next((o for o in obs if not o.passed), None)
        if found:
            out[test] = Note([f'looks like "{m.name.split(".", 1)[-1]}": {m.description}'
                              for m in found[:2]], contradicted_hint(first, test, found, mistakes,
                                                                     exercise),
                             [m.name for m in found])
            continue
        note = Note([])
        if first is not None:
            shown = facts(first)
            if first.relation:   # both sides are the student's: name them as the check does
                shown = [f.replace("got", "the second").replace("expected", "the first")
                         for f in shown]
            if shown:
                note.lines.append("what your numbers show: " + "; ".join(shown))
            # The test's hint stays: no catalogued mistake matched, so nothing contradicts it.
        out[test] = note
    return out


def fails_check(mistake, test, key):
    return any(o.key == key and not o.passed for o in mistake.tests.get(test, []))


def contradicted_hint(first, test, found, mistakes, exercise):
    """The failing check's hint when the numbers contradict it: the catalogued mistakes that
    fail that check (what its hint is about) do not match, and another mistake does. A hint
    that nothing contradicts stays, matched mistake or not."""
    if first is None or not first.hint:
        return None
    about = [m for m in mistakes if m.exercise == exercise and fails_check(m, test, first.key)]
    if about and not any(fails_check(m, test, first.key) for m in found):
        return first.hint
    return None


def chapter_feedback(chapter, outcomes):
    """feedback() for every exercise of a chapter, from its public tests' outcomes (the
    signatures are of public tests only): {test: Note}."""
    public = [o for o in outcomes if not o.test.hidden]
    mistakes = load(chapter.folder)
    failed = {o.test.name for o in public if o.status == "failed"}
    observed = {o.test.name: o.observations or [] for o in public}
    tests_of = {}
    for o in public:
        tests_of.setdefault(o.test.exercise, set()).add(o.test.name)
    out = {}
    for exercise in tests_of:
        out.update(feedback(exercise, failed, observed, mistakes, tests_of))
    return out


def annotate(text, note):
    """A failure message with a Note applied: its contradicted hint out, its lines in."""
    if note is None:
        return text
    if note.drop_hint:
        text = "\n".join(line for line in text.splitlines()
                         if line.strip() != f"hint: {note.drop_hint}")
    return "\n".join([text] + note.lines)
