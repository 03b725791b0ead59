"""Runs GoogleTest programs one test per process, with a time limit, and reads the outcome
from GoogleTest's JSON report (never from what the program prints)."""
import json
import os
import re
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from .common import ROOT
from .limits import limits

NOT_IMPLEMENTED = "is not implemented yet"
PASSED_THEN_EXIT = "the test passed but the program then exited with"


@dataclass
class TestCase:
    name: str       # "Suite.Name"
    points: int
    exercise: str
    hidden: bool = False


@dataclass
class Outcome:
    test: TestCase
    status: str     # passed | failed | not_implemented | timeout | crashed
    message: str
    seconds: float = 0.0
    observations: list = None   # what its checks observed (observations.py), when asked for

    @property
    def passed(self):
        return self.status == "passed"


WB_TEST = re.compile(r'\bWB_TEST\s*\(\s*(\w+)\s*,\s*(\w+)\s*,\s*(\d+)\s*,\s*"([^"]*)"\s*\)')


def tests_from_source(chapter):
    """The graded tests of a chapter read from its test sources, for a chapter that is not built:
    nothing of it was submitted (grade), or it is the untouched skeleton (status). `verify`
    checks that they are the tests the built program lists."""
    found = []
    for folder, hidden in ((ROOT / "tests" / chapter.name, False),
                           (ROOT / "tests" / "hidden" / chapter.name, True)):
        for path in sorted(folder.glob("*.cpp")):
            text = re.sub(r"//[^\n]*|/\*.*?\*/", "", path.read_text(), flags=re.S)
            for m in WB_TEST.finditer(text):
                found.append(TestCase(f"{m[1]}.{m[2]}", int(m[3]), m[4], hidden))
    return found


def manifest(program, timeout=60):
    """The graded tests a program holds, from its --wb-manifest listing."""
    result = subprocess.run([str(program), "--wb-manifest"], capture_output=True, text=True,
                            timeout=timeout)
    if result.returncode != 0:
        raise RuntimeError(f"{program} --wb-manifest failed: {result.stderr.strip()[-400:]}")
    tests = []
    for line in result.stdout.splitlines():
        line = line.strip()
        if line.startswith("{"):
            d = json.loads(line)
            tests.append(TestCase(d["name"], int(d["points"]), d["exercise"], bool(d["hidden"])))
    return tests


def listed_tests(program, timeout=60):
    """Every test GoogleTest knows in a program ("Suite.Name"), graded or not."""
    result = subprocess.run([str(program), "--gtest_list_tests"], capture_output=True, text=True,
                            timeout=timeout)
    names, suite = [], None
    for line in result.stdout.splitlines():
        if not line.strip() or line.startswith("Running main"):
            continue
        if not line.startswith(" "):
            suite = line.split("#")[0].strip().rstrip(".")
        else:
            names.append(f"{suite}.{line.split('#')[0].strip()}")
    return names


def read_report(path):
    """{test name: (ran, failure messages)} from a GoogleTest JSON report, or None."""
    try:
        return parse_report(Path(path).read_text())
    except OSError:
        return None


def parse_report(text):
    """read_report() of a report's text (None if it is not a GoogleTest JSON report)."""
    try:
        data = json.loads(text) if text is not None else None
    except ValueError:
        return None
    if not isinstance(data, dict) or not isinstance(data.get("testsuites"), list):
        return None
    out = {}
    for suite in data.get("testsuites", []):
        for case in suite.get("testsuite", []):
            name = f"{suite.get('name')}.{case.get('name')}"
            ran = case.get("status") == "RUN" and case.get("result", "COMPLETED") == "COMPLETED"
            out[name] = (ran, [f.get("failure", "") for f in case.get("failures", [])])
    return out


