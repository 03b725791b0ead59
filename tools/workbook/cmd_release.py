"""`release DIR`: the student handout, and its self-check.

The handout holds the chapters (text, contracts, skeletons, given code, exercise data), the
public tests and their support, the figure programs, the data, a student README, the
GitHub Classroom workflow and the workbook command with the student's subcommands. It leaves
out solutions/, tests/hidden/, tests/mutants/, the tests of the given code and of the tools,
the grader and the instructor's subcommands, bench/, demo/, .git and build folders.

It then checks itself: no reference function body and no copy of a reference, hidden-test
or mutant file appears anywhere in DIR, no hint in exercises.json (at any hint level) holds a
line of the reference or a reference function body (a hint points at the equation, the
quantity, the trap: never at the code), and, in DIR, `./workbook status` and `./workbook check`
build and run with every test failing as "not implemented" and nothing crashing."""
import hashlib
import json
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from .common import ROOT, WorkbookError, chapters, say, select_chapters

INSTRUCTOR_MODULES = {"cmd_grade.py", "cmd_gradescope.py", "cmd_release.py", "cmd_verify.py",
                      "cmd_test.py", "cmd_sanitize.py",
                      "cmd_demo.py", "cmd_bench.py"}  # demo/ and bench/ are not in the handout
# Lines of the kept README sections that the handout leaves out. A matched line goes alone, so
# in a wrapped paragraph it takes half a sentence with it: the kept sections of README.md keep
# these words out of their paragraphs (the student README once read "records what it observed,
# and `looks like ...`", its middle line dropped for naming the mutants).
DROP_README_LINES = re.compile(r"solutions/|mutants|tests/given|CONTRIBUTING|\./workbook test\b|"
                               r"\./workbook verify|\bverify\b.*tests tell")


def register(sub):
    p = sub.add_parser("release", help="write the student handout into DIR (no solutions, "
                       "hidden tests, mutants or grader) and check that nothing leaked")
    p.add_argument("dir", help="the folder to write (must not exist, or be empty)")
    p.add_argument("--chapters", nargs="+", metavar="NN",
                   help="release only these chapters (e.g. the first three of the term)")
    p.add_argument("--no-build-check", action="store_true",
                   help="skip building the handout and running check/status in it")
    p.add_argument("--build-dir", help="where the self-check builds the handout (default: a "
                   "temporary folder, removed afterwards)")
    p.add_argument("--force", action="store_true", help="replace DIR if it exists")
    p.add_argument("--hints", type=int, metavar="N",
                   help="keep only the first N hints of each exercise (the last hint of many "
                        "exercises is nearly the solution; 0 removes every hint; default: all)")
    p.set_defaults(func=run)


# ---------------------------------------------------------------- writing

def copy_tree(src, dst, keep=lambda rel: True):
    for folder, dirs, files in os.walk(src):
        rel_folder = Path(folder).relative_to(src)
        dirs[:] = [d for d in dirs if d not in ("__pycache__", "out", "node_modules")
                   and not d.startswith(".") and keep(rel_folder / d)]
        for name in files:
            rel = rel_folder / name
            if name.endswith(".pyc") or os.path.islink(Path(folder) / name) or not keep(rel):
                continue
            (dst / rel_folder).mkdir(parents=True, exist_ok=True)
            shutil.copy2(Path(folder) / name, dst / rel)


KEEP_README_SECTIONS = ("the chapters", "for students", "figures", "source")


