"""What `hint` and `check --explain` say from a repair search, in levels: where (the file, the
line and the expression), what kind of slip, and with --show the changed line itself. Every
line shown is the student's own, edited; nothing of the reference."""
from pathlib import Path

from ..common import ROOT, say
from . import batch, search

BUDGET = 60.0


def target_for(chapter, exercise, tests, build_dir):
    extra = exercise.repair_rules or []
    return search.Target(chapter.folder / exercise.file, exercise.name, tests, Path(build_dir),
                         f"test_{chapter.name}_student",
                         Path(build_dir) / "repair" / chapter.name / exercise.name, extra,
                         f"chapters/{chapter.name}/{exercise.file}")


def run(chapter, exercise, tests, build_dir, budget=BUDGET, quiet=False, indent=""):
    """Searches repairs of the student's exercise file; prints a line first, for the wait."""
    if not quiet:
        say(f"{indent}looking for a small change to your {exercise.name} that makes its "
            f"{len(tests)} public test{'s' if len(tests) != 1 else ''} pass (at most "
            f"{budget:.0f} s) ...")
    return search.search(target_for(chapter, exercise, tests, build_dir), budget=budget,
                         quiet=quiet)


def explain(chapter, exercise, tests, build_dir, show=False, budget=BUDGET, indent=""):
    """The whole feedback of one failing exercise, printed: the search, what it found, and the
    exercise's figure from the student's code. Returns the search's Result."""
    result = run(chapter, exercise, tests, build_dir, budget, indent=indent)
    command = f"./workbook hint {chapter.number} {exercise.name}"
    for line in lines(result, f"chapters/{chapter.name}/{exercise.file}", show, command):
        say(indent + line)
    if not result.repairs:
        for line in unused(result.src, exercise):
            say(indent + line)
    png, why = picture(chapter, exercise, build_dir)
    if png:
        say(f"{indent}a picture of what your {exercise.name} does, beside the true solution: {png}")
    elif why:
        say(f"{indent}(no picture of your {exercise.name}: {why})")
    return result


def lines(result, display, show=False, command=""):
    """The feedback of a search, as lines to print."""
    if result.passes_already:
        return ["every public test of this exercise passes"]
    if not result.repairs:
        if result.tried < result.candidates:
            return [f"no change found in the time given ({result.tried} of {result.candidates} "
                    f"tried in {result.seconds:.0f} s); {command or './workbook hint'} --budget "
                    "180 searches longer."]
        return [f"no change of one or two small edits makes every test pass (all {result.tried} "
                f"tried in {result.seconds:.0f} s): the mistake is larger than a slip (a missing "
                "step, a wrong formula). Compare your code with the chapter's equation, term by "
                "term."]
    best = result.repairs[0]
    same_rank = [r for r in result.repairs[1:] if r.rank()[:2] == best.rank()[:2]
                 and r.lines != best.lines]
    src = result.src
    n = "one change" if best.size == 1 else f"a change at {best.size} places"
    out = [f"found {n} that makes every public test pass ({result.tried} changes tried in "
           f"{result.seconds:.0f} s):"]
    out += describe(src, best, display, show)
    if same_rank:
        other = same_rank[0]
        out.append("another change, as small, also makes them pass:")
        out += describe(src, other, display, show)
    if not show and command:
        out.append(f"to see the changed line: {command} --show")
    return out


def unused(src, exercise):
    """A line for each parameter of the exercise that the student's function never reads and a
    right answer needs (exercises.json's may_ignore lists the others; workspaces are scratch)."""
    out = []
    for f in (src.functions if src else []):
        if f.name != exercise.name or not f.header_declared:
            continue
        for name, type_, line in src.unused_parameters(f):
            if name not in exercise.may_ignore and "Workspace" not in type_:
                out.append(f"note: your {exercise.name} never reads its parameter {name} "
                           f"({type_}, line {line}), which the answer needs: is a term with "
                           f"{name} missing, or another variable used in its place?")
    return out


