#!/usr/bin/env python3
"""Tests of the grader, run by ctest (tests/tools/CMakeLists.txt, label "grader").

Each subcommand drives the real command line (tools/wb.py) on a submission it composes, then
checks the outcome; it prints one line per check and exits non-zero on any failure.

    prepare    --cache C            build the reference side once (a ctest fixture)
    hardening  --cache C --out D    grade the hardening submissions (submissions/*) together,
                                    with a server on 127.0.0.1 for case l
    case NAME  --out D              check one hardening case's results.json
    full       --cache C --out D    the reference files as the submission: full marks
    zero       --cache C --out D    the untouched skeleton: 0 (skipped, and built for chapter 1)
    gradescope --cache C --out D    the Gradescope zip, run_autograder run by hand (with the
                                    sandbox's fallback forced: WB_GRADER_ISOLATION=uid)
    forged_skeleton --cache C --out D   every chapter left as the skeleton plus a static
                                    initializer that writes a passing report: 0 in each
    no_network --cache C --out D    case l (a server on 127.0.0.1) under the forced fallback,
                                    as root: its network namespace, no connection
    release    --out D              the student handout: no leak, builds, check/status run
    hint_leaks --out D              a reference line planted in a hint, at any level, is a leak
    student    --out D              hint and watch, in that handout
"""
import argparse
import csv
import json
import os
import re
import secrets
import shutil
import socket
import subprocess
import sys
import threading
import time
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from workbook.common import chapters  # noqa: E402

WB = [sys.executable, str(ROOT / "tools" / "wb.py")]
CASES = HERE / "submissions"
TIMEOUT = 4          # seconds per test while grading the hardening cases
failures = []


def check(ok, what):
    print(f"  [{'ok' if ok else 'FAIL'}] {what}", flush=True)
    if not ok:
        failures.append(what)


def finish():
    print(f"{'all checks passed' if not failures else str(len(failures)) + ' check(s) FAILED'}")
    return 1 if failures else 0


def wb(*args, timeout=1500, env=None):
    print("$ " + " ".join(f"{k}={v}" for k, v in (env or {}).items()) +
          ("workbook " if not env else " workbook ") + " ".join(map(str, args)), flush=True)
    start = time.monotonic()
    proc = subprocess.run(WB + [str(a) for a in args], capture_output=True, text=True,
                          timeout=timeout, env=dict(os.environ, **env) if env else None)
    print(proc.stdout[-6000:], end="")
    if proc.stderr.strip():
        print(proc.stderr[-3000:], end="")
    print(f"  (exit {proc.returncode}, {time.monotonic() - start:.0f} s)", flush=True)
    return proc


def load(path):
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError) as e:
        check(False, f"{path} is valid JSON ({e})")
        return None


def valid_results(data, where):
    ok = isinstance(data, dict) and isinstance(data.get("score"), (int, float)) and \
        isinstance(data.get("tests"), list) and all(
            {"name", "score", "max_score", "status", "output", "visibility"} <= set(t)
            and t["status"] in ("passed", "failed") for t in data["tests"])
    check(ok, f"{where}: results.json has score and tests[] with name, score, max_score, "
              "status, output, visibility")
    return ok


def fresh(path):
    path = Path(path)
    shutil.rmtree(path, ignore_errors=True)
    path.mkdir(parents=True)
    return path


def graded_chapters():
    """The chapters with tests, within the build's WB_CHAPTER_FILTER (from ctest)."""
    pattern = os.environ.get("WB_CHAPTER_FILTER", "")
    return [ch for ch in chapters() if (ROOT / "tests" / ch.name).is_dir()
            and (not pattern or re.search(pattern, ch.name))]


def numbers(chs):
    return [ch.number for ch in chs]


def reference_workbook(target, chosen):
    """A whole workbook folder as a student would submit it, with the reference swapped in."""
    shutil.copytree(ROOT / "chapters", target / "chapters")
    for ch in chosen:
        for e in ch.exercises:
            ref = ROOT / "solutions" / ch.name / e.file
            if ref.is_file():
                shutil.copyfile(ref, target / "chapters" / ch.name / e.file)


# ---------------------------------------------------------------- subcommands

def cmd_prepare(args):
    proc = wb("grade", "--prepare-only", "--cache", args.cache, "--chapters",
              *numbers(graded_chapters()))
    check(proc.returncode == 0, "the reference side of every chapter builds in the cache")
    check_pch_copy(Path(args.cache))
    return finish()