def student_readme(text):
    """The top-level README for students: its title and first paragraph, the chapters, the
    student's guide, the figures and the source, then what is particular to the handout."""
    parts = re.split(r"(?m)^(?=## )", text)
    preamble = parts[0].strip().split("\n\n")
    kept = preamble[:2] + ["""On a fresh Debian machine, `./workbook check 01` installs what is missing (when run as
root; otherwise it prints the exact `apt-get install` line to run), builds, and runs chapter
1's tests on your code. The package lists are in `tools/packages/`."""]
    for part in parts[1:]:
        heading = part.splitlines()[0][3:].strip().lower()
        if heading in KEEP_README_SECTIONS:
            kept.append("\n".join(l for l in part.splitlines()
                                   if not DROP_README_LINES.search(l)).strip())
    kept.append("""## In this handout

```sh
./workbook hint 01           # the next hint for the exercise you are on (one more per call)
./workbook watch 01          # re-run chapter 1's tests every time you save a file
```

This handout has no reference solution, so here the earlier chapters that a chapter's tests
call are your own code (as "For students" says: finish the chapters in order); when your work
is graded they are the reference, and a few more tests than these are run. The figures, too,
are drawn from your code.

```
workbook            the command line (bash bootstrap, then tools/wb.py)
chapters/NN_name/   chapter text, contract header(s), your exercise files, exercises.json
chapters/common/    given code: types, argument checks, errors
tests/NN_name/      the tests of each chapter; tests/support/ holds their helpers
plots/              figure programs and gnuplot scripts
apps/simulate/      ./workbook simulate SCENE.json: your own scene (data/scenes/ has examples)
```""")
    return "\n\n".join(kept).rstrip() + "\n"


def keep_hints(out, chosen, n):
    """Cuts every exercise's hints to the first n in the handout's exercises.json files."""
    for ch in chosen:
        path = out / "chapters" / ch.name / "exercises.json"
        data = json.loads(path.read_text())
        for e in data.get("exercises", []):
            e["hints"] = e.get("hints", [])[:n]
        path.write_text(json.dumps(data, indent=2, ensure_ascii=False) + "\n")


def write_handout(out, chosen):
    names = {ch.name for ch in chosen}
    numbers = {ch.number for ch in chosen}
    for name in ("CMakeLists.txt", "workbook", ".gitignore"):
        if (ROOT / name).exists():
            shutil.copy2(ROOT / name, out / name)
    (out / "README.md").write_text(student_readme((ROOT / "README.md").read_text()))
    copy_tree(ROOT / "chapters", out / "chapters",   # skeleton.sha256: status's not-started rows
              lambda rel: rel.parts[0] in ("common", "skeleton.sha256") or rel.parts[0] in names)
    copy_tree(ROOT / "tests", out / "tests",
              lambda rel: rel.parts[0] == "support" or rel.parts[0] in names)
    copy_tree(ROOT / "plots", out / "plots",
              lambda rel: not re.match(r"\d\d_", rel.parts[0]) or rel.parts[0][:2] in numbers)
    for folder in ("data", "apps"):   # the meshes and scenes; ./workbook simulate's program
        if (ROOT / folder).is_dir():
            copy_tree(ROOT / folder, out / folder)
    # Not the grader: its modules, nor its package list (bubblewrap, for grade and test).
    copy_tree(ROOT / "tools", out / "tools",
              lambda rel: not (rel.parts[:2] == ("workbook", "grading")
                               or rel.parts == ("packages", "grader.txt")
                               or rel.parts == ("workbook", "repair", "evaluate.py")  # verify's
                               or (rel.parts[0] == "workbook" and len(rel.parts) == 2
                                   and rel.parts[1] in INSTRUCTOR_MODULES)))
    cli = out / "tools" / "workbook" / "cli.py"
    if cli.exists():   # the help text should not promise the instructor's commands
        cli.write_text("\n".join(l for l in cli.read_text().splitlines()
                                 if not l.startswith("Instructors:")) + "\n")
    from .cmd_gradescope import classroom_workflow
    workflow = out / ".github" / "workflows" / "classroom.yml"
    workflow.parent.mkdir(parents=True)
    workflow.write_text(classroom_workflow(chosen))


# ---------------------------------------------------------------- leak check

def strip_comments(text):
    return re.sub(r"//[^\n]*|/\*.*?\*/", "", text, flags=re.S)


def squeeze(text):
    return re.sub(r"\s+", "", text)


