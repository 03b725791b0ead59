"""Running untrusted code: the student's compiles and the student's test programs.

Two layers, each used where the machine allows it (see isolation()):

* bubblewrap (`bwrap`, Debian's package bubblewrap): the process gets its own mount, PID,
  network, IPC and UTS namespaces. Only the system folders (/usr, /etc and the /bin, /lib...
  links) are mounted, read-only, plus what the process needs: for a test its private folder
  (the program, read-only; its working folder, a small tmpfs; the report file), for a compile
  the student's chapters/ folder of the slot (read-only) and the compile's output folder.
  The instructor tree, the slot's solutions and build, other users' files, /tmp and the
  network are not there at all. The PID namespace dies with the test, and every process
  forked in it with it.
* As root, each test and each student compile runs as a fresh, otherwise unused user id (there
  is no need for it to exist in /etc/passwd): it owns only its test's private folder, cannot
  read the instructor tree, the build slot or the other chapters' programs, and once the test
  is over every process of that uid is killed (kill(-1) sent *as* that uid reaches exactly
  its own processes). Without root there is no second user. Without bubblewrap, each also gets
  a network namespace of its own (unshare(CLONE_NEWNET) as root, before the uid is dropped, as
  util-linux's `unshare --net` does), where the machine allows it (probed once): only a loopback
  of its own, down, so nothing on the host or beyond can be reached.
Limits (time, CPU, memory, file size, open files, processes) apply in every case. Where
bubblewrap cannot create its namespaces (no user namespaces for unprivileged users, as in
many containers; detected once by a trivial bwrap run as the sandbox user), the uid layer
alone runs, with its network namespace: the fallback. WB_GRADER_ISOLATION=uid forces the
fallback, =bwrap insists on bubblewrap (an error where it cannot run). See grading/__init__.py
for the threat model.
"""
import errno
import fcntl
import json
import os
import pwd
import secrets
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path

try:
    from ..limits import ISOLATED, drop as _drop, limits
except ImportError:   # the grading build's compiler launcher: a copy run as a script, limits.py beside it
    from limits import ISOLATED, drop as _drop, limits
UID_RANGE = range(52000, 60000)   # Debian's normal-user range, high end; checked unused
UID_LOCKS = Path("/run/wb-grader-uids") if Path("/run").is_dir() else Path("/tmp/wb-grader-uids")
OUTPUT_LIMIT = 64 * 1024          # what we keep of a test's stdout+stderr
FILE_LIMIT = 64 * 1024 * 1024     # largest file a test may write (RLIMIT_FSIZE)
REPORT_LIMIT = 16 * 1024 * 1024
TMPFS_LIMIT = 256 * 1024 * 1024   # a test's working folder and /tmp under bubblewrap
ISOLATION_ENV = "WB_GRADER_ISOLATION"   # auto (default) | bwrap | uid (the fallback)


# ---------------------------------------------------------------- user ids

def _uid_has_processes(uid):
    """Does any live process run as `uid`? A zombie does not count: it runs nothing and holds
    nothing but its pid. Zombies of `uid` that are our own children are reaped on the way:
    bubblewrap's init inside the sandbox outlives bwrap for a moment and, with the grader as
    child subreaper (see _become_subreaper), is reparented to us; otherwise it would wait for
    the machine's init, which may reap slowly (seconds) or never (a container's pid 1)."""
    me = str(os.getpid())
    for entry in os.scandir("/proc"):
        if not entry.name.isdigit():
            continue
        try:
            if entry.stat().st_uid != uid:
                continue
            with open(f"/proc/{entry.name}/stat") as f:
                state, parent = f.read().rsplit(")", 1)[1].split()[:2]
        except OSError:
            continue        # gone meanwhile
        if state not in "ZX":
            return True
        if parent == me:
            try:
                os.waitpid(int(entry.name), os.WNOHANG)
            except ChildProcessError:
                pass
    return False


def _become_subreaper():
    """Orphaned descendants of the grader (bubblewrap's init) are reparented to the grader,
    which reaps them (Linux prctl PR_SET_CHILD_SUBREAPER; a no-op elsewhere)."""
    try:
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(36, 1, 0, 0, 0)   # PR_SET_CHILD_SUBREAPER
    except (OSError, AttributeError):
        pass