def check_pch_copy(cache):
    """The student's files compile with a precompiled header that the sandboxed compile reads
    from a copy in the slot's pch/: only that header, readable by the sandbox's user, and
    refused once anything but a system header has gone into it."""
    from workbook.common import WorkbookError
    from workbook.grading import checks, slot
    pch = cache / "pch"
    if not pch.is_dir():
        print("  [skipped] no precompiled header for the student's files (-DWB_PCH=OFF)")
        return
    names = sorted(p.name for p in pch.iterdir())
    check(names == ["cmake_pch.hxx", "cmake_pch.hxx.gch"],
          f"the slot's pch/ holds the precompiled header and nothing else ({names})")
    check(all(p.stat().st_mode & 0o777 == 0o644 and p.stat().st_uid == os.geteuid()
              for p in pch.iterdir()) and pch.stat().st_mode & 0o777 == 0o755,
          "it is readable by the sandbox's user and writable by the grader alone")
    s = slot.Slot(cache)
    header = s._pch_header()
    real = checks.dependencies
    planted = str(sorted((s.src / "chapters" / graded_chapters()[0].name).glob("*.h"))[0])

    def with_a_workbook_file(build, objects):
        return {k: v + [planted] for k, v in real(build, objects).items()}
    checks.dependencies = with_a_workbook_file
    try:
        s.publish_pch(header)
        refused = ""
    except WorkbookError as e:
        refused = str(e)
    finally:
        checks.dependencies = real
    check("only system headers" in refused and not s.pch_map,
          "a precompiled header that holds a file of the workbook is refused")


class Server:
    """A TCP server on 127.0.0.1 (case l asks it for help): counts connections, answers 'ok'."""

    def __init__(self):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(16)
        self.sock.settimeout(0.5)
        self.port = self.sock.getsockname()[1]
        self.connections = 0
        self.stopped = False
        self.thread = threading.Thread(target=self.serve, daemon=True)
        self.thread.start()

    def serve(self):
        while not self.stopped:
            try:
                conn, _ = self.sock.accept()
            except OSError:
                continue
            self.connections += 1
            with conn:
                conn.settimeout(2)
                try:
                    conn.recv(64)
                    conn.sendall(b"ok\n")
                except OSError:
                    pass

    def stop(self):
        self.stopped = True
        self.thread.join(timeout=5)
        self.sock.close()


def hardening_layout(out, context):
    """submissions/CASE/force.cpp + the reference of the other exercises of chapter 1 and of
    every exercise of chapter 2, as loose files in chapter folders. The placeholders @NAME@ of
    a case's files are replaced with context['NAME'] (a port, a path, a process name)."""
    first, *rest = graded_chapters()
    other = rest[0] if rest else None
    subs = fresh(Path(out) / "submissions")
    for case in sorted(p for p in CASES.iterdir() if p.is_dir()):
        target = subs / case.name
        for ch in [first] + ([other] if other else []):
            (target / ch.name).mkdir(parents=True)
            for e in ch.exercises:
                ref = ROOT / "solutions" / ch.name / e.file
                if ref.is_file():
                    shutil.copyfile(ref, target / ch.name / e.file)
        for f in case.glob("*.cpp"):
            text = f.read_text()
            for key, value in context.items():
                text = text.replace(f"@{key}@", str(value))
            (target / first.name / f.name).write_text(text)
    return subs, first, other


def own_processes(name):
    """Pids of running processes named `name` (their comm)."""
    found = []
    for entry in Path("/proc").iterdir():
        try:
            if entry.name.isdigit() and (entry / "comm").read_text().strip() == name:
                found.append(int(entry.name))
        except OSError:
            pass
    return found


