"""Paths, chapters, Debian packages and the CMake build shared by every subcommand."""
import json
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_BUILD = ROOT / "build"


class WorkbookError(Exception):
    """An error the user can act on; printed without a traceback."""


def say(*parts):
    print(*parts, flush=True)


# ---------------------------------------------------------------- chapters

@dataclass
class Exercise:
    name: str
    file: str
    equation: str = ""
    hints: list = field(default_factory=list)
    optional: bool = False   # a bonus exercise: graded, but never "the next one to do"
    repair_rules: list = field(default_factory=list)   # the repair search's rules of its own
    figure: str = ""         # the figure drawn from this exercise (figures --list), if any
    may_ignore: list = field(default_factory=list)   # parameters a right answer needs not read


@dataclass
class Chapter:
    name: str          # "01_spring_1d"
    title: str
    exercises: list

    @property
    def number(self):
        return self.name[:2]

    @property
    def folder(self):
        return ROOT / "chapters" / self.name

    def exercise(self, name):
        return next((e for e in self.exercises if e.name == name), None)


def chapters(root=ROOT):
    """Every chapter that has an exercises.json, in order."""
    found = []
    for folder in sorted((Path(root) / "chapters").glob("[0-9][0-9]_*")):
        data_file = folder / "exercises.json"
        if not data_file.is_file():
            continue
        try:
            data = json.loads(data_file.read_text())
        except json.JSONDecodeError as e:
            raise WorkbookError(f"{data_file} is not valid JSON: {e}")
        exercises = [Exercise(x["name"], x["file"], x.get("equation", ""), x.get("hints", []),
                              bool(x.get("optional", False)), x.get("repair_rules", []),
                              x.get("figure", ""), x.get("may_ignore", []))
                     for x in data.get("exercises", [])]
        found.append(Chapter(folder.name, data.get("title", folder.name), exercises))
    return found


def find_chapter(text, root=ROOT):
    """'1', '01', '01_spring_1d' or 'spring_1d' -> the Chapter; a clear error otherwise."""
    all_chapters = chapters(root)
    key = text.strip().lower()
    for ch in all_chapters:
        if key in (ch.name, ch.number, ch.name[3:]) or (key.isdigit() and int(key) == int(ch.number)):
            return ch
    listing = ", ".join(ch.name for ch in all_chapters)
    raise WorkbookError(f"no chapter '{text}'. The chapters are: {listing}")


def select_chapters(texts, root=ROOT):
    return [find_chapter(t, root) for t in texts] if texts else chapters(root)


# ---------------------------------------------------------------- build

_configured = set()   # (build folder, options) this process has configured or found configured


def cache_values(build_dir):
    """{variable: value} of a build folder's CMakeCache.txt ({} if it has none)."""
    values = {}
    cache = Path(build_dir) / "CMakeCache.txt"
    if cache.is_file():
        for line in cache.read_text(errors="replace").splitlines():
            if line and line[0] not in "#/" and "=" in line and ":" in line.split("=", 1)[0]:
                key, value = line.split("=", 1)
                values[key.split(":", 1)[0]] = value
    return values


def cmake_configure(build_dir=DEFAULT_BUILD, options=None):
    """Configures a build folder once. A folder already configured with these options is left
    alone: its build.ninja re-runs CMake by itself whenever a CMakeLists.txt or a globbed folder
    changes, so configuring again before every build only costs time (seconds each)."""
    build_dir = Path(build_dir)
    wanted = {"WB_WERROR": "ON" if is_ci() else "OFF", **{k: str(v) for k, v in (options or {}).items()}}
    key = (str(build_dir.resolve()), tuple(sorted(wanted.items())))
    if key in _configured:
        return
    cached = cache_values(build_dir)
    generated = (build_dir / "build.ninja").is_file() or (build_dir / "Makefile").is_file()
    if generated and all(cached.get(k) == v for k, v in wanted.items()):
        _configured.add(key)
        return
    args = ["cmake", "-S", str(ROOT), "-B", str(build_dir)]
    if not cached and shutil.which("ninja"):
        args += ["-G", "Ninja"]
    args += [f"-D{k}={v}" for k, v in wanted.items()]
    run_quiet(args, f"configuring the build in {build_dir} (cmake)")
    _configured.add(key)


def sanitizer_options(chapter_filter=""):
    """The CMake options of the sanitizer build (ASan + UBSan), one place for `sanitize` and for
    check's re-run of a crashed test, which share its folder: -O1 -g1 gives line numbers in the
    reports at less cost than Release; warnings are the main build's business."""
    return {"WB_SANITIZE": "ON", "WB_MUTANTS": "OFF", "CMAKE_BUILD_TYPE": "Debug",
            "WB_WERROR": "OFF", "CMAKE_CXX_FLAGS_DEBUG": "-O1 -g1",
            "WB_CHAPTER_FILTER": chapter_filter}


def cmake_build(build_dir=DEFAULT_BUILD, targets=None, options=None, keep_going=False):
    """Configures if needed and builds `targets` (all when None), showing its progress.
    Raises with the log on error."""
    cmake_configure(build_dir, options)
    jobs = str(os.cpu_count() or 2)
    args = ["cmake", "--build", str(build_dir), "-j", jobs]
    if targets:
        args += ["--target", *targets]
    if keep_going:
        args += ["--", "-k", "0"] if (Path(build_dir) / "build.ninja").exists() else ["--", "-k"]
    what = "building " + (" ".join(targets) if len(targets or []) <= 3 else
                          f"{len(targets)} targets") if targets else "building everything"
    run_with_progress(args, what)