def classify(test, returncode, report, output, timed_out, seconds):
    if timed_out:
        return Outcome(test, "timeout", f"did not finish within the time limit ({seconds:.0f} s)", seconds)
    entry = report.get(test.name) if report else None
    if entry is None:
        tail = "\n".join(output.strip().splitlines()[-15:])
        how = f"signal {-returncode}" if returncode < 0 else f"exit code {returncode}"
        return Outcome(test, "crashed", f"the test program stopped ({how}) before reporting:\n{tail}",
                       seconds)
    ran, failures = entry
    if not ran:
        return Outcome(test, "failed", "the test did not run (skipped or disabled)", seconds)
    if failures:
        message = "\n".join(failures).strip()
        status = "not_implemented" if NOT_IMPLEMENTED in message else "failed"
        return Outcome(test, status, message, seconds)
    if returncode != 0:
        return Outcome(test, "crashed", f"{PASSED_THEN_EXIT} {returncode}",
                       seconds)
    return Outcome(test, "passed", "", seconds)


def run_one(program, test, timeout=120, memory_mb=2048, cwd=None, env=None, observe=False):
    """Runs one test in its own process. With observe=True the outcome also carries what the
    test's checks observed (an unreadable stream counts as none)."""
    import time
    from . import observations
    with tempfile.TemporaryDirectory(prefix="wb-test-") as tmp:
        report = Path(tmp) / "report.json"
        stream = Path(tmp) / "observations.jsonl"
        args = [str(Path(program).resolve()), f"--gtest_filter={test.name}", f"--gtest_output=json:{report}",
                "--gtest_color=no"] + ([f"--wb-observations={stream}"] if observe else [])
        start = time.monotonic()
        try:
            proc = subprocess.run(args, capture_output=True, text=True, timeout=timeout,
                                  cwd=cwd or tmp, env=env, preexec_fn=limits(memory_mb),
                                  errors="replace")
            timed_out, code, output = False, proc.returncode, proc.stdout + proc.stderr
        except subprocess.TimeoutExpired as e:
            timed_out, code, output = True, -9, str(e.stdout or "")
        seconds = time.monotonic() - start
        outcome = classify(test, code, read_report(report), output, timed_out,
                           timeout if timed_out else seconds)
        if observe:
            try:
                outcome.observations = observations.read(stream, test.name).get(test.name, [])
            except observations.Tampered:
                outcome.observations = []
        return outcome


def run_all(program, tests, jobs=None, **kwargs):
    jobs = jobs or os.cpu_count() or 2
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        return list(pool.map(lambda t: run_one(program, t, **kwargs), tests))


def run_together(program, timeout=600, memory_mb=4096, observe=False):
    """Runs a whole program in one process (trusted programs only: the reference, the
    mutants). Returns (finished, {name: failed?}, message, {name: [Observation]}); the last is
    empty unless observe=True."""
    from . import observations
    with tempfile.TemporaryDirectory(prefix="wb-mutant-") as tmp:
        report = Path(tmp) / "report.json"
        stream = Path(tmp) / "observations.jsonl"
        args = [str(Path(program).resolve()), f"--gtest_output=json:{report}", "--gtest_color=no"]
        if observe:
            args.append(f"--wb-observations={stream}")
        try:
            proc = subprocess.run(args, capture_output=True, text=True, timeout=timeout, cwd=tmp,
                                  preexec_fn=limits(memory_mb), errors="replace")
        except subprocess.TimeoutExpired:
            return False, {}, f"timed out after {timeout} s", {}
        data = read_report(report)
        if data is None:
            return False, {}, f"stopped (exit {proc.returncode}) before writing its report", {}
        failed = {name: (not ran or bool(fails)) for name, (ran, fails) in data.items()}
        return True, failed, "", observations.read(stream) if observe else {}


def clean_message(message):
    """GoogleTest's failure text without its plumbing: for EXPECT_TRUE(near(...)) only the
    helper's sentence, for the rest the text without 'file:line: Failure' lines."""
    import re
    out = []
    for block in re.split(r"^\S*?:\d+(?:: Failure)?\n|^unknown file(?:: Failure)?\n", message,
                          flags=re.M):
        block = block.strip()
        if not block:
            continue
        m = re.match(r"Value of: .*?\n\s*Actual: false \((.*)\)\nExpected: true(.*)$", block, re.S)
        if m:
            block = (m.group(1) + m.group(2)).strip()
        m = re.match(r'C\+\+ exception with description "(.*)" thrown in the test body\.?$', block, re.S)
        if m:
            block = m.group(1)
        out.append(block)
    return "\n\n".join(out)