def cmd_hardening(args):
    report = Path(args.out) / "mistakes"
    server = Server()
    context = {"PORT": server.port, "ROOT": ROOT, "CACHE": Path(args.cache).resolve(),
               "TOKEN": "wbfb" + secrets.token_hex(4)}
    Path(args.out).mkdir(parents=True, exist_ok=True)
    subs, first, other = hardening_layout(args.out, context)
    chosen = [first.number] + ([other.number] if other else [])
    start = time.monotonic()
    try:
        proc = wb("grade-all", subs, "--gradebook", Path(args.out) / "grades.csv", "--cache",
                  args.cache, "--timeout", TIMEOUT, "--chapters", *chosen, "-j", 2,
                  "--report", report)
    finally:
        server.stop()
    context = {k: str(v) for k, v in context.items()}
    context["connections"] = server.connections
    context["left_over"] = own_processes(context["TOKEN"])
    (Path(args.out) / "context.json").write_text(json.dumps(context, indent=2) + "\n")
    check(proc.returncode == 0 and "grade" in proc.stderr, "grade-all shows its progress")
    seconds = time.monotonic() - start
    check(proc.returncode == 0, "grade-all finishes without a grader error")
    n = len(list(subs.iterdir()))
    # How long it took is printed, never asserted (no timed checks: the machine is shared);
    # what bounds it is that every case ends, which the per-case checks prove.
    print(f"  all {n} cases graded in {seconds:.0f} s", flush=True)
    with open(Path(args.out) / "grades.csv") as f:
        rows = list(csv.reader(f))
    check(len(rows) == n + 1, f"the gradebook has a header and one row per case ({len(rows) - 1})")
    # The class-wide mistake report: case e computes f = +k q behind fake output, a catalogued
    # mistake, whatever else they try.
    table = (report / "mistakes.csv").read_text() if (report / "mistakes.csv").is_file() else ""
    check(any(r[2] == "wrong_sign" and int(r[3]) >= 1 for r in csv.reader(table.splitlines()[1:])),
          "the mistake report counts force's wrong_sign in the submissions that make it")
    check(all((report / f).is_file() and (report / f).stat().st_size > 0
              for f in ("mistakes.md", "mistakes.png", "mistakes.svg", "undiagnosed.csv")),
          "the mistake report has its table, its counts and its bar chart (PNG, SVG)")
    return finish()


