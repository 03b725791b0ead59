"""`hint NN [EXERCISE]`: for an exercise whose tests fail, a search for a small change of the
student's own code that makes them pass (repair/: where, what kind, and with --show the changed
line); otherwise, or when no change is found, the written hints of the exercise
(chapters/NN/exercises.json), one more per call. Without EXERCISE it is the next exercise of
the chapter that does not pass yet."""
import json
from pathlib import Path

from . import diagnosis
from .common import DEFAULT_BUILD, WorkbookError, chapters, find_chapter, say


def register(sub):
    p = sub.add_parser("hint", help="the next hint for an exercise (one more each time you ask)")
    p.add_argument("chapter", nargs="?", help="chapter, e.g. 01 (default: the first chapter "
                   "that is not finished)")
    p.add_argument("exercise", nargs="?", help="exercise name, e.g. force (default: the next "
                   "exercise that does not pass yet)")
    p.add_argument("--all", action="store_true", help="show every hint of the exercise at once")
    p.add_argument("--reset", action="store_true",
                   help="forget which hints you have seen (of the chapter, or of everything)")
    p.add_argument("--show", action="store_true",
                   help="also show the changed line of the repair the search finds")
    p.add_argument("--no-search", action="store_true",
                   help="only the written hints, no search for a change of your code")
    p.add_argument("--budget", type=float, default=60.0,
                   help="seconds the search may take (default 60)")
    p.add_argument("--build-dir", default=str(DEFAULT_BUILD))
    p.set_defaults(func=run)


def state_file(build_dir):
    return Path(build_dir) / "hints-seen.json"


def load_state(build_dir):
    try:
        data = json.loads(state_file(build_dir).read_text())
        return data if isinstance(data, dict) else {}
    except (OSError, ValueError):
        return {}


def save_state(build_dir, state):
    path = state_file(build_dir)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(state, indent=2, sort_keys=True) + "\n")


def next_unfinished(chapter_list, build_dir):
    """(chapter, exercise) of the first exercise whose tests do not all pass, after saying
    which catalogued mistake its failures look like, if any."""
    from .cmd_check import evaluate
    for ch in chapter_list:
        say(f"checking chapter {ch.number} to find the exercise you are on ...")
        r = evaluate(ch, build_dir, None)
        nxt = r.next_exercise()
        if nxt:
            say_diagnosis(r, nxt)
            return ch, nxt, r
    return None, None, None


def say_diagnosis(r, exercise):
    notes = diagnosis.chapter_feedback(r.chapter, r.outcomes)
    lines = sorted({line for o in r.of(exercise.name) if o.test.name in notes
                    for line in notes[o.test.name].lines if notes[o.test.name].mistakes})
    for line in lines:
        say(f"your tests' numbers {line}")


def say_numbers(r, exercise):
    """What the numbers of the exercise's first failing test show (when no repair is found)."""
    from . import runner
    notes = diagnosis.chapter_feedback(r.chapter, r.outcomes)
    failing = [o for o in r.of(exercise.name) if not o.passed]
    if not failing:
        return
    o = failing[0]
    first = runner.clean_message(o.message).split("\n\n")[0].splitlines()[:1]
    say(f"what the numbers of {o.test.name} show:")
    for line in first + (notes[o.test.name].lines if o.test.name in notes else []):
        say("  " + line)


def search_repair(ch, e, r, args):
    """Runs the repair search for an exercise that is written and fails; True when it found
    a repair (then the written hints wait for --no-search)."""
    from .repair import feedback
    outcomes = r.of(e.name)
    if r.compile_error:
        say("your code does not compile yet (./workbook check " + ch.number + " shows the "
            "compiler's message): the search for a change needs code that compiles")
        return False
    if not outcomes or all(o.passed for o in outcomes) or \
            all(o.status == "not_implemented" for o in outcomes):
        return False
    result = feedback.explain(ch, e, [o.test.name for o in outcomes], args.build_dir, args.show,
                              args.budget)
    if result.found:
        say(f"(the written hints of {e.name}: ./workbook hint {ch.number} {e.name} --no-search)")
    else:
        say_numbers(r, e)
    return result.found


def run(args):
    state = load_state(args.build_dir)
    if args.reset:
        if args.chapter:
            ch = find_chapter(args.chapter)
            state = {k: v for k, v in state.items() if not k.startswith(ch.name + "/")}
            what = f"chapter {ch.number}"
        else:
            state, what = {}, "every chapter"
        save_state(args.build_dir, state)
        say(f"hints of {what} are hidden again; `./workbook hint NN` shows the first one")
        return 0
    r = None
    if args.chapter:
        ch = find_chapter(args.chapter)
        if args.exercise:
            e = ch.exercise(args.exercise)
            if e is None:
                names = ", ".join(x.name for x in ch.exercises)
                raise WorkbookError(f"chapter {ch.number} has no exercise '{args.exercise}'. "
                                    f"Its exercises are: {names}")
            if not args.no_search:
                from .cmd_check import evaluate
                say(f"checking chapter {ch.number} ...")
                r = evaluate(ch, args.build_dir, None)
        else:
            ch, e, r = next_unfinished([ch], args.build_dir)
            if e is None:
                say(f"every exercise of chapter {find_chapter(args.chapter).number} passes: no "
                    "hint needed. For a particular one: ./workbook hint NN EXERCISE")
                return 0
    else:
        ch, e, r = next_unfinished(chapters(), args.build_dir)
        if e is None:
            say("every exercise passes: no hint needed. Well done!")
            return 0
    if r is not None and not args.no_search and search_repair(ch, e, r, args):
        return 0
    if not e.hints:
        say(f"{e.name} has no hints in chapters/{ch.name}/exercises.json; read the contract in "
            f"chapters/{ch.name}/*.h and the chapter's README.md (eq. {e.equation or '?'}).")
        return 0
    key = f"{ch.name}/{e.name}"
    seen = len(e.hints) if args.all else min(len(e.hints), state.get(key, 0) + 1)
    state[key] = max(seen, state.get(key, 0))
    save_state(args.build_dir, state)
    eq = f", eq. {e.equation}" if e.equation else ""
    say(f"{e.name} (chapters/{ch.name}/{e.file}{eq}):")
    for i, hint in enumerate(e.hints[:seen], 1):
        say(f"  hint {i} of {len(e.hints)}: {hint}")
    if seen < len(e.hints):
        say(f"Still stuck? `./workbook hint {ch.number} {e.name}` shows hint {seen + 1}.")
    else:
        say(f"That was the last hint. Then `./workbook check {ch.number}` tells you what your "
            "code gives and what was expected.")
    return 0