def function_bodies(source):
    """The bodies ({...}) of the functions defined in a C++ file, whitespace removed."""
    text = strip_comments(source)
    bodies = []
    for m in re.finditer(r"\)\s*(?:const\s*)?(?:noexcept\s*)?\{", text):
        depth, i = 0, m.end() - 1
        for j in range(i, len(text)):
            depth += {"{": 1, "}": -1}.get(text[j], 0)
            if depth == 0:
                body = squeeze(text[i + 1:j])
                if len(body) >= 8 and body not in ("WB_NOT_IMPLEMENTED();",):
                    bodies.append(body)
                break
    return bodies


# A reference line shorter than this (whitespace removed) is too generic to be a leak: "}",
# "return M;", "namespace wb {".
MIN_REFERENCE_LINE = 12


def reference_lines(root=ROOT):
    """{line without whitespace: (file, line as written)} for every code line of the reference
    (comments and preprocessor lines left out) of at least MIN_REFERENCE_LINE characters."""
    lines = {}
    for p in sorted((root / "solutions").rglob("*.cpp")):
        for line in strip_comments(p.read_text()).splitlines():
            code = line.strip()
            flat = squeeze(code)
            if not code.startswith("#") and len(flat) >= MIN_REFERENCE_LINE:
                lines.setdefault(flat, (p.relative_to(root), code))
    return lines


def hint_leaks(out, lines, bodies):
    """Problems for every hint, at every level, of the handout's exercises.json files that holds
    a reference line or a reference function body (whitespace ignored)."""
    problems = []
    for path in sorted(out.glob("chapters/*/exercises.json")):
        rel = path.relative_to(out)
        try:
            exercises = json.loads(path.read_text()).get("exercises", [])
        except ValueError as e:
            problems.append(f"{rel} is not valid JSON ({e})")
            continue
        for e in exercises:
            for level, hint in enumerate(e.get("hints", []), 1):
                flat = squeeze(hint)
                where = f"{rel}: hint {level} of {e.get('name', '?')}"
                for line, (origin, code) in lines.items():
                    if line in flat:
                        problems.append(f"{where} contains the reference line `{code}` ({origin})")
                for body, origin in bodies.items():
                    if body in flat and body not in lines:
                        problems.append(f"{where} contains the body of a reference function "
                                        f"({origin})")
    return problems


def leak_check(out):
    """([problems], [notes]) for the handout in `out`."""
    problems, notes = [], []
    for rel in ("solutions", "tests/hidden", "tests/mutants", "tests/tools",
                "tools/workbook/grading", "tools/workbook/repair/evaluate.py", *[f"tools/workbook/{m}" for m in INSTRUCTOR_MODULES]):
        if (out / rel).exists():
            problems.append(f"{rel} is in the handout")
    secret_files = [p for d in ("solutions", "tests/hidden", "tests/mutants")
                    for p in (ROOT / d).rglob("*") if p.is_file()]
    secret_hashes = {hashlib.sha256(p.read_bytes()).hexdigest(): p for p in secret_files}
    bodies = {}
    for p in (ROOT / "solutions").rglob("*.cpp"):
        for b in function_bodies(p.read_text()):
            bodies[b] = p.relative_to(ROOT)
    hidden_names = set()
    for p in (ROOT / "tests" / "hidden").rglob("*.cpp"):
        for m in re.finditer(r"WB_TEST\s*\(\s*(\w+)\s*,\s*(\w+)", p.read_text()):
            hidden_names.add(f"{m[1]}.{m[2]}")
            hidden_names.add(m[2])
    for path in sorted(out.rglob("*")):
        if not path.is_file():
            continue
        rel = path.relative_to(out)
        data = path.read_bytes()
        if hashlib.sha256(data).hexdigest() in secret_hashes:
            problems.append(f"{rel} is a copy of {secret_hashes[hashlib.sha256(data).hexdigest()].relative_to(ROOT)}")
            continue
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            continue
        flat = squeeze(strip_comments(text) if path.suffix in (".cpp", ".h") else text)
        if path.name != "exercises.json":  # its hints are checked line by line below
            for body, origin in bodies.items():
                if body in flat:
                    problems.append(f"{rel} contains the body of a reference function ({origin})")
        words = set(re.findall(r"\w+(?:\.\w+)?", text))
        for name in sorted(hidden_names & words):
            if len(name) > 12:
                problems.append(f"{rel} names the hidden test {name}")
    problems += hint_leaks(out, reference_lines(), bodies)
    return problems, notes