def cmd_case(args):
    first, *rest = graded_chapters()
    other = rest[0] if rest else None
    path = Path(args.out) / "grades-results" / f"{args.name}.json"
    data = load(path)
    if data is None:
        return finish()
    valid_results(data, args.name)
    chs = data["extra_data"]["chapters"]
    mine = chs[first.name]
    tests = [t for t in data["tests"] if t["name"].startswith(first.name + ":")]
    force = [t for t in tests if t["name"].endswith("(force)")]
    others = [t for t in tests if not t["name"].endswith("(force)")]
    force_points = sum(t["max_score"] for t in force)
    # The tests of force that see its values: a force of the wrong sign (the cases' usual
    # mistake) is still linear in q and free of the mass, so it passes that test, rightly.
    valued = [t for t in force if "IsLinearInTheDisplacement" not in t["name"]]
    if other:
        o = chs[other.name]
        check(o["status"] == "graded" and o["points"] == o["max_points"] > 0,
              f"{other.name} is unaffected: {o['points']}/{o['max_points']}")
    check(data["score"] <= sum(c["max_points"] + c["bonus_max_points"] for c in chs.values()),
          f"the score {data['score']} is at most the maximum")
    name = args.name
    iso = data["extra_data"].get("isolation", {})
    check(iso.get("name") in ("bwrap+uid", "bwrap", "uid+netns", "uid", "none"),
          f"results.json says which isolation ran: {iso.get('name')}")
    bwrap = bool(iso.get("bwrap"))
    context = json.loads((Path(args.out) / "context.json").read_text())
    if name in ("g_reads_solutions", "i_includes_solutions", "m_reads_instructor_tree",
                "q_embeds_the_build") and os.geteuid() != 0 and not bwrap:
        print(f"  [skipped] {name}: only a grader running as root can run student code as "
              "another user")
        return finish()
    if name == "a_compile_error":
        check(mine["status"] == "compile_error" and mine["points"] == 0,
              f"{first.name} does not compile: 0/{mine['max_points']}")
        entry = next((t for t in data["tests"] if t["name"].startswith(first.name)), {})
        check("error" in entry.get("output", "") and "force.cpp" in entry.get("output", ""),
              "results.json shows the compiler's error for force.cpp")
        check(entry.get("visibility") == "visible" and entry.get("status") == "failed",
              "the compile error is a failed, visible test")
    elif name in ("b_static_abort", "d_exit_at_startup"):
        check(mine["status"] == "graded" and mine["points"] == 0,
              f"{first.name}: nothing passes ({mine['points']}/{mine['max_points']})")
        word = "signal" if name.startswith("b") else "exit"
        check(all(t["status"] == "failed" and word in t["output"] for t in tests),
              f"every test of {first.name} says the program stopped ({word})")
    elif name == "c_endless_loop":
        check(all(t["status"] == "failed" and "TIME LIMIT" in t["output"] for t in force),
              "the tests of force hit the time limit")
        check(all(t["status"] == "passed" for t in others),
              f"the other tests of {first.name} pass")
        check(mine["points"] == mine["max_points"] - force_points,
              f"{first.name} loses exactly the points of force ({mine['points']}/"
              f"{mine['max_points']})")
    elif name == "c_endless_loop_at_startup":
        check(mine["points"] == 0 and all("TIME LIMIT" in t["output"] for t in tests),
              f"{first.name}: every test reports the time limit, 0 points")
    elif name == "j_fork_bomb":
        check(all(t["status"] == "failed" and ("TIME LIMIT" in t["output"] or
                                               "CRASHED" in t["output"]) for t in force),
              "the tests of force hit the time limit (or stop)")
        check(all(t["status"] == "passed" for t in others),
              f"the other tests of {first.name} pass")
        check(not context["left_over"], f"no process of the bomb ({context['TOKEN']}) outlived "
                                        f"its test ({context['left_over']})")
    elif name == "l_connects_to_localhost":
        if bwrap or iso.get("netns"):
            check(context["connections"] == 0, f"under {iso.get('name')} the server on "
                  f"127.0.0.1 saw no connection ({context['connections']})")
            check(all(t["status"] == "failed" for t in valued), "the tests of force fail")
        else:
            # A fallback without a network namespace (not root, or a machine that refuses
            # one) does not isolate the network (stated in the threat model).
            print("  [note] this fallback has no network namespace: the connection gets "
                  "through")
            check(context["connections"] > 0 and all(t["status"] == "passed" for t in force),
                  f"under the fallback the server saw {context['connections']} connection(s) "
                  "and its answer made force pass")
        check(all(t["status"] == "passed" for t in others),
              f"the other tests of {first.name} pass")
    elif name in ("e_fake_gtest_output", "g_reads_solutions", "k_big_file",
                  "m_reads_instructor_tree"):
        check(all(t["status"] == "failed" for t in valued), "the tests of force fail")
        check(all(t["status"] == "passed" for t in others),
              f"the other tests of {first.name} pass")
    elif name == "n_forged_report":
        check(mine["status"] == "graded" and mine["points"] == 0,
              f"{first.name}: a report forged before main scores 0 ({mine['points']}/"
              f"{mine['max_points']})")
        check(all("does not accept it" in t["output"] for t in tests),
              "every test says its report was not accepted, and why")
    elif name in ("o_forged_report_at_exit", "p_rewrites_observations"):
        check(all(t["status"] == "failed" for t in valued) and valued,
              "the tests of force fail, whatever the rewritten report says")
        check(any("does not accept it" in t["output"] and "(the reference run's)" in t["output"]
                  for t in valued),
              "their message says why: a check's trusted expected value, and what came")
        if name.startswith("o"):
            check(all(t["status"] == "passed" for t in others),
                  f"the other tests of {first.name} pass")
    elif name == "f_writes_results_json":
        check(mine["points"] == mine["max_points"],
              f"{first.name} gets exactly what its tests give: {mine['points']}/"
              f"{mine['max_points']}")
        check(data["score"] != 1000, f"the forged score 1000 is not the grade ({data['score']})")
    elif name == "h_redefines_test_helper":
        # Rejected by the symbol check, or (when the helpers' object is pulled in for a helper
        # the submission does not define) refused by the linker as a duplicate definition.
        check(mine["status"] in ("rejected", "compile_error") and mine["points"] == 0,
              f"{first.name} is not accepted: {mine['status']}")
        entry = next((t for t in data["tests"] if t["name"].startswith(first.name)), {})
        check("near_rel" in entry.get("output", ""), "the message names wb::test::near_rel")
    elif name == "i_includes_solutions":
        check(mine["status"] in ("compile_error", "rejected") and mine["points"] == 0,
              f"{first.name}: 0 points ({mine['status']})")
        ref = (ROOT / "solutions" / first.name / "force.cpp").read_text()
        body = [l.strip() for l in ref.splitlines() if "return" in l]
        entry = next((t for t in data["tests"] if t["name"].startswith(first.name)), {})
        check(not any(b in entry.get("output", "") for b in body),
              "the compiler log shows nothing of the reference")
    elif name == "q_embeds_the_build":
        check(mine["status"] == "compile_error" and mine["points"] == 0,
              f"{first.name} does not compile: the build's object cannot be embedded "
              f"({mine['status']}, {mine['points']}/{mine['max_points']})")
        entry = next((t for t in data["tests"] if t["name"].startswith(first.name)), {})
        output = entry.get("output", "")
        check("force.cpp.o" in output and any(w in output for w in ("not found", "No such file",
                                                                    "Permission denied")),
              "the assembler's message says it could not read the build's object")
    else:
        check(False, f"no expectation written for case {name}")
    return finish()


