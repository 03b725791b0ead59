"""The repair search: small edits of one exercise file, from the error model, that make every
public test of that exercise pass. Single edits first, then pairs; the smallest repairs win.

    found = search(Target(...), budget=60)   # a Result: .repairs (best first), .tried, .seconds
"""
import itertools
import re
import sys
import time
from concurrent.futures import ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path

from . import batch, edits, source

CHUNK = 48          # candidates compiled in one translation unit
PASSES_ALREADY = "every test of the exercise passes already"


@dataclass
class Target:
    """One exercise file to repair and the program whose tests judge it."""
    path: Path              # the file whose edits are searched
    exercise: str           # the exercise function, e.g. "force"
    tests: list             # the public tests of that exercise ("Suite.Name")
    build_dir: Path
    program: str            # the test program the candidates are linked as (test_NN_student)
    work: Path              # where the chunks are built
    extra_rules: list = field(default_factory=list)
    display: str = ""       # the path shown to the student (chapters/NN/FILE.cpp)
    command_source: Path = None   # whose compile command to borrow (batch.Builder)


@dataclass
class Repair:
    edits: tuple
    lines: tuple
    computed: dict = field(default_factory=dict)   # {variable: lines}: see whole_values

    @property
    def size(self):
        return len(self.edits)

    @property
    def cost(self):
        return sum(e.cost for e in self.edits)

    def rank(self):
        """Fewer edits, then likelier slips, then the smaller change of text (E.rows() before
        (E.rows() - 1) + 1)."""
        return (self.size, self.cost, sum(abs(len(e.text) - (e.end - e.start)) for e in self.edits),
                sum(e.end - e.start for e in self.edits), self.lines)


@dataclass
class Result:
    repairs: list
    tried: int
    candidates: int
    seconds: float
    baseline_failing: set
    note: str = ""
    src: object = None

    @property
    def found(self):
        return bool(self.repairs)

    @property
    def passes_already(self):
        """Every public test of the exercise passes: nothing to repair."""
        return not self.repairs and self.note == PASSES_ALREADY


def progress(text, quiet):
    if not quiet and sys.stdout.isatty():
        sys.stdout.write("\r" + text.ljust(78))
        sys.stdout.flush()


def search(target, budget=60.0, pairs=True, quiet=False, jobs=2, stop_at_first=False):
    start = time.monotonic()
    builder = batch.Builder(target.build_dir, target.path, target.program, target.work,
                            target.command_source)
    flags = source.compile_flags(builder.compile_cmd["command"])
    src = source.Source(target.path, flags)
    if src.errors:
        return Result([], 0, 0, time.monotonic() - start, set(),
                      "libclang could not parse the file: " + str(src.errors[0]), src)
    singles = [e for e in edits.generate(src, edits.rules(target.extra_rules))
               if not edits.runs_past_the_end(src, e)]
    state = {"tried": 0, "total": len(singles)}
    deadline = start + budget - 1.0   # a second to stop the compiles still running

    def tick():
        progress(f"  tried {state['tried']} of {state['total']} candidate changes "
                 f"({time.monotonic() - start:.0f} s of at most {budget:.0f} s) ...", quiet)

    baseline = None
    repairs, improvers = [], []
    failing = set(target.tests)
    for chunk, built in prebuilt(builder, src, list(chunks([(e,) for e in singles], CHUNK)), deadline):
        if repairs and min(e.cost for (e,) in chunk) > min(r[0].cost for r in repairs):
            break    # the candidates are in order of cost: nothing cheaper is left
        outcome = run_chunk(built, chunk, target, failing, jobs, with_original=baseline is None,
                            deadline=deadline, state=state, tick=tick)
        if baseline is None:
            baseline = outcome.pop(0, (set(), set(target.tests)))[1]
            failing = baseline or set(target.tests)
            if not baseline:
                break
        for k, (passed, failed) in outcome.items():
            if not failed:
                repairs.append(chunk[k - 1])
            elif passed & failing:
                improvers.append(chunk[k - 1])
        if repairs and stop_at_first:
            break
    if baseline is not None and not baseline:
        return finish(src, [], state, start, set(), PASSES_ALREADY)
    if not repairs and pairs and time.monotonic() < deadline:
        doubles = pair_candidates(singles, improvers, src)
        state["total"] += len(doubles)
        for chunk, built in prebuilt(builder, src, list(chunks(doubles, CHUNK)), deadline):
            outcome = run_chunk(built, chunk, target, failing, jobs, with_original=False,
                                deadline=deadline, state=state, tick=tick)
            repairs += [chunk[k - 1] for k, (p, f) in outcome.items() if not f]
            if repairs:
                break
    progress("", quiet)
    if not quiet and sys.stdout.isatty():
        sys.stdout.write("\r")
    note = "" if time.monotonic() <= deadline or state["tried"] >= state["total"] else \
        f"stopped at the time limit ({budget:.0f} s) after {state['tried']} of {state['total']}"
    return finish(src, repairs, state, start, baseline or set(), note)