# ---------------------------------------------------------------- self-check

def self_check(out, build_dir=None):
    """Builds the handout and runs status and check in it (as a student would)."""
    problems = []
    with tempfile.TemporaryDirectory(prefix="wb-handout-build-") as tmp:
        build = build_dir or tmp
        env = {k: v for k, v in os.environ.items() if k != "CI"}
        report = Path(tmp) / "check.json"
        for cmd in (["status"], ["check", "--json", str(report)]):
            say(f"  in the handout: ./workbook {' '.join(cmd[:1])} ...")
            proc = subprocess.run([str(out / "workbook"), *cmd, "--build-dir", str(build)],
                                  cwd=out, capture_output=True, text=True, env=env)
            text = proc.stdout + proc.stderr
            expected = 0 if cmd[0] == "status" else 1
            if proc.returncode != expected or "Traceback" in text:
                problems.append(f"`./workbook {cmd[0]}` in the handout exited "
                                f"{proc.returncode} (expected {expected}):\n{text[-3000:]}")
        if report.is_file():
            data = json.loads(report.read_text())
            for ch in data["chapters"]:
                if ch["compile_error"]:
                    problems.append(f"{ch['chapter']} does not compile in the handout:\n"
                                    f"{ch['compile_error'][-2000:]}")
                bad = [t for t in ch["tests"] if t["status"] != "not_implemented"]
                for t in bad:
                    problems.append(f"{ch['chapter']} {t['name']}: {t['status']} on the skeleton "
                                    "(expected: not implemented)")
                if not ch["tests"]:
                    problems.append(f"{ch['chapter']} has no tests in the handout")
        elif not problems:
            problems.append("`./workbook check --json` wrote no report")
    return problems


def run(args):
    chosen = select_chapters(args.chapters or [])
    if not chosen:
        raise WorkbookError("there is no chapter to release (no chapters/NN_name/exercises.json)")
    if not (ROOT / "solutions").is_dir():
        raise WorkbookError("this is already a handout (no solutions/): release from the "
                            "instructor's tree")
    out = Path(args.dir).resolve()
    if out == ROOT or ROOT in out.parents and not str(out.relative_to(ROOT)).startswith("build"):
        raise WorkbookError(f"{out} is inside the instructor tree; write the handout elsewhere")
    if out.exists() and any(out.iterdir()):
        if not args.force:
            raise WorkbookError(f"{out} exists and is not empty; choose a new folder or use --force")
        shutil.rmtree(out)
    out.mkdir(parents=True, exist_ok=True)
    write_handout(out, chosen)
    if args.hints is not None:
        if args.hints < 0:
            raise WorkbookError("--hints must be 0 or more")
        keep_hints(out, chosen, args.hints)
        say(f"kept the first {args.hints} hint(s) of each exercise")
    count = sum(1 for p in out.rglob("*") if p.is_file())
    say(f"wrote the handout of {len(chosen)} chapter(s) into {out} ({count} files)")
    problems, notes = leak_check(out)
    for n in notes:
        say(f"  note: {n}")
    if not problems and not args.no_build_check:
        problems += self_check(out, args.build_dir and str(Path(args.build_dir).resolve()))
    if problems:
        for p in problems:
            say(f"  PROBLEM: {p}")
        raise WorkbookError(f"the handout in {out} is not fit to hand out ({len(problems)} "
                            "problem(s) above); fix them before sharing it")
    say("checked: no reference body, hidden test or mutant in it, no reference line in a hint"
        + ("" if args.no_build_check else "; it builds, and status and check run in it "
           "(every test 'not implemented', nothing crashed)"))
    return 0
