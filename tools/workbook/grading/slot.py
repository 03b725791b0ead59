"""A grading slot: a private copy of the instructor tree and its CMake build.

    slot/            0700 (0711 as root, so the sandbox uid can reach src/chapters)
      src/           the instructor tree without .git, tools, bench, demo, sim (the fast
                     simulator and its tests, only added by bench/), build folders, mutants
                     and the grader's own tests; as root only src/chapters and src/data are
                     readable by others
      build/         0700: configured for the graded chapters, -DWB_MUTANTS=OFF
      pch/           0755: a copy of the student's files' precompiled header (Eigen and the
                     standard library, and the given eigen_checks.h: checked), which the sandboxed
                     compile reads instead of the build's (the build stays closed to it)
      cc/            private temporary folders of the sandboxed compiles
      lock           flock'ed while a submission is being built here

The reference side (test_NN_reference: the tests, the test support, the reference of every
chapter; the student libraries' given code and precompiled header) is built once, as the
instructor. Then, per submission, the exercise files are restored to the skeleton, the
submission's files swapped in, and the test_NN_student of every attempted chapter built in one
ninja run that keeps going past a chapter that does not compile (its log split by chapter);
ninja recompiles only the files that changed. A slot may be kept between
runs (--cache DIR; the Gradescope image keeps one built by setup.sh): it is re-synchronised
with the instructor tree at the start of every run, so it is a cache and never a source of
truth.
"""
import contextlib
import fcntl
import hashlib
import json
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

from ..common import ROOT, WorkbookError, build_log, cache_values, without_progress
from .. import limits
from . import checks, sandbox

# sim/ and tests/sim/ belong to the benchmarks: only bench/CMakeLists.txt adds them, and the
# top-level CMakeLists.txt adds bench/ (and apps/, ./workbook simulate) only if it exists, so
# the graded build never needs them.
SKIP_TOP = {".git", ".github", ".ci", "tools", "bench", "demo", "sim", "apps", "__pycache__"}
SKIP_PATHS = {"tests/tools", "tests/mutants", "tests/given", "tests/sim", "plots/out",
              "bench/out"}
OPEN_TOP = {"chapters", "data"}     # what the sandboxed compile and the tests may read
# The precompiled header of the student's files (CMakeLists.txt), as CMake's Ninja generator
# makes it: the build's CMakeFiles/TARGET.dir/cmake_pch.hxx and its .gch beside it.
PCH_TARGET = "wb_pch_eigen_lenient"
# The one header of the workbook that header begins with: given code (Eigen's checks on, in the
# student's files), which the handout holds too.
EIGEN_CHECKS = "chapters/common/eigen_checks.h"


# The parts of the instructor tree a student may see (what the handout holds, `release`); the
# rest (solutions/, tests/hidden, tests/mutants, .git, sim/, bench/, demo/, build folders and
# anything unknown) is closed to other users by protect_tree().
PUBLIC_TOP = {"chapters", "tests", "plots", "data", "tools", "README.md", "CONTRIBUTING.md",
              "CMakeLists.txt", "workbook", ".gitignore", ".github", ".ci"}
SECRET_TESTS = ("hidden", "mutants")


def protect_tree(root, keep=(), also=()):
    """Removes every permission of "other" users (the sandbox's throw-away uids are such
    others: no group of theirs) from the secret parts of the instructor tree `root`. The
    owner's and the group's permissions are not touched, nothing else is changed, and nothing
    is restored afterwards (a restore would reopen the tree under a grader still running).
    Folders in `keep` (the grading slot, the folder of the test boxes) stay reachable: each
    folder on the way to one keeps only the right to pass (o=x), and its other entries are
    closed. So do other grading slots found in the build folders (another grader's --cache,
    e.g. the grader's own tests' in build/grader-cache). The folders in `also` (grade-all's
    submissions and results) are closed the same way. Returns the paths whose mode changed."""
    root = Path(root).resolve()
    keep = [Path(k).resolve() for k in keep]
    for pattern in ("build*/*/launcher/sandbox.py", "build*/*/*/launcher/sandbox.py"):
        keep += [found.parents[1] for found in root.glob(pattern)
                 if (found.parents[1] / "lock").is_file()]
    changed = []

    def set_other(path, bits):
        st = os.lstat(path)
        if stat.S_ISLNK(st.st_mode):
            return
        mode = stat.S_IMODE(st.st_mode)
        new = (mode & ~0o007) | bits
        if new != mode:
            os.chmod(path, new)
            changed.append(path)

    def close(path):
        inner = [k for k in keep if k == path or path in k.parents]
        if not inner:
            set_other(path, 0)
        elif path not in inner and path.is_dir() and not path.is_symlink():
            set_other(path, 0o001)
            for child in path.iterdir():
                close(child)
        # else: a kept folder itself (the slot sets its own modes)

    for path in also:
        if Path(path).exists():
            close(Path(path).resolve())
    for entry in sorted(root.iterdir()):
        if entry.name == "tests" and entry.is_dir() and not entry.is_symlink():
            for name in SECRET_TESTS:
                if (entry / name).exists():
                    close(entry / name)
        elif entry.name not in PUBLIC_TOP:
            close(entry)
    return changed