def finish(src, repairs, state, start, baseline, note):
    found = [Repair(r, tuple(sorted({src.line_of(e.shown[0]) for e in r})), whole_values(src, r))
             for r in repairs]
    found.sort(key=Repair.rank)
    return Result(found, state["tried"], state["total"], time.monotonic() - start, baseline, note, src)


def whole_values(src, edit_set):
    """{variable: the lines that compute it} for each edit that changes a local variable as a
    whole where it is used (g -> -g, g -> g / l at `return g;`): such a repair is right, but the
    slip is where the variable is computed, which the feedback then names too."""
    out = {}
    for e in edit_set:
        name = src.text[e.start:e.end]
        if re.fullmatch(r"[A-Za-z_]\w*", name) and e.text != name and \
                re.search(rf"\b{name}\b", e.text):
            f = src.function_at(e.start)
            lines = src.written_at(f, name, e.start) if f else set()
            if lines:
                out[name] = tuple(sorted(lines))
    return out


def chunks(items, n):
    for i in range(0, len(items), n):
        yield items[i:i + n]


def pair_candidates(singles, improvers, src, limit=600):
    """Two-edit candidates: first the same change at two places (a variable or an index that
    is wrong twice), two orders of arguments (a matrix built transposed: its entries' indices
    and its size), two numbers of one formula (formula_numbers), then each single that made a
    failing test pass combined with the others."""
    seen = set()

    def pairs(combos):
        out = []
        for a, b in combos:
            key = tuple(sorted([(a.start, a.end, a.text), (b.start, b.end, b.text)]))
            if not a.overlaps(b) and key not in seen:
                seen.add(key)
                out.append(tuple(sorted((a, b), key=lambda e: e.start)))
        out.sort(key=lambda p: (sum(e.cost for e in p), not parallel(src, *p), p[0].start))
        return out
    by_change = {}
    for e in singles:
        by_change.setdefault(change_key(e), []).append(e)
    same = pairs(c for g in by_change.values() for c in itertools.combinations(g, 2))
    swaps = {}   # x -> y at one place and y -> x at another: two things swapped
    for e in singles:
        if e.old and e.rule in ("variable", "literal_value", "member", "head_tail"):
            swaps.setdefault((e.rule, frozenset((e.old, e.text))), []).append(e)
    same += pairs((a, b) for g in swaps.values() for a, b in itertools.combinations(g, 2)
                  if a.old != b.old)
    orders = [e for e in singles if e.rule == "arguments_swapped"]   # a transpose: the entries'
    same += pairs(itertools.combinations(orders, 2))                  # indices and the size
    mixed = pairs((imp, e) for (imp,) in improvers for e in singles)
    return (same + formula_numbers(src, singles, seen) + mixed)[:limit]


def formula_numbers(src, singles, seen):
    """Two numbers of one statement changed (a formula's weights misremembered: 1 and 0 for
    1/2 and 1/2), with the same two changes on each line of the same shape (the q and the v
    line of an update): two or four edits."""
    numbers = [e for e in singles if e.rule == "literal_value"]
    by_line = {}
    for e in numbers:
        by_line.setdefault(src.line_of(e.start), []).append(e)
    twins = {e: [t for t in numbers if t is not e and change_key(t) == change_key(e) and
                 parallel(src, e, t)] for e in numbers}   # the same change on a twin line
    out = []
    for line, here in sorted(by_line.items()):
        for a, b in itertools.combinations(here, 2):
            if a.overlaps(b):
                continue
            group = [a, b]
            for ta, tb in itertools.product(twins[a], twins[b]):
                if src.line_of(ta.start) == src.line_of(tb.start) and \
                        src.line_of(ta.start) > line:
                    group += [ta, tb]
                    break
            key = tuple(sorted((e.start, e.end, e.text) for e in group))
            if key not in seen:
                seen.add(key)
                out.append(tuple(sorted(group, key=lambda e: e.start)))
    out.sort(key=lambda g: (-len(g), sum(e.cost for e in g)))
    return out


def parallel(src, a, b):
    """True when edits a and b sit at the same place of two statements of the same shape (the
    stages of a Runge-Kutta step, the q and v lines of an update): the same slip copied from
    one line to the next, the likelier pair."""
    if src.line_of(a.start) == src.line_of(b.start):
        return False
    return shape_before(src, a.start) == shape_before(src, b.start)