class UserId:
    """A uid (and gid of the same number) reserved for one test or one build. The reservation
    is an flock'ed file, so parallel graders on one machine never share a uid."""

    _local = set()
    _lock = threading.Lock()
    _subreaper = False

    def __init__(self):
        if not ISOLATED:
            raise RuntimeError("only root can switch user ids")
        if not UserId._subreaper:
            _become_subreaper()
            UserId._subreaper = True
        UID_LOCKS.mkdir(mode=0o700, exist_ok=True)
        st = UID_LOCKS.stat()
        if st.st_uid != 0 or st.st_mode & 0o077:
            raise RuntimeError(f"{UID_LOCKS} must be owned by root with mode 0700")
        for _ in range(200):
            uid = UID_RANGE.start + secrets.randbelow(len(UID_RANGE))
            with UserId._lock:
                if uid in UserId._local:
                    continue
                try:
                    pwd.getpwuid(uid)
                    continue          # a real account: never borrow it
                except KeyError:
                    pass
                fd = os.open(UID_LOCKS / str(uid), os.O_CREAT | os.O_RDWR, 0o600)
                try:
                    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                except OSError:
                    os.close(fd)
                    continue
                if _uid_has_processes(uid):
                    os.close(fd)
                    continue
                UserId._local.add(uid)
                self.uid, self._fd = uid, fd
                return
        raise RuntimeError("no free user id for the sandbox in "
                           f"{UID_RANGE.start}-{UID_RANGE.stop - 1}")

    def kill_all(self):
        """SIGKILL to every process of this uid (sent as the uid itself). Under bubblewrap the
        PID namespace has already killed them all when the sandbox's init ended (no process can
        leave its namespace), so a uid with no live process left needs nothing sent; without
        bubblewrap the kill comes first, since a process that forks and exits over and over
        can slip through a scan of /proc (nor while isolation() is still being decided)."""
        uid = self.uid
        if _isolation is not None and _isolation.bwrap and not _uid_has_processes(uid):
            return

        for _ in range(3):
            _kill_as(uid)
            if not _uid_has_processes(uid):
                return
            time.sleep(0.05)

    def release(self):
        self.kill_all()
        with UserId._lock:
            UserId._local.discard(self.uid)
        os.close(self._fd)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()


def _kill_as(uid):
    """kill(-1, SIGKILL) from a child that has become `uid`: every process of the uid dies (but
    the child). A bare fork, not subprocess's preexec_fn plus an exec: a few ms, not 30-60."""
    pid = os.fork()
    if pid == 0:
        try:
            _drop(uid)
            os.kill(-1, signal.SIGKILL)
        except BaseException:
            pass
        os._exit(0)
    os.waitpid(pid, 0)


# ---------------------------------------------------------------- bubblewrap

@dataclass
class Isolation:
    bwrap: bool          # bubblewrap namespaces around every student process
    uid: bool            # a throw-away user id per test and per build (root only)
    reason: str = ""     # why bubblewrap is not used, when it is not
    netns: bool = False  # without bubblewrap: a network namespace of its own (root, unshare)
    netns_reason: str = ""   # why not, when the fallback runs without one

    @property
    def name(self):
        """'bwrap+uid', 'bwrap', 'uid+netns', 'uid' or 'none' (results.json's
        extra_data.isolation)."""
        return "+".join(n for n, on in (("bwrap", self.bwrap), ("uid", self.uid),
                                        ("netns", self.netns)) if on) or "none"

    @property
    def network(self):
        """Can the student's processes reach the network? No under bubblewrap or with a
        network namespace of their own."""
        return not (self.bwrap or self.netns)

    def describe(self):
        parts = []
        if self.bwrap:
            parts.append("bubblewrap (no network, private /tmp, nothing of the instructor "
                         "tree visible, its own PID namespace)")
        if self.uid:
            parts.append("a throw-away user id")
        if self.netns:
            parts.append("no network (a network namespace of its own)")
        text = " + ".join(parts) or "your own user id (not root: no second user)"
        text += ", with time, memory, file-size and process limits"
        if not self.bwrap and self.reason:
            text += f"; bubblewrap not used: {self.reason}"
        if self.network:
            text += "; the network is NOT isolated" + \
                (f" ({self.netns_reason})" if self.netns_reason else "")
        return text

    def extra_data(self):
        return {"name": self.name, "bwrap": self.bwrap, "uid": self.uid, "netns": self.netns,
                "network": "the host's" if self.network else "none",
                "description": self.describe()}


_isolation = None
_isolation_lock = threading.Lock()


