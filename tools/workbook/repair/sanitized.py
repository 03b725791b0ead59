"""A crashed, timed-out or non-deterministic public test, re-run in a sanitizer build of the
student's chapter (AddressSanitizer + UndefinedBehaviorSanitizer, Eigen's own index checks on),
and the first report cut down to the student's file and line:

    reads past the end of a buffer of 16 bytes (2 doubles) at chapters/04_runge_kutta/rk4_step.cpp:14

The build is the sanitizer folder beside the student's (build-asan, the one `./workbook
sanitize` makes), made the first time it is needed (a minute or two) and kept."""
import os
import re
from pathlib import Path

from ..common import cmake_build, sanitizer_options, say

ENV = {"ASAN_OPTIONS": "halt_on_error=1:abort_on_error=0:detect_leaks=0:handle_abort=1:"
                       "detect_stack_use_after_return=1",
       "UBSAN_OPTIONS": "halt_on_error=1:print_stacktrace=1"}

KINDS = {
    "heap-buffer-overflow": "reads or writes past the end of a buffer",
    "stack-buffer-overflow": "reads or writes past the end of an array on the stack",
    "global-buffer-overflow": "reads or writes past the end of a global array",
    "stack-use-after-scope": "uses a value after its lifetime ended (an Eigen expression, a "
                             "reference or `auto` kept to a temporary destroyed at the end of "
                             "its statement)",
    "stack-use-after-return": "uses a local variable of a function that has returned",
    "heap-use-after-free": "uses memory after it was freed (a reference into a vector that "
                           "grew, or a temporary)",
    "SEGV": "reads or writes memory it does not own (an index out of range, often)",
    "dynamic-stack-buffer-overflow": "reads or writes past the end of an array on the stack",
}


# The start of the message of Eigen's checks in the student's build (chapters/common/
# eigen_checks.h): a test that fails with it is re-run here too, for the line.
EIGEN_CHECK = "an index past the end of a vector or matrix"


def build_dir_for(build_dir):
    """The sanitizer build beside a build folder: the one `./workbook sanitize` (and ctest's
    workbook.sanitize) makes for the reference, so the student's chapter reuses its objects."""
    b = Path(build_dir)
    return b.with_name(b.name + "-asan")


def rerun(chapter, tests, build_dir, timeout=120):
    """{test name: a sentence naming the report, or None when the run is clean}."""
    folder = build_dir_for(build_dir)
    target = f"test_{chapter.name}_student"
    say(f"  re-running {len(tests)} test(s) of chapter {chapter.number} under the sanitizers "
        f"(a build of its own in {folder.name}; the first one takes a minute or two) ...")
    cmake_build(folder, targets=[target], options=sanitizer_options())
    env = dict(os.environ, **ENV)
    out = {}
    for t in tests:
        out[t.name] = reduce(run_output(folder / target, t.name, timeout, env), chapter)
    return out


def run_output(program, test, timeout, env):
    """What one test prints (stdout and stderr), without an address-space limit (the
    sanitizers reserve terabytes of shadow memory)."""
    import subprocess
    import tempfile
    with tempfile.TemporaryDirectory(prefix="wb-asan-") as tmp:
        try:
            p = subprocess.run([str(program), f"--gtest_filter={test}", "--gtest_color=no"],
                               capture_output=True, text=True, timeout=timeout, cwd=tmp, env=env,
                               errors="replace")
            return p.stdout + p.stderr
        except subprocess.TimeoutExpired as e:
            return str(e.stdout or "") + str(e.stderr or "")


FRAME = re.compile(r"#\d+ 0x[0-9a-f]+ in (.+?) (/\S+?):(\d+)(?::\d+)?$")


def exercise_files(chapter):
    """{absolute path: the path shown} of a chapter's exercise files (the student's)."""
    return {str((chapter.folder / e.file).resolve()): f"chapters/{chapter.name}/{e.file}"
            for e in chapter.exercises}


def student_frame(lines, files):
    """(path shown, line) of the first stack frame or report line in the student's files."""
    for line in lines:
        m = FRAME.search(line.strip())
        if m and m.group(2) in files:
            return files[m.group(2)], int(m.group(3))
        m = re.match(r"(/\S+?):(\d+):\d+: runtime error", line.strip())
        if m and m.group(1) in files:
            return files[m.group(1)], int(m.group(2))
    return None


def reduce(message, chapter, files=None):
    """The first sanitizer (or Eigen assertion) report as one sentence with the student's
    file and line, or None when there is none. files: {absolute path: shown} (default the
    chapter's exercise files)."""
    lines = (message or "").splitlines()
    files = files if files is not None else exercise_files(chapter)
    where = student_frame(lines, files)
    at = f" at {where[0]}:{where[1]}" if where else " (in code outside your files)"
    source = ""
    if where:
        path = next(Path(p) for p, shown in files.items() if shown == where[0])
        try:
            source = "\n    " + path.read_text().splitlines()[where[1] - 1].strip()
        except (OSError, IndexError):
            pass
    for line in lines:
        m = re.search(r"AddressSanitizer: ([\w-]+)", line)
        if m:
            kind = m.group(1)
            what = KINDS.get(kind, kind.replace("-", " "))
            size = next((re.search(r"of (\d+)-byte region", l) for l in lines
                         if re.search(r"of (\d+)-byte region", l)), None)
            if size and "overflow" in kind:
                n = int(size.group(1))
                what += f" of {n} bytes" + (f" ({n // 8} doubles)" if n % 8 == 0 else "")
            return f"the sanitizer: your code {what}{at}{source}"
        m = re.search(r"runtime error: (.*)", line)
        if m:
            return f"the sanitizer: undefined behaviour, {m.group(1).strip()}{at}{source}"
        m = re.search(r"Assertion `(.*)' failed", line)
        if m:
            return (f"Eigen's own check failed: {m.group(1)[:120]} (an index or a size out of "
                    f"range){at}{source}")
    return None
