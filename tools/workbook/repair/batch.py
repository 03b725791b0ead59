"""Compiles many candidate repairs of one exercise file at once and runs each against that
exercise's public tests.

One translation unit holds every candidate of a chunk (mutant schemata): copy k of the file is
the file with edit k applied and each of its own functions renamed name__wbvk; copy 0 is the
file as it is. A dispatcher defines the exercise function itself and calls copy k, k read from
the environment (WB_REPAIR_VARIANT). So a chunk costs one compile (with the student build's
own command and precompiled header) and one link (the test program's, with the chunk's object
linked first, as a mutant is), and each candidate one run of the tests. A copy that does not
compile is found from the compiler's messages (each copy has a line marker of its own) and
left out; a file the scheme cannot rename is compiled one candidate at a time."""
import json
import os
import re
import shlex
import signal
import subprocess
import tempfile
from pathlib import Path

from .. import runner

MARK = "wbv_"


def splice(text, edits):
    """text with non-overlapping (start, end, new) splices applied."""
    out, pos = [], 0
    for s, e, new in sorted(edits):
        out.append(text[pos:s])
        out.append(new)
        pos = e
    out.append(text[pos:])
    return "".join(out)


def own_names(src):
    """The names the file declares itself (its functions, helpers, file-scope constants)."""
    return set(src.file_scope) | {f.name for f in src.functions}


def renames(src, k):
    """The splices that rename the file's own names with the suffix of copy k."""
    names = own_names(src)
    out = []
    toks = src.tokens
    for i, (s, e, spelling, kind) in enumerate(toks):
        if kind != "IDENTIFIER" or spelling not in names:
            continue
        if i > 0 and toks[i - 1][2] in (".", "->", "::"):
            continue
        out.append((s, e, f"{spelling}__{MARK}{k}"))
    return out


def copy_text(src, k, edit_set):
    ren = renames(src, k)
    names = own_names(src)
    pieces = []
    for e in edit_set:
        text = e.text
        for n in names:
            text = re.sub(rf"(?<![\w.>:]){re.escape(n)}\b", f"{n}__{MARK}{k}", text)
        pieces.append((e.start, e.end, text))
    keep = [r for r in ren if not any(r[0] < e.end and e.start < r[1] for e in edit_set)]
    return splice(src.text, keep + pieces)


def dispatcher(src, f, count):
    qual = f"{f.namespace}::" if f.namespace else "::"
    params = ", ".join(f"{t} a{i}" for i, t in enumerate(f.param_spellings))
    args = ", ".join(f"a{i}" for i in range(len(f.param_spellings)))
    cases = "".join(f"    case {k}: return {qual}{f.name}__{MARK}{k}({args});\n"
                    for k in range(1, count))
    return (f"{f.result} {qual}{f.name}({params}) {{\n  switch (wb_repair_variant()) {{\n{cases}"
            f"    default: break;\n  }}\n  return {qual}{f.name}__{MARK}0({args});\n}}\n")


PRELUDE = """#include <cstdlib>
static int wb_repair_variant() {
  static const int v = [] { const char* s = std::getenv("WB_REPAIR_VARIANT"); return s ? std::atoi(s) : 0; }();
  return v;
}
"""


def batch_possible(src):
    exercises = [f for f in src.functions if f.header_declared]
    return bool(exercises) and not any(f.qualified for f in src.functions) and \
        all(len(f.arguments) == len(f.param_spellings) for f in exercises)


def batch_source(src, candidates):
    """The translation unit of one chunk: copy 0 (the file as it is), then copy k for the
    k-th candidate (a list of edits), then the dispatchers."""
    parts = [PRELUDE]
    for k, edit_set in enumerate([[]] + list(candidates)):
        parts.append(f'#line 1 "{MARK}{k}"\n')
        parts.append(copy_text(src, k, edit_set))
        parts.append("\n")
    parts.append('#line 1 "wb_dispatch"\n')
    for f in src.functions:
        if f.header_declared:
            parts.append(dispatcher(src, f, len(candidates) + 1))
    return "".join(parts)


