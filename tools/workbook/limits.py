"""Process limits, in one place: every process the workbook starts to run code under test (a
local `check`, the grader's sandbox, the grader's compiles) gets them through limits().
Standard library only: the grading build's compiler launcher runs a copy of this file beside a
copy of grading/sandbox.py."""
import os
import resource

ISOLATED = os.geteuid() == 0     # root: processes can run as throw-away uids


def drop(uid):
    os.setgroups([])
    os.setresgid(uid, uid, uid)
    os.setresuid(uid, uid, uid)


CLONE_NEWNET = 0x40000000      # <sched.h>


def network_unsharer():
    """A function that moves the calling process into a new network namespace (only a loopback
    of its own, down: nothing on the host or beyond can be reached), raising OSError where the
    kernel refuses (without CAP_SYS_ADMIN, or in a container that forbids it). Resolved here, in
    the parent, so that a child between fork and exec only makes the call."""
    if hasattr(os, "unshare"):                        # Python >= 3.12
        return lambda: os.unshare(os.CLONE_NEWNET)
    import ctypes
    libc = ctypes.CDLL(None, use_errno=True)

    def unshare():
        if libc.unshare(CLONE_NEWNET) != 0:
            err = ctypes.get_errno()
            raise OSError(err, f"unshare(CLONE_NEWNET): {os.strerror(err)}")
    return unshare


def own_processes():
    uid = os.getuid()
    count = 0
    for entry in os.scandir("/proc"):
        try:
            count += entry.name.isdigit() and entry.stat().st_uid == uid
        except OSError:
            pass
    return count


def limits(memory_mb=0, seconds=None, file_bytes=None, processes=None, uid=None, files=None,
           network=True):
    """A preexec_fn, the one place where the workbook limits a process it starts: its own
    session (so that its whole group can be killed), with network=False its own network
    namespace (as root: before the uid is dropped), then, as `uid` when given, the limits
    given (address space in MiB, CPU seconds, largest file, processes, open files) and never a
    core file. The local runs of `check` limit only the memory; the sandbox limits everything."""
    unshare = None if network else network_unsharer()
    # RLIMIT_NPROC counts every process of the real uid: a throw-away uid has none but the
    # test's; without root it is our own uid, so the limit is on top of what we already run.
    if processes is not None and uid is None and not ISOLATED:
        processes += own_processes()

    def apply():
        os.setsid()
        if unshare:
            unshare()
        if uid is not None:
            drop(uid)
        if processes is not None and (uid is not None or not ISOLATED):
            resource.setrlimit(resource.RLIMIT_NPROC, (processes, processes))
        if memory_mb:
            resource.setrlimit(resource.RLIMIT_AS, (memory_mb << 20, memory_mb << 20))
        if seconds is not None:
            cpu = int(seconds) + 2
            resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 3))
        if file_bytes is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_bytes, file_bytes))
        if files is not None:
            resource.setrlimit(resource.RLIMIT_NOFILE, (files, files))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply
