"""`gradescope OUT.zip`: the Gradescope autograder package, and `classroom`: the GitHub
Classroom workflow that runs the public tests, one step per chapter."""
import os
import stat
import zipfile
from pathlib import Path

from .common import ROOT, WorkbookError, chapters, say, select_chapters
from .grading.grade import DEFAULT_TIMEOUT
from .runner import tests_from_source

# What the autograder needs of the instructor tree: the build, the reference, every graded
# test (hidden ones too), the tools. Not: git, build folders, mutants, the grader's own tests,
# the demo, the benchmarks, drawn figures.
ZIP_SKIP_TOP = {".git", ".github", ".ci", "demo", "bench", "sim", "apps"}  # sim/: the benchmarks' simulator; apps/: simulate
ZIP_SKIP = {"tests/mutants", "tests/tools", "tests/given", "tests/sim", "plots/out", "bench/out"}

SETUP = """#!/usr/bin/env bash
# Gradescope runs this once, as root, while it builds the autograder image; this zip is
# unpacked in /autograder/source. It installs the packages the workbook builds with and builds
# the reference side of the grading build once, so that grading a submission only compiles
# the student's own files.
set -euo pipefail
cd /autograder/source
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends python3 \
  $(sed 's/#.*//' tools/packages/base.txt tools/packages/grader.txt)
chmod 755 workbook run_autograder
./workbook grade --prepare-only --cache /autograder/wb-cache {options}
chmod 700 /autograder/source /autograder/wb-cache
"""

RUN = """#!/usr/bin/env bash
# Gradescope runs this for every submission, as root, in a fresh container:
#   /autograder/source       this zip, unpacked (the instructor tree: never readable by tests)
#   /autograder/submission   what the student uploaded (files, a folder, or a GitHub repo)
#   /autograder/results/results.json   what Gradescope reads
# To try it by hand, lay out the same folders under DIR and run AUTOGRADER=DIR ./run_autograder
set -uo pipefail
base="${{AUTOGRADER:-/autograder}}"
results="$base/results/results.json"
mkdir -p "$base/results"
# A valid results.json from the first second on, whatever happens next.
cat > "$results" <<'JSON'
{{"score": 0, "output": "The grader did not finish. This is not a problem of your code: please tell your instructor.", "tests": [{{"name": "grader", "score": 0, "max_score": 0, "status": "failed", "output": "The grader did not finish.", "visibility": "visible"}}]}}
JSON
# The student's code runs as another user: make sure it cannot read the instructor tree.
chmod 700 "$base/source" "$base/submission"
cd "$base/source"
./workbook grade "$base/submission" --results "$results" \\
  --cache "${{WB_GRADER_CACHE:-$base/wb-cache}}" {options} "$@"
"""


def register(sub):
    p = sub.add_parser("gradescope", help="build the Gradescope autograder zip (setup.sh, "
                       "run_autograder, the instructor tree with hidden tests)")
    p.add_argument("zip", help="the zip to write, e.g. autograder.zip")
    p.add_argument("--chapters", nargs="+", metavar="NN",
                   help="grade only these chapters (an assignment per chapter); default: all")
    p.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT, help="seconds per test")
    p.set_defaults(func=run_gradescope)
    p = sub.add_parser("classroom", help="write the GitHub Classroom workflow (public tests, "
                       "one step per chapter)")
    p.add_argument("file", nargs="?", default=str(ROOT / ".github" / "workflows" / "classroom.yml"))
    p.set_defaults(func=run_classroom)


def skipped(rel):
    parts = rel.parts
    return (parts[0] in ZIP_SKIP_TOP or parts[0].startswith("build") or
            any("/".join(parts[:i]) in ZIP_SKIP for i in range(1, len(parts) + 1)) or
            "__pycache__" in parts or "node_modules" in parts or rel.suffix == ".pyc")


def _add(z, name, data, executable=False):
    info = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
    info.external_attr = ((0o755 if executable else 0o644) | stat.S_IFREG) << 16
    info.compress_type = zipfile.ZIP_DEFLATED
    z.writestr(info, data)


def run_gradescope(args):
    chosen = select_chapters(args.chapters or [])
    if not chosen:
        raise WorkbookError("there is no chapter to grade (no chapters/NN_name/exercises.json)")
    options = f"--timeout {args.timeout:g}"
    if args.chapters:
        options += " --chapters " + " ".join(ch.number for ch in chosen)
    out = Path(args.zip).resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    count = 0
    with zipfile.ZipFile(out, "w") as z:
        _add(z, "setup.sh", SETUP.format(options=options), executable=True)
        _add(z, "run_autograder", RUN.format(options=options), executable=True)
        for folder, dirs, files in os.walk(ROOT):
            rel_folder = Path(folder).relative_to(ROOT)
            dirs[:] = sorted(d for d in dirs if not skipped(rel_folder / d)
                             and not os.path.islink(os.path.join(folder, d)))
            for name in sorted(files):
                rel = rel_folder / name
                path = Path(folder) / name
                if skipped(rel) or path.is_symlink() or path.resolve() == out:
                    continue
                _add(z, str(rel), path.read_bytes(), executable=os.access(path, os.X_OK))
                count += 1
    points = {ch.name: sum(t.points for t in tests_from_source(ch)) for ch in chosen}
    say(f"wrote {out}: setup.sh, run_autograder and {count} files of the instructor tree")
    for ch in chosen:
        say(f"  {ch.name:<22} {points[ch.name]:>4} points (hidden tests included)")
    say(f"  total {sum(points.values())} points: set the Gradescope assignment's autograder "
        "points to this.\nUpload the zip as a 'zip file upload' autograder (Ubuntu base "
        "image); setup.sh installs the packages and builds the reference once.")
    return 0


# ---------------------------------------------------------------- GitHub Classroom

def classroom_workflow(chosen):
    steps, runners, env = [], [], []
    for ch in chosen:
        public = sum(t.points for t in tests_from_source(ch) if not t.hidden)
        sid = f"ch{ch.number}"
        runners.append(sid)
        env.append(f"        {sid.upper()}_RESULTS: \"${{{{steps.{sid}.outputs.result}}}}\"")
        steps.append(f"""    - name: {ch.name}
      id: {sid}
      uses: education/autograding-command-grader@v1
      with:
        test-name: {ch.name}
        command: ./workbook check {ch.number}
        timeout: 15
        max-score: {public}""")
    return f"""# GitHub Classroom: the public tests, one step per chapter (a step scores its chapter's
# points when `./workbook check NN` passes). Written by `./workbook classroom`; `./workbook
# release` writes a fresh one into the handout, so new chapters are covered automatically.
name: Autograding Tests
'on':
- push
- repository_dispatch
permissions:
  checks: write
  actions: read
  contents: read
jobs:
  run-autograding-tests:
    runs-on: ubuntu-latest
    if: github.actor != 'github-classroom[bot]'
    steps:
    - name: Checkout code
      uses: actions/checkout@v4
    - name: Install the packages the workbook builds with
      run: sudo apt-get update && sudo apt-get install -y --no-install-recommends $(sed 's/#.*//' tools/packages/base.txt)
{chr(10).join(steps)}
    - name: Autograding Reporter
      uses: education/autograding-grading-reporter@v1
      env:
{chr(10).join(env)}
      with:
        runners: {','.join(runners)}
"""


def run_classroom(args):
    path = Path(args.file)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(classroom_workflow(chapters()))
    say(f"wrote {path} ({len(chapters())} chapters)")
    return 0
