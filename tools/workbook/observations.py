"""Observations: what each check of a test saw (tests/support/observations.h), read back here.

One record serves two readers:
* the trusted verdict (`verdict`): a student's test passes only if every check that the trusted
  reference run recorded for it was observed once in the student's run and its observed numbers
  satisfy the check's predicate against the *reference run's* expected numbers and tolerance.
  Code in the student's process can still print or write anything, but to pass it has to produce
  the right numbers, which is to solve the exercise;
* the diagnosis (diagnosis.py), which matches the numbers of a failed check against the
  signatures of the catalogued mistakes.
The predicates are the C++ helpers' (compare.cpp), applied to the same doubles: closeness (abs,
rel, matrix; sizes, finiteness and exceptions are exact abs checks of a count) and bounds (<, <=,
>, >=: a value or a series against a bound the test states, or, as a relation, against another
result of the code under test or itself one step earlier).
"""
import json
import math
from dataclasses import dataclass


@dataclass
class Observation:
    test: str
    check: str
    n: int
    predicate: str       # abs | rel | matrix | < | <= | > | >= (a bound: ORDERS)
    expected: list
    expected_rows: int
    got: list
    rows: int
    tol: float
    floor: float
    hint: str
    passed: bool
    relation: bool = False   # both sides are the code under test's (an invariance)

    @property
    def key(self):
        """The check's identity within its test: its label and which use of the label."""
        return (self.check, self.n)

    @property
    def label(self):
        return self.check if self.n == 1 else f"{self.check} [#{self.n}]"

    def to_json(self):
        return {"check": self.check, "n": self.n, "predicate": self.predicate,
                "expected": self.expected, "expected_rows": self.expected_rows,
                "got": self.got, "rows": self.rows, "tol": self.tol, "floor": self.floor,
                "hint": self.hint, "passed": self.passed, "relation": self.relation}

    @classmethod
    def from_json(cls, test, d):
        return cls(test, str(d["check"]), int(d["n"]), str(d["predicate"]),
                   [float(x) for x in d["expected"]], int(d.get("expected_rows", d["rows"])),
                   [float(x) for x in d["got"]], int(d["rows"]), float(d["tol"]),
                   float(d.get("floor", 0.0)), str(d.get("hint", "")), bool(d["passed"]),
                   bool(d.get("relation", False)))


class Tampered(ValueError):
    """A stream that the test support cannot have written."""


def parse(text, test=None):
    """{test name: [Observation, in order]} from a stream. With `test`, every record must be
    about that test. Raises Tampered on a malformed record or a check recorded twice."""
    out, seen = {}, set()
    for number, line in enumerate((text or "").splitlines(), 1):
        if not line.strip():
            continue
        try:
            d = json.loads(line)
            o = Observation.from_json(str(d["test"]), d)
        except (ValueError, KeyError, TypeError) as e:
            raise Tampered(f"line {number} is not an observation ({e})")
        if test is not None and o.test != test:
            raise Tampered(f"line {number} is about {o.test}, not {test}")
        if (o.test, o.key) in seen:
            raise Tampered(f"check '{o.label}' of {o.test} is recorded twice")
        seen.add((o.test, o.key))
        out.setdefault(o.test, []).append(o)
    return out


def read(path, test=None):
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            return parse(f.read(), test)
    except OSError:
        return {}


def write(path, observations):
    """Writes {test: [Observation]} as a stream (what the test support writes)."""
    with open(path, "w", encoding="utf-8") as f:
        for test, obs in observations.items():
            for o in obs:
                f.write(json.dumps(dict(test=test, **o.to_json())) + "\n")


# ---------------------------------------------------------------- the predicates

# Bounds and orderings (compare.h: bounded, ordered, each_step): got against expected, entry by
# entry, with a relative slack tol toward passing; the words are the failure messages'.
ORDERS = {"<": "below", "<=": "at most", ">": "above", ">=": "at least"}