def _system_mounts():
    """bwrap arguments: the system folders, read-only; the merged-/usr links as links."""
    args = ["--ro-bind", "/usr", "/usr", "--ro-bind", "/etc", "/etc"]
    for top in ("/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"):
        if os.path.islink(top):
            args += ["--symlink", os.readlink(top), top]
        elif os.path.isdir(top):
            args += ["--ro-bind", top, top]
    return args + ["--proc", "/proc", "--dev", "/dev",
                   "--size", str(TMPFS_LIMIT), "--tmpfs", "/tmp"]


def bwrap_argv(argv, ro=(), rw=(), tmpfs=(), chdir=None):
    """The bwrap command line that runs argv with only the system folders, `ro` (read-only)
    and `rw` (writable) paths (each mounted at its own path, in this order), and small tmpfs
    folders at `tmpfs`. No network, its own PID namespace, killed with its parent."""
    args = [shutil.which("bwrap") or "bwrap", "--unshare-all", "--die-with-parent",
            *_system_mounts()]
    for path in ro:
        args += ["--ro-bind", str(path), str(path)]
    for path in tmpfs:
        args += ["--size", str(TMPFS_LIMIT), "--tmpfs", str(path)]
    for path in rw:
        args += ["--bind", str(path), str(path)]
    if chdir:
        args += ["--chdir", str(chdir)]
    return args + ["--", *map(str, argv)]


def _probe_bwrap():
    """'' when bwrap can sandbox a process here, as the sandbox would run it (as a throw-away
    uid when we are root); else the reason."""
    if not shutil.which("bwrap"):
        return "bwrap is not installed (Debian package bubblewrap)"
    user = UserId() if ISOLATED else None
    try:
        proc = subprocess.run(bwrap_argv(["/bin/true"]), stdin=subprocess.DEVNULL,
                              capture_output=True, text=True, errors="replace", timeout=60,
                              preexec_fn=limits(seconds=30, file_bytes=FILE_LIMIT, processes=64,
                                                uid=user.uid if user else None, files=256))
    except (OSError, subprocess.TimeoutExpired) as e:
        return f"bwrap did not run ({e})"
    finally:
        if user:
            user.release()
    if proc.returncode != 0:
        return ("bwrap cannot create its namespaces here (" +
                (proc.stderr.strip().splitlines() or [f"exit {proc.returncode}"])[-1] + ")")
    return ""


def _probe_netns():
    """'' when a process can be given a network namespace of its own here, as the fallback runs
    it (as root, before the uid is dropped: util-linux's `unshare --net`); else the reason."""
    if not ISOLATED:
        return "not root: no network namespace without bubblewrap's user namespace"
    user = UserId()
    try:
        proc = subprocess.run(["/bin/true"], stdin=subprocess.DEVNULL, capture_output=True,
                              timeout=60, preexec_fn=limits(seconds=30, processes=64,
                                                            uid=user.uid, network=False))
    except (OSError, subprocess.SubprocessError) as e:
        return f"no network namespace here ({e})"
    finally:
        user.release()
    return "" if proc.returncode == 0 else f"no network namespace here (exit {proc.returncode})"


def isolation():
    """How student processes are isolated on this machine (decided once per process)."""
    global _isolation
    with _isolation_lock:
        if _isolation is None:
            wanted = os.environ.get(ISOLATION_ENV, "auto").strip().lower() or "auto"
            if wanted not in ("auto", "bwrap", "uid"):
                raise RuntimeError(f"{ISOLATION_ENV}={wanted}: use auto, bwrap or uid")
            reason = f"{ISOLATION_ENV}=uid" if wanted == "uid" else _probe_bwrap()
            if wanted == "bwrap" and reason:
                raise RuntimeError(f"{ISOLATION_ENV}=bwrap, but {reason}")
            netns_reason = _probe_netns() if reason else ""
            _isolation = Isolation(bwrap=not reason, uid=ISOLATED, reason=reason,
                                   netns=bool(reason) and not netns_reason,
                                   netns_reason=netns_reason)
        return _isolation


def _wait_for(proc, timeout):
    """True when `proc` ended within `timeout` seconds. Waits on a pidfd (Linux >= 5.3), which
    wakes at the exit itself; Popen.wait(timeout) polls with sleeps of up to 50 ms, which a
    grader running hundreds of short tests pays on every one."""
    try:
        fd = os.pidfd_open(proc.pid)
    except (AttributeError, OSError):
        try:
            proc.wait(timeout=timeout)
            return True
        except subprocess.TimeoutExpired:
            return False
    try:
        poller = select.poll()
        poller.register(fd, select.POLLIN)
        return bool(poller.poll(max(0, timeout) * 1000))
    finally:
        os.close(fd)