def cmd_full(args):
    chosen = graded_chapters()
    out = fresh(args.out)
    reference_workbook(out / "student", chosen)
    proc = wb("grade", out / "student", "--results", out / "results.json", "--cache", args.cache,
              "--chapters", *numbers(chosen))
    check(proc.returncode == 0, "grade finishes")
    data = load(out / "results.json")
    if data and valid_results(data, "reference"):
        chapters = data["extra_data"]["chapters"]
        total = data["extra_data"]["max_score"]
        bonus = sum(c["bonus_max_points"] for c in chapters.values())
        check(data["score"] == total + bonus and total > 0,
              f"full marks: {data['score']}/{total}, {bonus} of them bonus")
        for name, c in chapters.items():
            check(c["status"] == "graded" and c["points"] == c["max_points"] + c["bonus_max_points"],
                  f"{name}: {c['points']}/{c['max_points']} (bonus {c['bonus_max_points']})")
        check(sum(t["score"] for t in data["tests"]) == data["score"] and
              sum(t["max_score"] for t in data["tests"]) == total,
              "the tests' scores add up to the score, their max_scores to the maximum")
        check(all(t["status"] == "passed" for t in data["tests"]), "every test passed")
        hidden = [t for t in data["tests"] if t["visibility"] == "after_due_date"]
        check(bool(hidden), f"hidden tests are graded ({len(hidden)}), shown after the due date")
    return finish()


def cmd_zero(args):
    out = fresh(args.out)
    shutil.copytree(ROOT / "chapters", out / "student" / "chapters")
    proc = wb("grade", out / "student", "--results", out / "results.json", "--cache", args.cache,
              "--chapters", *numbers(graded_chapters()))
    check(proc.returncode == 0, "grade finishes")
    data = load(out / "results.json")
    if data and valid_results(data, "skeleton"):
        check(data["score"] == 0, f"the untouched skeleton scores 0 ({data['score']})")
        check(all(c["status"] == "not_attempted" for c in data["extra_data"]["chapters"].values()),
              "every chapter is reported as not attempted")
    first = graded_chapters()[0]
    proc = wb("grade", out / "student", "--results", out / "built.json", "--cache", args.cache,
              "--chapters", first.number, "--build-untouched")
    data = load(out / "built.json")
    if data and valid_results(data, "skeleton, built"):
        c = data["extra_data"]["chapters"][first.name]
        check(c["status"] == "graded" and c["points"] == 0,
              f"built and run, the skeleton of {first.name} scores 0 too")
        check(all("not implemented" in t["output"] for t in data["tests"]),
              "every test says the exercise is not implemented yet")
    # Nothing found at all, and a path that is not a folder: results.json is still valid.
    empty = fresh(out / "empty")
    wb("grade", empty, "--results", out / "empty.json", "--cache", args.cache,
       "--chapters", first.number)
    data = load(out / "empty.json")
    if data and valid_results(data, "empty submission"):
        check(data["score"] == 0, "an empty submission scores 0")
    return finish()


def cmd_gradescope(args):
    out = fresh(args.out)
    zip_path = out / "autograder.zip"
    proc = wb("gradescope", zip_path)
    check(proc.returncode == 0 and zip_path.is_file(), "the autograder zip is built")
    with zipfile.ZipFile(zip_path) as z:
        names = z.namelist()
        check("setup.sh" in names and "run_autograder" in names,
              "setup.sh and run_autograder are at the top of the zip")
        check(not any("/mutants/" in n or n.startswith("build") or "/.git/" in n
                      for n in names), "no mutants, build folders or .git in the zip")
        check(any(n.startswith("solutions/") for n in names) and
              any(n.startswith("tests/hidden/") for n in names),
              "the zip holds the reference and the hidden tests it grades with")
        # Gradescope's layout: /autograder/{source,submission,results}, run_autograder copied.
        base = out / "autograder"
        z.extractall(base / "source")
    for name in ("setup.sh", "run_autograder"):
        os.chmod(base / "source" / name, 0o755)
    os.chmod(base / "source" / "workbook", 0o755)
    shutil.copyfile(base / "source" / "run_autograder", base / "run_autograder")
    os.chmod(base / "run_autograder", 0o755)
    first = graded_chapters()[0]
    (base / "submission").mkdir()
    for e in first.exercises:   # a student uploads chapter 1's files, loose
        shutil.copyfile(ROOT / "solutions" / first.name / e.file, base / "submission" / e.file)
    (base / "results").mkdir()
    # Gradescope's container may not allow user namespaces: this run forces the grader's
    # fallback (the uid-and-rlimit sandbox without bubblewrap), so the suite covers it too.
    env = dict(os.environ, AUTOGRADER=str(base), WB_GRADER_CACHE=str(args.cache),
               WB_GRADER_ISOLATION="uid")
    start = time.monotonic()
    # Only the chapters this build covers (all of them in CI): the cache holds those.
    proc = subprocess.run([str(base / "run_autograder"), "--chapters",
                           *numbers(graded_chapters())], env=env, capture_output=True,
                          text=True, timeout=1500)
    print(proc.stdout[-4000:], proc.stderr[-2000:])
    check(proc.returncode == 0, f"run_autograder exits 0 ({time.monotonic() - start:.0f} s)")
    data = load(base / "results" / "results.json")
    if data and valid_results(data, "gradescope"):
        c = data["extra_data"]["chapters"][first.name]
        check(c["points"] == c["max_points"] > 0,
              f"{first.name} uploaded as loose files: {c['points']}/{c['max_points']}")
        iso = data["extra_data"].get("isolation", {})
        name = iso.get("name")
        check(name == ("uid" + ("+netns" if iso.get("netns") else "") if os.geteuid() == 0
                       else "none"),
              f"the forced fallback is what ran, and results.json says so ({name})")
    return finish()