def holds(predicate, e, g, tol):
    """One entry of a bound: g <predicate> e with the slack tol |e| (compare.cpp's holds())."""
    slack = tol * abs(e)
    if predicate == "<":
        return g < e + slack
    if predicate == "<=":
        return g <= e + slack
    if predicate == ">":
        return g > e - slack
    return g >= e - slack    # ">=": and NaN on either side fails every one, as in C++


def entry_holds(predicate, e, g, tol, floor, scale=1.0):
    """One entry of a check: the rule of each predicate, written once (compare.cpp's
    helpers record, this judges; satisfies and the diagnosis's differing entries use it).
    scale: the largest |expected| (at least 1) of a "matrix" check."""
    if predicate in ORDERS:
        return holds(predicate, e, g, tol)
    if predicate == "matrix":
        return math.isfinite(g) and abs(g - e) <= tol * scale
    bound = tol if predicate == "abs" else tol * max(abs(e), floor)
    return abs(g - e) <= bound      # NaN fails, as in C++


def matrix_scale(expected):
    return max([1.0] + [abs(e) for e in expected])


def satisfies(predicate, expected, expected_rows, got, rows, tol, floor):
    """The C++ helper's verdict (compare.cpp) on these numbers."""
    if predicate in ORDERS or predicate == "matrix":
        if rows != expected_rows or len(got) != len(expected):
            return False
    elif len(got) != len(expected):
        return False
    scale = matrix_scale(expected) if predicate == "matrix" else 1.0
    return all(entry_holds(predicate, e, g, tol, floor, scale) for e, g in zip(expected, got))


def agrees(trusted, observed):
    """Does `observed` (the student's run) pass the check as the trusted run recorded it? The
    expected side is the trusted run's, except for a relation, whose two sides are both the
    student's own results."""
    expected = observed if trusted.relation else trusted
    return satisfies(trusted.predicate, expected.expected, expected.expected_rows, observed.got,
                     observed.rows, trusted.tol, trusted.floor)


def matches(trusted, observed, signature):
    """Is `observed` the same numbers as `signature` (a mistake's), to the check's tolerance
    and by its predicate, with the signature in the place of the expected value? Non-finite
    entries match only the same non-finite value (a NaN where the mistake gives NaN)."""
    if observed.rows != signature.rows or len(observed.got) != len(signature.got):
        return False
    same = [(g, s) for g, s in zip(observed.got, signature.got)
            if not (math.isfinite(g) and math.isfinite(s))]
    if any(not (g == s or (math.isnan(g) and math.isnan(s))) for g, s in same):
        return False
    finite = [(g, s) for g, s in zip(observed.got, signature.got)
              if math.isfinite(g) and math.isfinite(s)]
    if trusted.predicate in ORDERS:
        # A bound's tolerance is a slack toward passing, not a closeness: the same numbers are
        # the same to rounding (a relative 1e-9).
        return satisfies("rel", [s for _, s in finite], len(finite), [g for g, _ in finite],
                         len(finite), 1e-9, 1e-300)
    predicate = "abs" if trusted.predicate == "matrix" and same else trusted.predicate
    tol = trusted.tol * max([1.0] + [abs(s) for s in signature.got if math.isfinite(s)]) \
        if predicate != trusted.predicate else trusted.tol
    return satisfies(predicate, [s for _, s in finite], len(finite), [g for g, _ in finite],
                     len(finite), tol, trusted.floor)


def same_expected(trusted, observed):
    """Is the expected value `observed` recorded the trusted run's, to the check's tolerance
    (for a bound: the same bound, to rounding)? A check whose expected value moves with the code
    under test, and is not a relation, is a defect of the test (verify says so)."""
    predicate, tol = ("rel", 1e-12) if trusted.predicate in ORDERS else \
        (trusted.predicate, trusted.tol)
    return satisfies(predicate, trusted.expected, trusted.expected_rows, observed.expected,
                     observed.expected_rows, tol, trusted.floor or 1e-300)


# ---------------------------------------------------------------- the trusted verdict

