"""`bench --first-hour`: a student's first hour and the instructor's grading, played on a fresh
clone and timed. Not a test: it asserts nothing, it measures and writes a table.

The clone (git clone of this repository's HEAD, so commit first) goes into a scratch folder
under /tmp. Each step is a real `./workbook` command run in the clone; its wall time, its CPU time
(user + system of every process it started) and the load average before it are recorded. The
machine is shared, so the CPU time is the steadier number and the load average says how far the
wall time can be trusted.

    first status        ./workbook status in the fresh clone (untouched chapters: no build)
    first check         one exercise of chapter 1 written (the reference copied in), check 01:
                        configures and builds chapter 1's tests
    check after edit    check 01 again after a second edit (the incremental build)
    student figure      ./workbook figures --student --only spring_motion, first and after an edit
    grade cold          one whole-workbook submission (the reference), a fresh grading build
    grade cached        the same with --cache (prepared once before)
    grade-all -j 2      N generated submissions (reference, skeleton, mutants, mixes), --cache
"""
import datetime
import os
import random
import resource
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

from .common import ROOT, WorkbookError, chapters, say

GOALS = {"first status": 90, "check after a second edit": 5, "student figure (after an edit)": 10,
         "grade cached": 60, "grade-all per submission": 60}
FIGURE = "spring_motion"          # chapter 1's figure: drawn from the student's exact_solution
README_START = "<!-- first-hour table (./workbook bench --first-hour) -->"
README_END = "<!-- end of the first-hour table -->"


def cpu_of_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


class Step:
    def __init__(self, name, seconds, cpu, load, ok, note=""):
        self.name, self.seconds, self.cpu, self.load, self.ok, self.note = \
            name, seconds, cpu, load, ok, note


def timed(name, cmd, cwd, steps, env=None, note="", per=1):
    """Runs one command in the clone; records wall and CPU time (divided by `per`)."""
    load = os.getloadavg()[0]
    say(f"\n>>> {name}: {' '.join(map(str, cmd))}   (load {load:.2f})")
    cpu0, t0 = cpu_of_children(), time.monotonic()
    with open(Path(cwd) / f".first-hour-{len(steps)}.log", "w") as log:
        proc = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, stdout=log,
                              stderr=subprocess.STDOUT)
    seconds, cpu = time.monotonic() - t0, cpu_of_children() - cpu0
    ok = proc.returncode in (0, 1) if "check" in name or "status" in name else proc.returncode == 0
    steps.append(Step(name, seconds / per, cpu / per, load, ok, note))
    say(f"    {seconds:.1f} s wall, {cpu:.1f} s CPU" + (f" ({per} submissions)" if per > 1 else "")
        + ("" if ok else f", exit {proc.returncode}: see {log.name}"))
    return proc.returncode


def reference_files(clone, chosen):
    return {(ch.name, e.file): clone / "solutions" / ch.name / e.file
            for ch in chosen for e in ch.exercises
            if (clone / "solutions" / ch.name / e.file).is_file()}