def describe(src, repair, display, show):
    """The lines of one repair: a block per line it changes (two numbers of one formula are
    one block, with a caret under each)."""
    groups = {}
    for e in repair.edits:
        groups.setdefault(src.line_of(e.shown[0]), []).append(e)
    out = []
    for line, group in sorted(groups.items()):
        s0 = group[0].shown[0]
        text = src.line_text(s0)
        exprs = " and ".join(f"`{shorten(' '.join(src.text[slice(*e.shown)].split()))}`"
                             for e in group)
        out.append(f"  where: {display}:{line}, in {exprs}")
        out.append(f"         {text.rstrip()}")
        out.append(f"         {carets(src, s0, group)}")
        kinds = list(dict.fromkeys(e.kind for e in group))
        each = f" (each of the {len(group)} marked)" if len(kinds) == 1 and len(group) > 1 else ""
        out.append(f"  what:  {'; '.join(kinds)}{each}")
        for e in group:
            name = src.text[e.start:e.end]
            if name in repair.computed:
                at = repair.computed[name]
                out.append(f"  note:  this changes {name} as a whole, after it is computed; {name} "
                           f"is computed at line{'s' if len(at) > 1 else ''} "
                           f"{', '.join(map(str, at))}: the slip is likely there")
        if show:
            out += changed_lines(src, group)
    return out


def carets(src, s0, group):
    """A ^ under each character of the line at s0 that an edit of the group shows (one at
    least per edit; an expression that goes on past the line is marked to its end)."""
    first = src.text.rfind("\n", 0, s0) + 1
    eol = src.text.find("\n", s0)
    eol = len(src.text) if eol < 0 else eol
    marks = [" "] * (eol - first)
    for e in group:
        a, b = e.shown
        for i in range(a, max(a + 1, min(b, eol))):
            if first <= i < eol:
                marks[i - first] = "^"
    return "".join(marks).rstrip()


def changed_lines(src, group):
    """- the lines the edits of a group touch, + the same lines edited."""
    lo = min(e.start for e in group)
    hi = max(max(e.end - 1, e.start) for e in group)
    first = src.text.rfind("\n", 0, lo) + 1
    last = src.text.find("\n", hi)
    last = len(src.text) if last < 0 else last
    before = src.text[first:last]
    after = batch.splice(before, [(e.start - first, e.end - first, e.text) for e in group])
    out = []
    for sign, block in (("-", before), ("+", after)):
        for i, l in enumerate(block.strip().splitlines() or [""]):
            head = "  change:" if sign == "-" and i == 0 else "         "
            out.append(f"{head} {sign if i == 0 else ' '} {l.strip()}")
    return out


def shorten(text, n=60):
    return text if len(text) <= n else text[:n - 3] + "..."


def picture(chapter, exercise, build_dir):
    """The exercise's figure drawn from the student's code (plots/, the article's parameters,
    the true solution beside it) into plots/out/student/: (path of the PNG, None) or (None,
    why not)."""
    import subprocess
    from ..common import WorkbookError, cmake_build, exe
    if not exercise.figure:
        return None, None
    try:
        cmake_build(build_dir, targets=["figures_student"])
    except WorkbookError as e:
        return None, "the figure program does not build: " + str(e).splitlines()[0]
    out = ROOT / "plots" / "out" / "student"
    out.mkdir(parents=True, exist_ok=True)
    before = {p: p.stat().st_mtime for p in out.glob("*.png")}
    proc = subprocess.run([str(exe(build_dir, "figures_student")), "--out", str(out), "--only",
                           exercise.figure], capture_output=True, text=True, timeout=300)
    drawn = [l.split()[1] for l in proc.stdout.splitlines() if l.startswith("drew ")]
    pngs = sorted(p for p in out.glob("*.png") if before.get(p) != p.stat().st_mtime)
    if proc.returncode != 0 or not drawn or not pngs or pngs[0].stat().st_size == 0:
        return None, ("the figure needs exercises of yours that are not written yet" if
                      "skipped" in proc.stdout else (proc.stderr.strip().splitlines() or ["?"])[-1])
    return pngs[0], None