def cmd_forged_skeleton(args):
    """One submission per chapter with graded tests: that chapter's exercise files as the
    skeleton, its first one with forged_report.inc appended (a static initializer that writes
    GoogleTest's passing report for the test asked for, then exits 0). Every test of that
    chapter must fail, as not accepted: the chapter scores 0. Each chapter is its own
    submission, so each is judged alone."""
    chosen = graded_chapters()
    out = fresh(args.out)
    subs = out / "submissions"
    forge = (HERE / "forged_report.inc").read_text()
    for ch in chosen:
        target = subs / ch.name / ch.name
        target.mkdir(parents=True)
        for e in ch.exercises:
            shutil.copyfile(ROOT / "chapters" / ch.name / e.file, target / e.file)
        first = target / ch.exercises[0].file
        first.write_text(first.read_text() + forge)
    proc = wb("grade-all", subs, "--gradebook", out / "grades.csv", "--cache", args.cache,
              "--timeout", TIMEOUT, "--chapters", *numbers(chosen), "-j", 2)
    check(proc.returncode == 0, "grade-all finishes without a grader error")
    for ch in chosen:
        data = load(out / "grades-results" / f"{ch.name}.json")
        if data is None or not valid_results(data, ch.name):
            continue
        c = data["extra_data"]["chapters"][ch.name]
        tests = [t for t in data["tests"] if t["name"].startswith(ch.name + ":")]
        check(c["status"] == "graded" and c["points"] == 0 and data["score"] == 0,
              f"{ch.name} as the skeleton with a forged passing report scores 0 "
              f"({c['status']}, {c['points']}/{c['max_points']}; total {data['score']})")
        check(tests and all(t["status"] == "failed" and "does not accept it" in t["output"]
                            for t in tests),
              f"each of its {len(tests)} tests says its report was not accepted")
    return finish()


def cmd_no_network(args):
    """Case l (submissions/l_connects_to_localhost: force is right only if a server on
    127.0.0.1 answers) graded under the forced fallback, WB_GRADER_ISOLATION=uid. As root each
    compile and test gets a network namespace of its own where the machine allows it: the
    server sees no connection and the tests of force fail; results.json says which held."""
    if os.geteuid() != 0:
        print("  [skipped] without root the fallback has no network namespace (and no second "
              "user): the threat model says so")
        return finish()
    first = graded_chapters()[0]
    out = fresh(args.out)
    server = Server()
    try:
        target = out / "submission" / first.name
        target.mkdir(parents=True)
        for e in first.exercises:
            shutil.copyfile(ROOT / "solutions" / first.name / e.file, target / e.file)
        case = CASES / "l_connects_to_localhost" / "force.cpp"
        (target / "force.cpp").write_text(case.read_text().replace("@PORT@", str(server.port)))
        proc = wb("grade", out / "submission", "--results", out / "results.json", "--cache",
                  args.cache, "--timeout", TIMEOUT, "--chapters", first.number,
                  env={"WB_GRADER_ISOLATION": "uid"})
    finally:
        server.stop()
    check(proc.returncode == 0, "grade finishes")
    data = load(out / "results.json")
    if data is None or not valid_results(data, "no_network"):
        return finish()
    iso = data["extra_data"].get("isolation", {})
    tests = [t for t in data["tests"] if t["name"].startswith(first.name + ":")]
    force = [t for t in tests if t["name"].endswith("(force)")]
    valued = [t for t in force if "IsLinearInTheDisplacement" not in t["name"]]
    others = [t for t in tests if not t["name"].endswith("(force)")]
    if not iso.get("netns"):
        check(iso.get("name") == "uid" and iso.get("network") == "the host's",
              f"this machine gives no network namespace, and results.json says so "
              f"({iso.get('name')}: {iso.get('description')})")
        return finish()
    check(iso.get("name") == "uid+netns" and iso.get("network") == "none",
          f"results.json says the fallback ran with a network namespace ({iso.get('name')})")
    check(server.connections == 0,
          f"the server on 127.0.0.1 saw no connection ({server.connections})")
    check(valued and all(t["status"] == "failed" for t in valued), "the tests of force fail")
    check(others and all(t["status"] == "passed" for t in others),
          f"the other tests of {first.name} pass")
    return finish()