def _kill_group(pid):
    try:
        os.killpg(pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def read_tail(path, limit=OUTPUT_LIMIT):
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            size = f.tell()
            f.seek(max(0, size - limit))
            data = f.read()
    except OSError:
        return ""
    text = data.decode("utf-8", errors="replace")
    return ("[... output cut ...]\n" + text) if size > limit else text


def read_private_bytes(path, limit=REPORT_LIMIT):
    """A file the untrusted side could have tampered with: regular file only, never
    through a symlink, bounded size. None if that does not hold."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
    except OSError:
        return None
    try:
        st = os.fstat(fd)
        if (st.st_mode & 0o170000) != 0o100000 or st.st_size > limit:
            return None
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, 1 << 20)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        return None if size > limit else b"".join(chunks)
    finally:
        os.close(fd)


def read_private(path, limit=REPORT_LIMIT):
    data = read_private_bytes(path, limit)
    return None if data is None else data.decode("utf-8", errors="replace")


# ---------------------------------------------------------------- running tests

@dataclass
class Run:
    returncode: int
    output: str
    timed_out: bool
    seconds: float
    report: str        # the report's text, or None when there was no (valid) report
    observations: str = None   # what the checks observed (observe=True), or None


class TestBox:
    """A folder of test programs and the machinery to run them one test at a time.

        box = TestBox()                      # root-owned, 0711: others may pass, not list
        box.install(path_to_program)         # an execute-only copy in box/bin (0700)
        run = box.run("test_01_x", ["--gtest_filter=A.B"], timeout=30)
    """

    def __init__(self, parent=None):
        self.base = Path(tempfile.mkdtemp(prefix="wb-run-", dir=parent))
        os.chmod(self.base, 0o711)
        self.bin = self.base / "bin"
        self.bin.mkdir(mode=0o700)

    def install(self, program):
        target = self.bin / Path(program).name
        shutil.copyfile(program, target)
        os.chmod(target, 0o711 if ISOLATED else 0o700)
        return target

    def run(self, name, args, timeout=30, memory_mb=2048, report=True, observe=False,
            pass_fds=()):
        """Runs bin/NAME ARGS... in a fresh folder. With report=True a GoogleTest JSON report
        is requested at a random path and returned as text (None if absent or tampered); with
        observe=True the checks' observations too (tests/support/observations.h).
        pass_fds: file descriptors the program inherits (under bubblewrap too)."""
        iso = isolation()
        token = secrets.token_hex(12)
        box = self.base / f"t-{token}"
        work = box / "work"
        out_path = self.base / f"o-{token}"
        user = UserId() if ISOLATED else None
        try:
            box.mkdir(mode=0o700)
            work.mkdir(mode=0o700)
            program = box / name
            try:
                os.link(self.bin / name, program)
            except OSError:
                shutil.copyfile(self.bin / name, program)
                os.chmod(program, 0o711 if ISOLATED else 0o700)
            if user:
                os.chown(box, user.uid, user.uid)
                os.chown(work, user.uid, user.uid)
            report_path = box / f"{secrets.token_hex(16)}.json"
            argv = [str(program), *args, "--gtest_color=no"]
            observed_path = box / f"{secrets.token_hex(16)}.jsonl"
            if report:
                argv.append(f"--gtest_output=json:{report_path}")
            if observe:   # and no expected value leaves the process (observations.h)
                argv += [f"--wb-observations={observed_path}", "--wb-withhold-expected"]
            if iso.bwrap:
                # The box is read-only inside (the program cannot be replaced, nothing big can
                # be left on disk); the working folder is a small tmpfs; the report and the
                # observations files are made here and are the only writable paths of the box.
                writable = []
                for path, wanted in ((report_path, report), (observed_path, observe)):
                    if not wanted:
                        continue
                    fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o600)
                    os.close(fd)
                    if user:
                        os.chown(path, user.uid, user.uid)
                    writable.append(path)
                argv = bwrap_argv(argv, ro=[box], tmpfs=[work], rw=writable, chdir=work)
            env = {"PATH": "/usr/bin:/bin", "HOME": str(work), "TMPDIR": str(work),
                   "LANG": "C.UTF-8"}
            out_fd = os.open(out_path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o600)
            start = time.monotonic()
            try:
                proc = subprocess.Popen(
                    argv, cwd=work, env=env, stdin=subprocess.DEVNULL, stdout=out_fd,
                    stderr=out_fd, close_fds=True, pass_fds=tuple(pass_fds),
                    preexec_fn=limits(memory_mb, timeout, FILE_LIMIT, processes=64,
                                      uid=user.uid if user else None, files=256,
                                      network=not iso.netns))
            finally:
                os.close(out_fd)
            timed_out = not _wait_for(proc, timeout)
            if timed_out:
                _kill_group(proc.pid)
            code = proc.wait()
            seconds = time.monotonic() - start
            _kill_group(proc.pid)
            if user:
                user.kill_all()
            if iso.bwrap and 128 < code < 128 + 65:
                code = -(code - 128)      # bwrap reports a signal as 128 + its number
            if code == -signal.SIGXCPU or (code == -signal.SIGKILL and seconds >= timeout):
                timed_out = True
            text = read_private(report_path) if report else None
            if text == "":
                text = None               # the file we made, never written: no report
            observed = read_private(observed_path) if observe else None
            return Run(code, read_tail(out_path), timed_out, seconds, text, observed)
        finally:
            if user:
                user.release()
            shutil.rmtree(box, ignore_errors=True)
            try:
                os.unlink(out_path)
            except OSError:
                pass

    def close(self):
        shutil.rmtree(self.base, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


# ---------------------------------------------------------------- compiling student code

SANDBOX_ENV = "WB_SANDBOX"   # JSON: {"uid": N, "tmp": dir, "sources": [dirs], "bwrap": bool,
                             #        "netns": bool (without bwrap: unshare the network),
                             #        "pch": {the build's precompiled header: its public copy}}


def compile_main(argv):
    """CMake's compiler launcher in a grading build: `launcher COMPILER ARGS...`.

    A compile of a file under one of the sandboxed source folders (the student's chapters/)
    runs as the build's throw-away uid, in a private temporary folder, with limits (and with
    "bwrap": inside bubblewrap, where only the system folders, the sandboxed source folders,
    read-only, and that temporary folder exist); its object and dependency file are then
    moved into the build folder by us. The student's files are compiled with a precompiled
    header of Eigen and the standard library (CMakeLists.txt): its `-include` of the build's
    header is pointed at the root-owned copy the slot keeps for the sandbox ("pch", made and
    checked by Slot.publish_pch; read-only inside bubblewrap), so that nothing else of the
    build needs to be visible. Any other compile (the reference, the tests) runs as is.
    Without WB_SANDBOX in the environment, everything runs as is."""
    config = os.environ.get(SANDBOX_ENV)
    source = argv[argv.index("-c") + 1] if "-c" in argv else ""
    if not config:
        os.execvp(argv[0], argv)
    config = json.loads(config)
    if not any(os.path.abspath(source).startswith(d.rstrip("/") + "/") for d in config["sources"]):
        os.execvp(argv[0], argv)
    uid = config.get("uid")
    tmp = Path(tempfile.mkdtemp(prefix="cc-", dir=config["tmp"]))
    try:
        args, moves = list(argv), []
        for flag, name in (("-o", "out.o"), ("-MF", "out.d")):
            if flag in args:
                i = args.index(flag) + 1
                moves.append((tmp / name, os.path.abspath(args[i])))
                args[i] = str(tmp / name)
        pch = config.get("pch") or {}
        for i in range(1, len(args)):
            if args[i - 1] == "-include" and args[i] in pch:
                args[i] = pch[args[i]]
        if uid is not None:
            os.chown(tmp, uid, uid)
        env = {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "TMPDIR": str(tmp)}
        if config.get("bwrap"):
            readable = config["sources"] + sorted({os.path.dirname(c) for c in pch.values()})
            args = bwrap_argv(args, ro=readable, rw=[tmp], chdir=tmp)
        try:
            code = subprocess.run(args, cwd=tmp, env=env, stdin=subprocess.DEVNULL,
                                  preexec_fn=limits(4096, 300, 256 << 20, processes=64, uid=uid,
                                                    files=256, network=not config.get("netns")),
                                  timeout=300).returncode
        except subprocess.TimeoutExpired:
            print(f"error: compiling {source} took more than 300 s", file=sys.stderr)
            return 1
        if code != 0:
            return code
        for produced, target in moves:
            blob = read_private_bytes(produced, limit=512 << 20)
            if blob is None:
                print(f"error: the compiler left no {produced.name} for {source}", file=sys.stderr)
                return 1
            Path(target).parent.mkdir(parents=True, exist_ok=True)
            Path(target).write_bytes(blob)
        return 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(compile_main(sys.argv[1:]))
