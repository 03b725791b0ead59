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
                              bool(x.get("optional", False)))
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


# ---------------------------------------------------------------- packages

def package_list(*names):
    """Debian packages named in tools/packages/NAME.txt (missing lists are empty)."""
    out = []
    for name in names:
        path = ROOT / "tools" / "packages" / f"{name}.txt"
        if path.is_file():
            for line in path.read_text().splitlines():
                line = line.split("#", 1)[0].strip()
                if line:
                    out.append(line)
    return out


def missing_packages(packages):
    if not shutil.which("dpkg-query"):
        return []
    result = subprocess.run(["dpkg-query", "-W", "-f=${Package} ${db:Status-Status}\n", *packages],
                            capture_output=True, text=True)
    installed = {line.split()[0].split(":")[0] for line in result.stdout.splitlines()
                 if line.endswith(" installed")}
    return [p for p in packages if p not in installed]


def ensure_packages(packages):
    """Installs the missing Debian packages (as root), or says the exact command to run."""
    missing = missing_packages(packages)
    if not missing:
        return
    command = ["apt-get", "install", "-y", "--no-install-recommends", *missing]
    if os.geteuid() != 0:
        raise WorkbookError("missing Debian packages: " + " ".join(missing) +
                            "\nInstall them with:\n  sudo apt-get update && sudo " + " ".join(command))
    say("installing " + " ".join(missing) + " ...")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(["apt-get", "update", "-qq"], check=True, env=env)
    subprocess.run(command, check=True, env=env, stdout=subprocess.DEVNULL)


# ---------------------------------------------------------------- build

def cmake_configure(build_dir=DEFAULT_BUILD, options=None):
    build_dir = Path(build_dir)
    generator = ["-G", "Ninja"] if shutil.which("ninja") else []
    werror = "ON" if os.environ.get("CI", "").lower() in ("1", "true", "yes") else "OFF"
    cache = build_dir / "CMakeCache.txt"
    args = ["cmake", "-S", str(ROOT), "-B", str(build_dir), f"-DWB_WERROR={werror}"]
    if not cache.exists():
        args += generator
    for key, value in (options or {}).items():
        args.append(f"-D{key}={value}")
    run_quiet(args, "configuring the build (cmake)")


def cmake_build(build_dir=DEFAULT_BUILD, targets=None, options=None, keep_going=False):
    """Configures if needed and builds `targets` (all when None). Raises with the log on error."""
    cmake_configure(build_dir, options)
    jobs = str(os.cpu_count() or 2)
    args = ["cmake", "--build", str(build_dir), "-j", jobs]
    if targets:
        args += ["--target", *targets]
    if keep_going:
        args += ["--", "-k", "0"] if (Path(build_dir) / "build.ninja").exists() else ["--", "-k"]
    run_quiet(args, "building " + (" ".join(targets) if targets else "everything"))


def run_quiet(args, what):
    say(f"  {what} ...")
    result = subprocess.run(args, capture_output=True, text=True)
    if result.returncode != 0:
        log = (result.stdout + result.stderr).strip().splitlines()
        raise WorkbookError(f"{what} failed:\n" + "\n".join(log[-60:]))
    return result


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


def draw_gnuplot(gp, png, svg, variables, size="1200,700"):
    """Runs gnuplot script `gp` twice, into `png` and `svg` (the terminals plots/ uses), with
    `variables` (name: gnuplot expression) set first. Raises unless the PNG was drawn."""
    for f in (png, svg):
        if Path(f).exists():
            Path(f).unlink()
    commands = []
    for terminal, path in ((f"pngcairo size {size} enhanced font 'DejaVu Sans,12'", png),
                           (f"svg size {size} dynamic enhanced font 'DejaVu Sans,12' "
                            "background rgb 'white'", svg)):
        commands.append("reset")
        commands += [f"{k} = {v}" for k, v in variables.items()]
        commands += [f"set terminal {terminal}", f"set output {gnuplot_quote(path)}",
                     f"load {gnuplot_quote(gp)}", "unset output"]
    proc = subprocess.run(["gnuplot"], input="\n".join(commands) + "\n", capture_output=True,
                          text=True)
    if proc.returncode != 0 or not Path(png).is_file() or Path(png).stat().st_size == 0:
        raise WorkbookError(f"gnuplot could not draw {png} from {Path(gp).name}:\n"
                            f"{proc.stderr.strip()}")