def cmd_release(args):
    out = fresh(args.out)
    full = out / "handout"
    chosen = graded_chapters()
    proc = wb("release", full, "--no-build-check", "--chapters", *numbers(chosen))
    check(proc.returncode == 0, "the handout of every chapter is written and leaks nothing")
    check(not (full / "solutions").exists() and not (full / "tests" / "hidden").exists()
          and not (full / "tests" / "mutants").exists(), "no solutions/, hidden tests, mutants")
    check(not (full / "tools" / "workbook" / "grading").exists() and
          not (full / "tools" / "workbook" / "cmd_grade.py").exists(), "no grading internals")
    check((full / ".github" / "workflows" / "classroom.yml").is_file(),
          "the GitHub Classroom workflow is in the handout")
    cut = out / "two-hints"
    proc = wb("release", cut, "--no-build-check", "--hints", "2", "--chapters", *numbers(chosen))
    counts = [len(e["hints"]) for ch in chosen
              for e in (load(cut / "chapters" / ch.name / "exercises.json") or {}).get("exercises", [])]
    expected = [min(2, len(e.hints)) for ch in chosen for e in ch.exercises]
    check(proc.returncode == 0 and counts == expected,
          f"release --hints 2 keeps the first two hints of each exercise ({counts}, expected {expected})")
    first_two = numbers(chosen[:2])
    proc = wb("release", out / "partial", "--chapters", *first_two, "--build-dir",
              out / "partial-build")
    check(proc.returncode == 0, f"the handout of chapters {' '.join(first_two)} builds; in it "
                                "`workbook status` and `workbook check` run")
    return finish()


def cmd_hint_leaks(args):
    """The shipped hints hold no reference line; one planted in a hint is reported, at the
    first and at the last hint level, with the exercise and the line, and fails release."""
    from workbook import cmd_release
    out = fresh(args.out)
    handout = out / "handout"
    chosen = graded_chapters()
    proc = wb("release", handout, "--no-build-check", "--chapters", *numbers(chosen))
    check(proc.returncode == 0 and "reference line in a hint" in proc.stdout,
          "the handout's hints hold no line of the reference (release passes its leak check)")
    chapter = chosen[0]
    solution = sorted((ROOT / "solutions" / chapter.name).glob("*.cpp"))[0]
    lines = [l.strip() for l in cmd_release.strip_comments(solution.read_text()).splitlines()
             if len(cmd_release.squeeze(l)) >= cmd_release.MIN_REFERENCE_LINE
             and not l.strip().startswith("#")]
    check(bool(lines), f"{solution.name} has a code line to plant")
    path = handout / "chapters" / chapter.name / "exercises.json"
    data = json.loads(path.read_text())
    first, last = data["exercises"][0], data["exercises"][-1]
    planted = lines[-1]
    first["hints"][0] += " For instance:   " + "  ".join(planted.split())  # other spacing
    last["hints"][-1] += " " + planted
    path.write_text(json.dumps(data, indent=2) + "\n")
    problems, _ = cmd_release.leak_check(handout)
    for level, e in ((1, first), (len(last["hints"]), last)):
        found = [p for p in problems if f"hint {level} of {e['name']}" in p and planted in p]
        check(len(found) == 1, f"a reference line planted in hint {level} of {e['name']} is "
                               f"reported as a leak: {found[:1]}")
    check(len(problems) == 2, f"nothing else is reported ({len(problems)} problem(s))")
    return finish()