def show(values, limit=6):
    """A few numbers as a student reads them."""
    text = ", ".join(f"{v:.12g}" for v in values[:limit]) + (" ..." if len(values) > limit else "")
    return text if len(values) == 1 else f"[{text}]"


def with_trusted_expectations(observed, trusted):
    """The student's observations as the grader reads them: each check's expected value (which
    a graded run withholds) and its verdict taken from the trusted run, not from the student's
    process. Relations keep their own two sides."""
    by_key = {t.key: t for t in trusted}
    for o in observed:
        t = by_key.get(o.key)
        if t is None:
            continue
        if not t.relation:
            o.expected, o.expected_rows = t.expected, t.expected_rows
        o.predicate, o.tol, o.floor, o.hint = t.predicate, t.tol, t.floor, t.hint
        o.passed = agrees(t, o)
    return observed


def failing_entries(o):
    """Indices of the entries of an observation that fail its own check (its predicate)."""
    scale = matrix_scale(o.expected) if o.predicate == "matrix" else 1.0
    return [i for i, (e, g) in enumerate(zip(o.expected, o.got))
            if not entry_holds(o.predicate, e, g, o.tol, o.floor, scale)]


def describe(o):
    """A failed check as one line, from its record alone (label, expected, got, tolerance):
    what the grader shows where the test process withheld the expected values."""
    if o.rows != o.expected_rows or len(o.got) != len(o.expected):
        return (f"{o.label}: expected {len(o.expected)} entries ({o.expected_rows} rows), "
                f"got {len(o.got)} ({o.rows} rows)")
    if o.relation:
        return f"{o.label}: the two results of your code differ: {show(o.expected)} and {show(o.got)}"
    bad = failing_entries(o) or [0]
    order = ORDERS.get(o.predicate)
    where = ""
    if len(o.got) > 1:
        i = bad[0]
        rows = o.expected_rows or 1
        where = (f", entry ({i % rows}, {i // rows})" if rows > 1 and len(o.got) > rows
                 else f", entry {i}") + (f" (and {len(bad) - 1} more)" if len(bad) > 1 else "")
    i = bad[0]
    if order:
        slack = f" (relative slack {o.tol:.3g})" if o.tol else ""
        return f"{o.label}{where}: expected {order} {o.expected[i]:.12g}{slack}, got {o.got[i]:.12g}"
    kind = ", relative" if o.predicate == "rel" else ""
    return (f"{o.label}{where}: expected {o.expected[i]:.12g} (tolerance {o.tol:.3g}{kind}), "
            f"got {o.got[i]:.12g}")


def graded_message(message, trusted, observed):
    """A graded run's failure message: the failed checks described from their records (the
    trusted run's expected values, the student's numbers), each with its hint; the test
    process's own text only where no observed check failed (an exception, a crash)."""
    by_key = {o.key: o for o in observed}
    lines = []
    for t in trusted:
        o = by_key.get(t.key)
        if o is None or agrees(t, o):
            continue
        lines.append(describe(o))
        if t.hint:
            lines.append(f"  hint: {t.hint}")
    return "\n".join(lines) if lines else message


def verdict(trusted, observed):
    """(passed, why) of one test from the checks the trusted run recorded (`trusted`, a list)
    and the student run's (`observed`, a list). A test whose trusted run recorded no check is
    decided by its report alone (passed=None: no opinion)."""
    if not trusted:
        return None, ""
    by_key = {o.key: o for o in observed}
    for t in trusted:
        o = by_key.get(t.key)
        if o is None:
            return False, (f"the check '{t.label}' never ran to completion (the test stopped "
                           "before it, or its label differs from the reference run's)")
        if not agrees(t, o):
            order = ORDERS.get(t.predicate, "")
            if t.relation:
                return False, (f"the check '{t.label}' compares two of your own results: got "
                               f"{show(o.got)}, which is not {order or 'close to'} "
                               f"{show(o.expected)}")
            return False, (f"the check '{t.label}' expected {order + ' ' if order else ''}"
                           f"{show(t.expected)} (the reference run's), got {show(o.got)}")
    return True, ""