def run_quiet(args, what):
    say(f"  {what} ...")
    result = subprocess.run(args, capture_output=True, text=True)
    if result.returncode != 0:
        log = (result.stdout + result.stderr).strip().splitlines()
        raise WorkbookError(f"{what} failed:\n" + "\n".join(log[-60:]))
    return result


class Progress:
    """A build's progress from ninja's "[done/total]" lines: a bar redrawn in place on a
    terminal; without one (CI logs) a line when a minute has passed, and one at the end."""

    def __init__(self, what, stream=None, interval=60.0):
        import time
        self.what, self.stream, self.interval = what, stream or sys.stdout, interval
        self.tty = self.stream.isatty() and not is_ci()
        self.start = self.last = time.monotonic()
        self.done = self.total = 0
        self.drawn = False

    def _elapsed(self, now):
        seconds = int(now - self.start)
        return f"{seconds // 60}:{seconds % 60:02d}"

    def line(self, text):
        import re
        import time
        m = re.match(r"\[(\d+)/(\d+)\]", text)
        if not m:
            return
        self.done, self.total = int(m.group(1)), int(m.group(2))
        now = time.monotonic()
        if self.tty:
            width = 30
            filled = int(width * self.done / self.total) if self.total else 0
            self.stream.write(f"\r  [{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total}"
                              f" steps  {self._elapsed(now)}  ")
            self.stream.flush()
            self.drawn = True
        elif now - self.last >= self.interval:
            self.last = now
            say(f"  ... {self.done}/{self.total} build steps done ({self._elapsed(now)} elapsed)")

    def finish(self, ok):
        import time
        now = time.monotonic()
        if self.drawn:
            self.stream.write("\n")
            self.stream.flush()
        if self.total and (ok or not self.tty):
            say(f"  {self.what}: {self.done}/{self.total} steps in {self._elapsed(now)}"
                + ("" if ok else ", failed"))


def build_log(args, what, env=None):
    """Runs a build command with its progress shown (Progress); returns (exit code, log)."""
    say(f"  {what} ...")
    progress = Progress(what)
    log = []
    with subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          errors="replace", env=dict(env or os.environ, NINJA_STATUS="[%f/%t] ")) as proc:
        for text in proc.stdout:
            log.append(text.rstrip("\n"))
            progress.line(text)
    progress.finish(proc.returncode == 0)
    return proc.returncode, log


def without_progress(log):
    """A build log without the progress lines of the steps that worked and without the long
    compiler command lines (the FAILED: line names the file; the compiler's messages stay)."""
    return [l for l in log if not (l.startswith("[") and "/" in l.split("]")[0]
                                   and " -o " not in l and "FAILED" not in l)
            and not (" -o " in l and " -c " in l)]


def run_with_progress(args, what):
    """Runs a build command, showing its progress; raises WorkbookError with the end of the
    log (the compiler's messages) when it fails."""
    code, log = build_log(args, what)
    if code != 0:
        raise WorkbookError(f"{what} failed:\n" + "\n".join(without_progress(log)[-60:]))
    return "\n".join(log)


def exe(build_dir, name):
    for candidate in (Path(build_dir) / name, Path(build_dir) / "mutants" / name,
                      Path(build_dir) / "plots" / name):
        if candidate.is_file():
            return candidate
    raise WorkbookError(f"{name} was not built in {build_dir}")


def is_ci():
    return os.environ.get("CI", "").lower() in ("1", "true", "yes")


def write_json(path, data):
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text(json.dumps(data, indent=2) + "\n")


def stderr(*parts):
    print(*parts, file=sys.stderr, flush=True)


def gnuplot_quote(text):
    return "'" + str(text).replace("'", "''") + "'"


def draw_gnuplot(gp, png, svg, variables, size="1200,700", build_dir=DEFAULT_BUILD):
    """Draws gnuplot script `gp` into `png` and `svg` (one folder, one stem) with `variables`
    (name: gnuplot expression) set first, through the figures' own renderer (plots/figure.cpp,
    the program render_figure of the build folder, built if missing). Raises unless both were
    drawn."""
    png, svg = Path(png), Path(svg)
    if png.parent != svg.parent or png.stem != svg.stem:
        raise WorkbookError(f"draw_gnuplot: {png} and {svg} must share a folder and a name")
    try:
        program = exe(build_dir, "render_figure")
    except WorkbookError:  # (built only when missing: a build folder ctest is testing stays still)
        cmake_build(build_dir, targets=["render_figure"])
        program = exe(build_dir, "render_figure")
    width, height = size.split(",")
    proc = subprocess.run([str(program), str(gp), str(png.parent), png.stem, width, height]
                          + [f"{k}={v}" for k, v in variables.items()], capture_output=True, text=True)
    if proc.returncode != 0:
        raise WorkbookError(f"gnuplot could not draw {png} from {Path(gp).name}:\n"
                            f"{(proc.stdout + proc.stderr).strip()}")