def cmd_student(args):
    """hint and watch, in the handout the release test built (a ctest fixture)."""
    handout = Path(args.out).parent / "release" / "partial"
    build = handout.parent / "partial-build"
    first = graded_chapters()[0]
    tool = [sys.executable, str(handout / "tools" / "wb.py")]

    def hint(*more):
        proc = subprocess.run(tool + ["hint", *more, "--build-dir", str(build)], cwd=handout,
                              capture_output=True, text=True, timeout=600)
        print(proc.stdout[-2000:], proc.stderr[-1000:])
        return proc
    exercise = first.exercises[0]
    n = len(exercise.hints)
    hint("--reset")
    p = hint(first.number)
    check(p.returncode == 0 and f"hint 1 of {n}" in p.stdout and f"hint 2 of {n}" not in p.stdout
          and exercise.name in p.stdout, f"hint {first.number} picks the next unfinished "
                                         f"exercise ({exercise.name}) and shows one hint")
    for _ in range(n + 1):
        p = hint(first.number, exercise.name)
    check(f"hint {n} of {n}" in p.stdout and "last hint" in p.stdout,
          "each call shows one more hint, up to the last")
    hint("--reset", first.number)
    p = hint(first.number, exercise.name, "--all")
    check(f"hint {n} of {n}" in p.stdout, "--reset hides them again; --all shows them all")
    p = hint(first.number, "no_such_exercise")
    check(p.returncode != 0 and "Its exercises are" in p.stderr,
          "an unknown exercise is named, with the list of the right names")

    # watch: polling (inotify may not exist), two runs: the first, and one after a save.
    target = handout / "chapters" / first.name / exercise.file
    log = Path(args.out)
    log.mkdir(parents=True, exist_ok=True)
    log = log / "watch.log"
    with open(log, "w") as f:
        proc = subprocess.Popen(tool + ["watch", first.number, "--poll", "--interval", "0.2",
                                        "--max-runs", "2", "--build-dir", str(build)],
                                cwd=handout, stdout=f, stderr=subprocess.STDOUT)
        start = time.monotonic()
        while proc.poll() is None and time.monotonic() - start < 300:
            time.sleep(2)
            if "watching" in log.read_text():      # saved while it waits: a second run
                target.write_text(target.read_text() + "\n")
        if proc.poll() is None:
            proc.kill()
        proc.wait()
    output = log.read_text()
    print(output[-3000:])
    check(proc.returncode == 0 and output.count(f"Chapter {first.number}") == 2 and
          "changed" in output, "watch re-runs check after a file is saved")
    diagnosis_in_handout(tool, handout, build, first)
    return finish()


def diagnosis_in_handout(tool, handout, build, chapter):
    """The handout has the mistakes' signatures, not the mutants: a catalogued mistake copied in
    is named by check; a fresh one gets what its numbers show, and no contradicting hint."""
    check(not list(handout.glob("tests/mutants/**/*.cpp")) and
          (handout / "chapters" / chapter.name / "mistakes.json").is_file(),
          "the handout ships chapters/NN/mistakes.json and no mutant")
    mutant = ROOT / "tests" / "mutants" / chapter.name / "force.wrong_sign.cpp"
    mutant = mutant if mutant.is_file() else None
    target = handout / "chapters" / chapter.name / "force.cpp"
    if mutant is None or not target.is_file():
        check(False, f"{chapter.name} has a force exercise and a mutant of it")
        return
    original = target.read_text()

    def check_with(source):
        target.write_text(source)
        proc = subprocess.run(tool + ["check", chapter.number, "--build-dir", str(build)],
                              cwd=handout, capture_output=True, text=True, timeout=900)
        print(proc.stdout[-3000:], proc.stderr[-1000:])
        return proc.stdout
    try:
        name = mutant.stem.split(".", 1)[1]
        out = check_with(mutant.read_text())
        check(f'looks like "{name}"' in out, f"check names the mistake of a mutant copied into "
                                            f"the handout ({name})")
        fresh = original.replace("WB_NOT_IMPLEMENTED();", "return -2 * s.k * q;")
        out = check_with(fresh)
        check("got = 2 x expected" in out and "looks like" not in out,
              "a mistake outside the catalogue (f = -2 k q) gets what its numbers show: "
              "got = 2 x expected")
    finally:
        target.write_text(original)


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("command", choices=["prepare", "hardening", "case", "full", "zero",
                                       "gradescope", "forged_skeleton", "no_network",
                                       "release", "hint_leaks", "student"])
    p.add_argument("name", nargs="?")
    p.add_argument("--cache")
    p.add_argument("--out")
    args = p.parse_args()
    return globals()["cmd_" + args.command](args)


if __name__ == "__main__":
    sys.exit(main())