def make_submissions(clone, folder, count, seed=15):
    """`count` whole-workbook submissions: the reference, the skeleton, one mutant swapped into
    the reference, and mixes (some chapters reference, some skeleton, a mutant or two)."""
    chs = chapters(clone)
    ref = reference_files(clone, chs)
    mutants = sorted((clone / "tests" / "mutants").glob("*/*.cpp"))
    rng = random.Random(seed)

    def write(name, files):
        target = folder / name
        shutil.copytree(clone / "chapters", target / "chapters")
        for (ch, f), src in files.items():
            shutil.copyfile(src, target / "chapters" / ch / f)

    def with_mutant(files, path):
        exercise = path.name.split(".")[0]
        files = dict(files)
        files[(path.parent.name, exercise + ".cpp")] = path
        return files

    write("s00_reference", ref)
    write("s01_skeleton", {})
    n = 2
    for path in rng.sample(mutants, min(len(mutants), (count - 2 + 1) // 2)):
        if n >= count:
            break
        write(f"s{n:02d}_mutant_{path.stem.replace('.', '_')}", with_mutant(ref, path))
        n += 1
    while n < count:
        done = rng.randint(1, len(chs))                  # chapters 1..done written
        files = {k: v for k, v in ref.items() if k[0] <= chs[done - 1].name}
        for path in rng.sample(mutants, 2):
            if path.parent.name <= chs[done - 1].name:
                files = with_mutant(files, path)
        write(f"s{n:02d}_mix_{done}ch", files)
        n += 1
    return n


def run(args):
    scratch = Path(args.scratch or tempfile.mkdtemp(prefix="wb-first-hour-", dir="/tmp"))
    clone = scratch / "clone"
    if clone.exists():
        shutil.rmtree(clone)
    scratch.mkdir(parents=True, exist_ok=True)
    dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True).stdout.strip()
    if dirty:
        say("note: uncommitted changes are not in the clone (it is of HEAD)")
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
    commit = subprocess.run(["git", "-C", str(clone), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    env = dict(os.environ)
    if args.cold_ccache:       # a machine that never built the workbook: an empty compiler cache
        env["CCACHE_DIR"] = str(scratch / "ccache")
    wb = [str(clone / "workbook")]
    steps = []
    started = datetime.datetime.now()

    # -- the student
    timed("first status", wb + ["status"], clone, steps, env)
    first = chapters(clone)[0]
    exercise = next(e for e in first.exercises if e.name == "exact_solution") \
        if first.exercise("exact_solution") else first.exercises[0]
    shutil.copyfile(clone / "solutions" / first.name / exercise.file,
                    clone / "chapters" / first.name / exercise.file)
    timed("first check (builds chapter 1)", wb + ["check", first.number], clone, steps, env,
          note=f"{exercise.file} written")
    timed("student figure (first)", wb + ["figures", "--student", "--only", FIGURE], clone,
          steps, env, note="builds figures_student")
    path = clone / "chapters" / first.name / exercise.file
    path.write_text(path.read_text() + "\n// edited\n")
    timed("check after a second edit", wb + ["check", first.number], clone, steps, env)
    path.write_text(path.read_text() + "// edited again\n")
    timed("student figure (after an edit)", wb + ["figures", "--student", "--only", FIGURE],
          clone, steps, env)

    # -- the instructor
    subs = scratch / "submissions"
    shutil.rmtree(subs, ignore_errors=True)
    subs.mkdir()
    n = make_submissions(clone, subs, args.submissions)
    one = subs / "s00_reference"
    out = scratch / "out"
    out.mkdir(exist_ok=True)
    timed("grade cold", wb + ["grade", one, "--results", out / "cold.json"], clone, steps, env,
          note="a fresh grading build")
    cache = scratch / "grade-cache"
    shutil.rmtree(cache, ignore_errors=True)
    timed("grade: prepare the cache", wb + ["grade", "--prepare-only", "--cache", cache], clone,
          steps, env, note="once per machine (Gradescope: setup.sh)")
    timed("grade cached", wb + ["grade", one, "--results", out / "cached.json", "--cache", cache],
          clone, steps, env)
    timed("grade-all per submission", wb + ["grade-all", subs, "--gradebook", out / "grades.csv",
                                            "--cache", cache, "-j", "2"],
          clone, steps, env, note=f"{n} submissions, -j 2", per=n)
    if args.with_test:
        shutil.rmtree(clone / "build", ignore_errors=True)
        timed("test (fresh build folder)", wb + ["test"], clone, steps, dict(env, CI="true"))
    table = write_table(steps, commit, started, args)
    say("\n" + table)
    if not args.keep:
        shutil.rmtree(scratch, ignore_errors=True)
    return 0 if all(s.ok for s in steps) else 1


def fmt(seconds):
    return f"{seconds:.0f} s" if seconds >= 20 else f"{seconds:.1f} s"


def write_table(steps, commit, started, args):
    cores = os.cpu_count()
    lines = [f"Measured by `./workbook bench --first-hour"
             + (" --cold-ccache" if args.cold_ccache else "") + (" --with-test" if args.with_test else "")
             + f"` on commit {commit}, {started:%Y-%m-%d %H:%M}, {cores} cores"
             + (", an empty compiler cache" if args.cold_ccache else "") + ".", "",
             "| step | wall | CPU | load before | goal | |", "|---|---:|---:|---:|---:|---|"]
    for s in steps:
        goal = GOALS.get(s.name)
        verdict = ("" if goal is None else ("met" if s.seconds <= goal else "not met")) \
            if s.ok else "FAILED"
        lines.append(f"| {s.name}{' (' + s.note + ')' if s.note else ''} | {fmt(s.seconds)} | "
                     f"{fmt(s.cpu)} | {s.load:.2f} | {('<= ' + str(goal) + ' s') if goal else ''} | "
                     f"{verdict} |")
    table = "\n".join(lines) + "\n"
    out = Path(args.out or ROOT / "bench" / "out").resolve()
    out.mkdir(parents=True, exist_ok=True)
    (out / "first_hour.md").write_text(table)
    if args.readme:
        readme = ROOT / "bench" / "README.md"
        text = readme.read_text() if readme.is_file() else ""
        block = f"{README_START}\n{table}{README_END}"
        if README_START in text and README_END in text:
            head, rest = text.split(README_START, 1)
            text = head + block + rest.split(README_END, 1)[1]
        else:
            text = text.rstrip() + ("\n\n" if text else "") + "## The first hour\n\n" + block + "\n"
        readme.write_text(text)
        say(f"wrote the table into {readme}")
    return table


def register_options(p):
    p.add_argument("--first-hour", action="store_true",
                   help="clone into /tmp and time a student's first hour and the grading "
                        "(first status, check after an edit, a student figure, grade, grade-all)")
    p.add_argument("--scratch", metavar="DIR", help="--first-hour: the scratch folder (default: "
                   "a new one under /tmp, removed afterwards unless --keep)")
    p.add_argument("--keep", action="store_true", help="--first-hour: keep the scratch folder")
    p.add_argument("--submissions", type=int, default=20,
                   help="--first-hour: generated submissions for grade-all (default 20)")
    p.add_argument("--cold-ccache", action="store_true",
                   help="--first-hour: an empty compiler cache (a machine that never built it)")
    p.add_argument("--with-test", action="store_true",
                   help="--first-hour: also time ./workbook test in the clone (CI=true)")
    p.add_argument("--readme", action="store_true",
                   help="--first-hour: write the table into bench/README.md")