def _skipped(rel):
    parts = rel.parts
    if not parts:
        return False
    if parts[0] in SKIP_TOP or parts[0].startswith("build") or parts[0].startswith("."):
        return True
    return any("/".join(parts[:i]) in SKIP_PATHS for i in range(1, len(parts) + 1)) or \
        "__pycache__" in parts or "node_modules" in parts


def mirror(source, target):
    """Makes `target` hold exactly the files of `source` (minus the skipped ones). Files are
    rewritten only when their content differs, and get a fresh mtime, so that ninja rebuilds
    exactly what changed."""
    source, target = Path(source), Path(target)
    wanted = set()
    for folder, dirs, files in os.walk(source):
        rel_folder = Path(folder).relative_to(source)
        dirs[:] = sorted(d for d in dirs if not _skipped(rel_folder / d)
                         and not os.path.islink(os.path.join(folder, d)))
        (target / rel_folder).mkdir(parents=True, exist_ok=True)
        wanted.add(rel_folder)
        for name in files:
            rel = rel_folder / name
            if _skipped(rel) or os.path.islink(os.path.join(folder, name)):
                continue
            wanted.add(rel)
            write_if_changed(target / rel, (source / rel).read_bytes())
    for folder, dirs, files in os.walk(target, topdown=False):
        rel_folder = Path(folder).relative_to(target)
        for name in files:
            if rel_folder / name not in wanted:
                os.unlink(Path(folder) / name)
        if rel_folder not in wanted:
            shutil.rmtree(folder, ignore_errors=True)


def write_if_changed(path, data):
    path = Path(path)
    try:
        if path.read_bytes() == data:
            return False
    except OSError:
        pass
    if path.is_symlink():
        path.unlink()
    path.write_bytes(data)
    return True


def chapter_filter(chapters):
    return "^(" + "|".join(ch.name for ch in chapters) + ")$"


def clean_log(log, slot):
    """A build log as the student should read it: paths relative to the workbook, without
    ninja's progress lines and the long compiler command lines."""
    out = []
    for line in log.splitlines():
        if line.startswith("ninja: Entering directory") or (line.startswith("[") and "/" in line.split("]")[0]):
            continue
        if " -o " in line and (" -c " in line or " -MF " in line or "-Wl," in line):
            continue
        line = line.replace(str(slot.src) + "/", "").replace(str(slot.build) + "/", "build/")
        out.append(line)
    return "\n".join(out).strip()


# A ninja step of a chapter's student side: its objects (wb_NN_name_student.dir/...), its
# library (libwb_NN_name_student.a) and its test program (test_NN_name_student).
STUDENT_STEP = re.compile(r"\b(?:lib)?(?:wb|test)_(\d\d_\w+?)_student\b")
NINJA_STATUS = re.compile(r"^\[\d+/\d+\] ")


