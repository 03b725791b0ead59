"""`sanitize`: the whole reference suite (and the tests of the given code) built with
AddressSanitizer and UndefinedBehaviorSanitizer in a build folder of its own, each test in its
own process; any sanitizer report fails it. `./workbook test` runs it as the ctest test
workbook.sanitize (tests/tools/CMakeLists.txt), so CI runs it without a step of its own."""
import os
import re
import subprocess
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from . import runner
from .common import ROOT, WorkbookError, chapters, cmake_build, sanitizer_options, say

SANITIZER_ENV = {
    "ASAN_OPTIONS": "halt_on_error=1:abort_on_error=0:detect_leaks=1:strict_string_checks=1:"
                    "detect_stack_use_after_return=1:check_initialization_order=1",
    "UBSAN_OPTIONS": "halt_on_error=1:print_stacktrace=1",
}


def register(sub):
    p = sub.add_parser("sanitize", help="run the reference suite under AddressSanitizer and "
                       "UndefinedBehaviorSanitizer (its own build folder)")
    p.add_argument("--build-dir", default=str(ROOT / "build-asan"))
    p.add_argument("--chapter-filter", default="",
                   help="regular expression on the chapter folders (CMake's WB_CHAPTER_FILTER)")
    p.add_argument("-j", "--jobs", type=int, default=None)
    p.add_argument("--timeout", type=float, default=300, help="seconds per test")
    p.set_defaults(func=run)


REPORT_START = re.compile(r"ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY: \w+Sanitizer")


def run_one(program, test, timeout, env):
    """One test in its own process; the sanitizer's report (not just its last lines) kept."""
    with tempfile.TemporaryDirectory(prefix="wb-asan-") as tmp:
        report = Path(tmp) / "report.json"
        args = [str(Path(program).resolve()), f"--gtest_filter={test.name}",
                f"--gtest_output=json:{report}", "--gtest_color=no"]
        start = time.monotonic()
        try:
            # No address-space limit: the sanitizers reserve terabytes of unused shadow memory.
            proc = subprocess.run(args, capture_output=True, text=True, timeout=timeout, cwd=tmp,
                                  env=env, errors="replace")
            timed_out, code, output = False, proc.returncode, proc.stdout + proc.stderr
        except subprocess.TimeoutExpired:
            timed_out, code, output = True, -9, ""
        outcome = runner.classify(test, code, runner.read_report(report), output, timed_out,
                                  time.monotonic() - start)
        lines = output.splitlines()
        first = next((i for i, l in enumerate(lines) if REPORT_START.search(l)), None)
        if first is not None:
            outcome.status = "sanitizer"
            outcome.message = "\n".join(lines[first:first + 60])
        return outcome


def run(args):
    chosen = [ch for ch in chapters()
              if (ROOT / "tests" / ch.name).is_dir()
              and (not args.chapter_filter or re.search(args.chapter_filter, ch.name))]
    targets = [f"test_{ch.name}_reference" for ch in chosen]
    if list((ROOT / "tests" / "given").glob("*.cpp")) and not args.chapter_filter:
        targets.append("test_given")
    say(f"building {len(targets)} test programs with -fsanitize=address,undefined in "
        f"{args.build_dir} ...")
    cmake_build(args.build_dir, targets=targets, options=sanitizer_options(args.chapter_filter))
    env = dict(os.environ, **SANITIZER_ENV)
    total, bad = 0, []
    for target in targets:
        program = os.path.join(args.build_dir, target)
        names = runner.listed_tests(program)
        tests = [runner.TestCase(n, 0, "") for n in names]
        with ThreadPoolExecutor(max_workers=args.jobs or os.cpu_count() or 2) as pool:
            outcomes = list(pool.map(lambda t: run_one(program, t, args.timeout, env), tests))
        failed = [o for o in outcomes if not o.passed]
        total += len(outcomes)
        say(f"  {target:<34} {len(outcomes) - len(failed):>4}/{len(outcomes)} clean")
        bad += [(target, o) for o in failed]
    for target, o in bad:
        say(f"\nFAILED under the sanitizers: {target} {o.test.name} ({o.status})")
        for line in o.message.strip().splitlines()[-40:]:
            say("    " + line)
    if bad:
        raise WorkbookError(f"{len(bad)} of {total} tests fail under ASan/UBSan (above). A "
                            "sanitizer report is a real bug: fix the code it points at")
    say(f"sanitize: all {total} tests clean under AddressSanitizer and "
        "UndefinedBehaviorSanitizer")
    return 0