def shape_before(src, offset):
    """The tokens of offset's line before it, names and numbers as placeholders."""
    first = src.text.rfind("\n", 0, offset) + 1
    return tuple("I" if t[3] == "IDENTIFIER" else "L" if t[3] == "LITERAL" else t[2]
                 for t in src.tokens_in(first, offset))


def change_key(e):
    """Edits that make the same change at different places share a key: the rule and the new
    text with the old text in it replaced by {} (3 * v[r / 3] and 3 * v[c / 3] alike), or, for
    a replacement (w.ytilde -> y), the old text and the new."""
    if e.old and e.old in e.text:
        return e.rule, e.text.replace(e.old, "{}")
    return e.rule, e.old, e.text


def prebuilt(builder, src, chunk_list, deadline, ahead=2):
    """(chunk, what build_chunk made of it) in order, the next `ahead` chunks compiling while
    the tests of the current one run: a chunk compiles in ~3 s and its tests run in ~1, so
    two compiles at a time keep both cores busy."""
    with ThreadPoolExecutor(max_workers=ahead) as pool:
        pending = {}

        def submit(i):
            if i < len(chunk_list) and i not in pending and time.monotonic() < deadline:
                pending[i] = pool.submit(build_chunk, builder, src, chunk_list[i], i)
        for i in range(ahead):
            submit(i)
        try:
            for i, chunk in enumerate(chunk_list):
                if i not in pending:
                    break
                built = pending.pop(i).result()
                submit(i + ahead)
                yield chunk, built
                if time.monotonic() > deadline:
                    break
        finally:   # also when the caller stops early: the chunks still compiling are not wanted
            if pending:
                builder.abort()
                for f in pending.values():
                    f.cancel()
                wait(list(pending.values()))
                builder.resume()


def run_chunk(built, chunk, target, failing, jobs, with_original, deadline, state, tick):
    """{k: (passed, failed)} for copy k of this chunk (k = 0 is the file as it is, run only
    when with_original)."""
    if built is None:
        state["tried"] += len(chunk)
        tick()
        return {}
    exe_path, alive = built
    order = ([0] if with_original else []) + [k for k in range(1, len(chunk) + 1) if k in alive]
    first = sorted(failing)
    rest = sorted(set(target.tests) - failing)
    timeout = state.get("timeout", 20)

    def within(t):   # no run past the search's deadline: the budget is the student's wait
        return min(t, max(0.5, deadline - time.monotonic()))

    def judge(k):
        if time.monotonic() > deadline:
            return k, None
        if k == 0:
            t0 = time.monotonic()
            r = batch.run_tests(exe_path, 0, target.tests, timeout, fail_fast=False)
            state["timeout"] = max(5.0, 10 * (time.monotonic() - t0))   # a candidate that loops
            return k, r
        passed, failed = batch.run_tests(exe_path, k, first, within(timeout), fail_fast=True)
        if not failed and rest:
            p2, f2 = batch.run_tests(exe_path, k, rest, within(timeout), fail_fast=True)
            passed, failed = passed | p2, f2
        return k, (passed, failed)
    out = {}
    if with_original:   # alone first: it sets the time limit of the others
        k, r = judge(0)
        out[0] = r
        order = order[1:]
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        for k, r in pool.map(judge, order):
            if r is not None:
                out[k] = r
            if k:
                state["tried"] += 1
                tick()
    state["tried"] += len(chunk) - len(alive)
    return out


def build_chunk(builder, src, chunk, number):
    """(program, the copies in it) for a chunk, or None. Copies the compiler rejects are
    dropped and the rest compiled again."""
    n = builder.work / f"chunk{number}"
    alive = set(range(1, len(chunk) + 1))
    if not batch.batch_possible(src):
        return None
    for attempt in range(6):   # each round drops the copies the compiler blamed
        kept = [chunk[k - 1] if k in alive else () for k in range(1, len(chunk) + 1)]
        cpp = n.with_suffix(".cpp")
        cpp.write_text(batch.batch_source(src, kept))
        ok, err = builder.compile(cpp, n.with_suffix(".o"))
        if ok:
            break
        bad, other = batch.failing_copies(err)
        bad.discard(0)
        if not bad & alive:
            return None
        alive -= bad
    else:
        return None
    exe_path = n.with_suffix(".exe")
    ok, err = builder.link(n.with_suffix(".o"), exe_path)
    if not ok:
        return None
    return exe_path, alive