def split_log(log, names):
    """ninja's output of one run over several chapters, split by chapter. Without a terminal
    ninja prints each step when it ends: its status line ("[3/40] Building CXX object ..."),
    "FAILED: OUTPUTS" and the command if it failed, then all of its output. Returns
    ({name: [lines of its steps]}, {names with a failed step}, ([other lines], whether a step
    of no chapter failed))."""
    logs = {name: [] for name in names}
    failed, other, other_failed = set(), [], False
    block = []

    def flush():
        nonlocal other_failed
        if not block:
            return
        head = " ".join(block[:2])
        found = STUDENT_STEP.search(head)
        name = found.group(1) if found and found.group(1) in logs else None
        broke = any(line.startswith("FAILED: ") for line in block[:2])
        (logs[name] if name else other).extend(block)
        if broke and name:
            failed.add(name)
        elif broke:
            other_failed = True
        block.clear()

    for line in log.splitlines():
        if NINJA_STATUS.match(line) or line.startswith("ninja: "):
            flush()
        block.append(line)
    flush()
    return logs, failed, (other, other_failed)


class Slot:
    def __init__(self, path=None, jobs=2):
        self.temporary = path is None
        self.path = Path(path or tempfile.mkdtemp(prefix="wb-grade-")).resolve()
        self.path.mkdir(parents=True, exist_ok=True)
        os.chmod(self.path, 0o711 if sandbox.ISOLATED else 0o700)
        self.src, self.build, self.cc = self.path / "src", self.path / "build", self.path / "cc"
        self.pch = self.path / "pch"
        self.pch_map = {}    # the build's precompiled header -> its copy in pch/ (publish_pch)
        self.jobs = jobs
        self.skeleton = {}
        self._digests = {}   # reference program -> (its mtime, its sha256 prefix)

    @contextlib.contextmanager
    def locked(self):
        """One submission (or one preparation) at a time in a slot, across threads and
        processes (flock on a file description of our own)."""
        fd = os.open(self.path / "lock", os.O_CREAT | os.O_RDWR, 0o600)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
            yield self
        finally:
            os.close(fd)

    def remove(self):
        if self.temporary:
            shutil.rmtree(self.path, ignore_errors=True)

    # -- the instructor side
    def prepare(self, chapters, configured_chapters, say=print):
        """Synchronises src/ with the instructor tree and builds the reference side."""
        self.src.mkdir(exist_ok=True)
        mirror(ROOT, self.src)
        self.skeleton = {(ch.name, e.file): (ROOT / "chapters" / ch.name / e.file).read_bytes()
                         for ch in chapters for e in ch.exercises
                         if (ROOT / "chapters" / ch.name / e.file).is_file()}
        self.protect()
        # The compiler launcher is copied into the slot, so that its path (part of every
        # compile command) stays the same whichever instructor tree prepares the slot.
        # Its interpreter is fixed too (not sys.executable: `python3` and ./workbook's
        # /usr/bin/python3 may differ, and a changed launcher recompiles everything).
        (self.path / "launcher").mkdir(exist_ok=True)
        launcher = self.path / "launcher" / "sandbox.py"
        python = "/usr/bin/python3" if Path("/usr/bin/python3").exists() else \
            (shutil.which("python3") or sys.executable)
        write_if_changed(launcher, f"#!{python}\n".encode() + Path(sandbox.__file__).read_bytes())
        write_if_changed(launcher.with_name("limits.py"), Path(limits.__file__).read_bytes())
        os.chmod(launcher, 0o755)
        args = ["cmake", "-S", str(self.src), "-B", str(self.build), "-G", "Ninja",
                f"-DWB_CHAPTER_FILTER={chapter_filter(configured_chapters)}",
                "-DWB_MUTANTS=OFF", "-DWB_WERROR=OFF", "-DWB_SANITIZE=OFF",
                "-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_CXX_COMPILER_LAUNCHER={launcher}"]
        # Configured once: a kept build re-runs CMake by itself when a CMakeLists.txt changes.
        cached = cache_values(self.build)
        if not (self.build / "build.ninja").is_file() or any(
                cached.get(a[2:].split("=", 1)[0]) != a.split("=", 1)[1] for a in args if a.startswith("-D")):
            self._run(args, "configuring the grading build")
        os.chmod(self.build, 0o700)
        targets = [f"test_{ch.name}_reference" for ch in chapters]
        pch = self._pch_header()
        if pch:
            targets.append(PCH_TARGET)   # built here, as the instructor: never in the sandbox
        # The given code of the student libraries (chapters/NN/given_*.cpp: no submission
        # replaces it) is compiled here too, as the instructor, so that a submission compiles
        # only its exercise files (the first one after setup.sh's prepare included: Gradescope).
        for ch in chapters:
            for given in sorted((self.src / "chapters" / ch.name).glob("given_*.cpp")):
                obj = checks.object_path(self.build, f"wb_{ch.name}_student",
                                         f"chapters/{ch.name}/{given.name}")
                targets.append(str(obj.relative_to(self.build)))
        say(f"  building the reference side ({len(chapters)} chapter(s)) in {self.path} ...")
        self._run(["ninja", "-C", str(self.build), "-j", str(self.jobs), *targets],
                  "building the tests against the reference", progress=True)
        self.publish_pch(pch)

    def _pch_header(self):
        """The build's precompiled header of the student's files (cmake_pch.hxx), or None when
        the build has none (-DWB_PCH=OFF)."""
        header = self.build / "CMakeFiles" / f"{PCH_TARGET}.dir" / "cmake_pch.hxx"
        return header if header.is_file() else None

    def publish_pch(self, header):
        """Copies the student's precompiled header (`header` and its .gch) into pch/, where the
        sandboxed compile may read it: the compile's -include of the build's header is pointed
        at the copy (sandbox.compile_main). Refused unless everything that went into it is a
        system header (Eigen, the standard library) or the given eigen_checks.h: the sandbox
        must learn nothing of the workbook from it."""
        self.pch_map = {}
        if header is None:
            return
        gch = header.with_name(header.name + ".gch")
        rel = str(gch.relative_to(self.build))
        deps = checks.dependencies(self.build, [gch]).get(rel)
        if not gch.is_file() or deps is None:
            raise WorkbookError(f"the precompiled header {rel} was not built, or ninja has no "
                                "record of what went into it (a problem of the instructor tree)")
        given = (self.src / EIGEN_CHECKS).resolve()
        resolved = {d: Path(d if d.startswith("/") else self.build / d).resolve() for d in deps}
        inside = [d for d in deps if not d.startswith(checks.SYSTEM_INCLUDES)
                  and resolved[d].parent != header.parent and resolved[d] != given]
        if inside:
            raise WorkbookError(f"the student's precompiled header {rel} holds {inside[0]}: only "
                                "system headers (Eigen, the standard library) may go into it, "
                                f"since the grading sandbox reads it (CMakeLists.txt, {PCH_TARGET})")
        self.pch.mkdir(exist_ok=True)
        os.chmod(self.pch, 0o755)
        for source in (header, gch):
            copy = self.pch / source.name
            st = source.stat()
            try:
                kept = copy.stat()
                same = (kept.st_size, kept.st_mtime_ns) == (st.st_size, st.st_mtime_ns)
            except OSError:
                same = False
            if not same:      # (copy2 keeps the mtime: a copy is made once per build of it)
                partial = self.pch / f".{source.name}.{os.getpid()}"
                shutil.copy2(source, partial)
                os.chmod(partial, 0o644)
                os.replace(partial, copy)
        self.pch_map = {str(header): str(self.pch / header.name)}

    def protect(self):
        if not sandbox.ISOLATED:
            return
        self.cc.mkdir(exist_ok=True)
        os.chmod(self.cc, 0o711)
        os.chmod(self.src, 0o711)
        for entry in self.src.iterdir():
            if entry.is_dir() and entry.name in OPEN_TOP:
                os.chmod(entry, 0o755)
            elif not entry.is_symlink():
                os.chmod(entry, 0o700)
        if self.build.exists():
            os.chmod(self.build, 0o700)

    def _run(self, args, what, progress=False):
        env = dict(os.environ, **{sandbox.SANDBOX_ENV: ""})
        if progress:   # a long build: its progress shown (common.Progress)
            code, log = build_log(args, what, env)
            result = subprocess.CompletedProcess(args, code, "\n".join(without_progress(log)), "")
        else:
            result = subprocess.run(args, capture_output=True, text=True, env=env)
        if result.returncode != 0:
            log = (result.stdout + result.stderr).strip().splitlines()
            raise WorkbookError(f"{what} failed (this is a problem of the instructor tree, not "
                                f"of the submission):\n" + "\n".join(log[-60:]))
        return result

    def trusted_observations(self, chapter, tests, jobs=2):
        """{test: [Observation]}: what the reference run's checks observed, the numbers the
        student's runs are judged against (observations.verdict). Made once per reference
        program and kept in the slot under the program's hash."""
        from .. import observations, runner
        program = self.reference_program(chapter)
        cache = self._trusted_file(chapter, "jsonl")
        if cache.is_file():
            return observations.read(cache)
        outcomes = runner.run_all(program, tests, jobs=jobs, observe=True)
        wrong = [o.test.name for o in outcomes if not o.passed]
        if wrong:
            raise WorkbookError(f"the reference does not pass {', '.join(wrong[:5])} of "
                                f"{chapter.name}: fix the instructor tree before grading")
        cache.parent.mkdir(mode=0o700, exist_ok=True)
        trusted = {o.test.name: o.observations for o in outcomes}
        observations.write(cache, trusted)
        return trusted

    def trusted_symbols(self, chapter, reference_objects):
        """checks.trusted_symbols of the chapter's reference program (nm over the program and
        its shared libraries: seconds), made once per reference program and kept in the slot."""
        cache = self._trusted_file(chapter, "symbols.json")
        if cache.is_file():
            return json.loads(cache.read_text())
        symbols = checks.trusted_symbols(self.reference_program(chapter), reference_objects)
        cache.parent.mkdir(mode=0o700, exist_ok=True)
        cache.write_text(json.dumps(symbols))
        return symbols

    def _trusted_file(self, chapter, suffix):
        """slot/trusted/NN_name-HASH.SUFFIX, HASH that of the reference program: what was made
        from one reference build is never read for another."""
        program = self.reference_program(chapter)
        mtime = program.stat().st_mtime_ns
        if self._digests.get(program, (None,))[0] != mtime:
            self._digests[program] = (mtime, hashlib.sha256(program.read_bytes()).hexdigest()[:20])
        return self.path / "trusted" / f"{chapter.name}-{self._digests[program][1]}.{suffix}"

    def manifest(self, chapter):
        from .. import runner
        return runner.manifest(self.build / f"test_{chapter.name}_reference")

    # -- the student side
    def swap_in(self, files):
        """Restores every exercise file to the skeleton, then writes the submitted ones."""
        for (chapter, name), data in self.skeleton.items():
            write_if_changed(self.src / "chapters" / chapter / name, files.get((chapter, name), data))

    def build_students(self, chapters, uid=None):
        """Builds test_NN_student of every chapter in `chapters` in one ninja run, the
        student's files compiled in the sandbox: both cores stay busy across the chapters (one
        run per chapter left one idle behind each chapter's slowest file and its link), and
        -k 0 keeps a chapter that does not compile from stopping the others. Returns
        {chapter name: (ok, cleaned log)}, each log holding the ninja steps of that chapter's
        own files, library and program (split_log)."""
        if sandbox.ISOLATED:
            self.protect()
        config = {"uid": uid, "tmp": str(self.cc if sandbox.ISOLATED else self.path),
                  "sources": [str(self.src / "chapters")], "pch": self.pch_map,
                  "bwrap": sandbox.isolation().bwrap, "netns": sandbox.isolation().netns}
        env = dict(os.environ, **{sandbox.SANDBOX_ENV: json.dumps(config)})
        result = subprocess.run(["ninja", "-C", str(self.build), "-j", str(self.jobs), "-k", "0",
                                 *[f"test_{ch.name}_student" for ch in chapters]],
                                capture_output=True, text=True, env=env, errors="replace")
        names = [ch.name for ch in chapters]
        logs, failed, other = split_log(result.stdout + result.stderr, names)
        if result.returncode != 0 and (not failed or other[1]):
            failed = set(names)    # a failure of no chapter's own (the build itself): all
        return {name: (name not in failed and self.student_program_of(name).is_file(),
                       clean_log("\n".join(logs[name] + (other[0] if name in failed else [])), self))
                for name in names}

    def student_program(self, chapter):
        return self.student_program_of(chapter.name)

    def student_program_of(self, name):
        return self.build / f"test_{name}_student"

    def reference_program(self, chapter):
        return self.build / f"test_{chapter.name}_reference"