class Builder:
    """Compiles and links candidates of one exercise file the way the student build compiles
    that file and links that chapter's test program."""

    def __init__(self, build_dir, source_path, program, work, command_source=None):
        """command_source: the file whose compile command is borrowed (default source_path
        itself; a file outside the build, a test's own wrong solution, borrows the one of
        the solution it stands for)."""
        self.build_dir = Path(build_dir)
        self.source_path = Path(source_path).resolve()
        self.program = program
        self.work = Path(work)
        self.work.mkdir(parents=True, exist_ok=True)
        self.compile_cmd = compile_command(self.build_dir,
                                           Path(command_source or source_path).resolve())
        self.link_cmd = link_command(self.build_dir, program)
        self.live = set()        # the compilers running now (abort stops them)
        self.aborted = False

    def abort(self):
        """Stops the compiles running now and refuses new ones until resume(): their chunks
        are no longer wanted (a repair was found, or the time is up)."""
        self.aborted = True
        for proc in list(self.live):
            try:   # the whole group: the driver's cc1plus holds the pipes open otherwise
                os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass

    def resume(self):
        self.aborted = False

    def compile(self, cpp, obj, optimise="-O1"):
        words = shlex.split(self.compile_cmd["command"])
        out = []
        i = 0
        while i < len(words):
            w = words[i]
            if w == "-o":
                out += ["-o", str(obj)]
                i += 2
                continue
            if w == "-c":
                out += ["-c", str(cpp)]
                i += 2
                continue
            if re.fullmatch(r"-O[0-3s]", w):
                w = optimise
            out.append(w)
            i += 1
        if self.aborted:
            return False, ""
        proc = subprocess.Popen(out, cwd=self.compile_cmd["directory"], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, errors="replace",
                                start_new_session=True)
        self.live.add(proc)
        try:
            _, err = proc.communicate()
        finally:
            self.live.discard(proc)
        return proc.returncode == 0 and not self.aborted, err

    def link(self, obj, exe_path, program=None):
        """Links obj first into the test program (or into `program`, another of the build's
        programs of the chapter: tests/equivalence's)."""
        words = shlex.split(self.link_cmd if program is None else link_command(self.build_dir, program))
        first_obj = next(i for i, w in enumerate(words) if w.endswith(".o"))
        o = words.index("-o")
        words[o + 1] = str(exe_path)
        words.insert(first_obj, str(obj))
        r = subprocess.run(words, cwd=self.build_dir, capture_output=True, text=True, errors="replace")
        return r.returncode == 0, r.stderr


def compile_command(build_dir, source):
    entries = json.loads((Path(build_dir) / "compile_commands.json").read_text())
    for e in entries:
        if Path(e["file"]).resolve() == source and "student" in e.get("output", e["command"]):
            return e
    for e in entries:
        if Path(e["file"]).resolve() == source:
            return e
    raise RuntimeError(f"{source} is not in {build_dir}/compile_commands.json")


def link_command(build_dir, program):
    r = subprocess.run(["ninja", "-C", str(build_dir), "-t", "commands", program],
                       capture_output=True, text=True)
    lines = [l for l in r.stdout.splitlines() if f"-o {program} " in l or l.endswith(f"-o {program}")]
    if not lines:
        raise RuntimeError(f"no link command for {program} in {build_dir}")
    line = lines[-1]
    line = re.sub(r"^:\s*&&\s*", "", line)
    line = re.sub(r"\s*&&\s*:\s*$", "", line)
    return line


def failing_copies(stderr):
    """The copies a compiler's messages blame, and whether something else failed too. An
    error inside a template names the copy in its "required from here" line, not in the
    error line itself, so a copy is blamed by either."""
    bad, other = set(), False
    for line in stderr.splitlines():
        if "error" not in line and "required from here" not in line:
            continue
        m = re.search(rf"\b{MARK}(\d+):\d+", line)
        if m:
            bad.add(int(m.group(1)))
        elif "error:" in line:
            other = True
    return bad, other and not bad


def run_tests(exe_path, variant, tests, timeout, fail_fast=True):
    """(passed names, failed names) of `tests` run in one process with WB_REPAIR_VARIANT set."""
    with tempfile.TemporaryDirectory(prefix="wb-repair-") as tmp:
        report = Path(tmp) / "report.json"
        args = [str(exe_path), "--gtest_filter=" + ":".join(tests), f"--gtest_output=json:{report}",
                "--gtest_color=no"] + (["--gtest_fail_fast"] if fail_fast else [])
        env = dict(os.environ, WB_REPAIR_VARIANT=str(variant))
        try:
            subprocess.run(args, capture_output=True, timeout=timeout, cwd=tmp, env=env,
                           preexec_fn=runner.limits(2048))
        except subprocess.TimeoutExpired:
            return set(), set(tests)
        data = runner.read_report(report) or {}
    passed = {n for n, (ran, fails) in data.items() if ran and not fails}
    return passed, set(tests) - passed
