"""Checks of a compiled submission before its tests run.

includes_outside(): every file a student object was compiled from must lie in chapters/ or
    the system include folders (the compiler's dependency list, from ninja's deps log).
interposed_symbols(): a student object must not define a symbol that the rest of the test
    program defines (test helpers, GoogleTest, given code, earlier chapters, main) or that the
    shared libraries it loads export (GSL, libm, libc, libstdc++): the tests would call the
    student's version. Inline and template copies (weak in both) are the normal C++ way and
    are allowed, except for the test helpers' and GoogleTest's own namespaces.
"""
import subprocess
from pathlib import Path

SYSTEM_INCLUDES = ("/usr/include/", "/usr/lib/gcc/", "/usr/local/include/")
# Mangled prefixes of namespaces a student object must never define anything in.
PROTECTED = ("_ZN7testing", "_ZNK7testing", "_ZN2wb4test", "_ZNK2wb4test", "_ZZN2wb4test",
             "_ZTVN7testing", "_ZTIN7testing", "_ZTVN2wb4test", "_ZTIN2wb4test")
WEAK = set("WwVvu")


def object_path(build_dir, target, source_rel):
    """The object CMake's Ninja generator makes for source `source_rel` of `target`."""
    return Path(build_dir) / "CMakeFiles" / f"{target}.dir" / f"{source_rel}.o"


def dependencies(build_dir, objects):
    """{object: [files it was compiled from]} from ninja's deps log."""
    rel = [str(Path(o).relative_to(build_dir)) for o in objects]
    result = subprocess.run(["ninja", "-C", str(build_dir), "-t", "deps", *rel],
                            capture_output=True, text=True)
    deps, current = {}, None
    for line in result.stdout.splitlines():
        if not line.strip():
            continue
        if not line.startswith(" "):
            current = line.split(":", 1)[0]
            deps[current] = []
        elif current is not None:
            deps[current].append(line.strip())
    return deps


def includes_outside(build_dir, objects, allowed_dirs):
    """[(object, header)] for headers outside `allowed_dirs` (a folder or several: the
    student's chapters/, the copy of the precompiled header) and the system folders."""
    if isinstance(allowed_dirs, (str, Path)):
        allowed_dirs = [allowed_dirs]
    allowed = tuple(str(d).rstrip("/") + "/" for d in allowed_dirs)
    bad = []
    for obj, files in dependencies(build_dir, objects).items():
        for f in files:
            path = f if f.startswith("/") else str((Path(build_dir) / f).resolve())
            if not (path.startswith(allowed) or path.startswith(SYSTEM_INCLUDES)):
                bad.append((obj, f))
    return bad


def defined_symbols(path, dynamic=False):
    """{mangled name: nm type letter} of the symbols `path` defines."""
    args = ["nm", "--defined-only", "-P"] + (["-D"] if dynamic else ["-g"])
    result = subprocess.run(args + [str(path)], capture_output=True, text=True)
    out = {}
    for line in result.stdout.splitlines():
        parts = line.split()
        if len(parts) < 2 or line.endswith(":"):
            continue
        name, kind = parts[0].split("@", 1)[0], parts[1]
        if kind == "U":
            continue
        out.setdefault(name, kind)
    return out


def shared_libraries(program):
    result = subprocess.run(["ldd", str(program)], capture_output=True, text=True)
    libs = []
    for line in result.stdout.splitlines():
        if "=>" in line:
            target = line.split("=>", 1)[1].split("(")[0].strip()
            if target.startswith("/"):
                libs.append(target)
    return libs


def demangle(names):
    if not names:
        return {}
    result = subprocess.run(["c++filt"], input="\n".join(names), capture_output=True, text=True)
    pretty = result.stdout.splitlines()
    return dict(zip(names, pretty)) if len(pretty) == len(names) else {n: n for n in names}


def trusted_symbols(trusted_program, own_reference_objects):
    """{mangled name: nm type}: what the test program defines besides the exercises.
    `trusted_program` is the tests linked with the reference (so it holds everything the
    student's program links but the student's code), with the shared libraries it loads;
    `own_reference_objects` are the reference's objects of the exercises themselves, whose
    symbols the student is of course expected to define. The same for every submission:
    Slot.trusted_symbols keeps it."""
    trusted = defined_symbols(trusted_program)
    for lib in shared_libraries(trusted_program):
        for name, kind in defined_symbols(lib, dynamic=True).items():
            trusted.setdefault(name, kind)
    expected = {}
    for obj in own_reference_objects:
        expected.update(defined_symbols(obj))
    return {n: k for n, k in trusted.items() if n not in expected}


def interposed_symbols(student_objects, trusted):
    """[(object, symbol, what it shadows)] for the student's definitions that would replace
    one of the test program's own (`trusted`, from trusted_symbols)."""
    bad = []
    for obj in student_objects:
        for name, kind in defined_symbols(obj).items():
            if name.startswith(PROTECTED):
                bad.append((obj, name, "the test helpers or GoogleTest"))
            elif name == "main":
                bad.append((obj, name, "the test program's main()"))
            elif name in trusted and not (kind in WEAK and trusted[name] in WEAK):
                bad.append((obj, name, "code the tests rely on (given code, an earlier "
                                       "chapter, the test support or a system library)"))
    if bad:
        pretty = demangle(sorted({b[1] for b in bad}))
        bad = [(o, pretty.get(n, n), what) for o, n, what in bad]
    return bad
