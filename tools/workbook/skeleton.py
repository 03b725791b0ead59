"""Fingerprints of the untouched exercise files (chapters/skeleton.sha256, in sha256sum's
format), so that `status` knows a chapter nobody has started without building it: every graded
test fails on the untouched skeleton, which `verify` proves, so its row is known in advance.
`verify --write-signatures` writes the file, and plain `verify` says when it is stale. A stale
or missing fingerprint only costs time: the chapter is then built and run as any other."""
import hashlib

from .common import ROOT

FILE = ROOT / "chapters" / "skeleton.sha256"


def _digest(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def exercise_files(chapter):
    return [chapter.folder / e.file for e in chapter.exercises]


def fingerprints(chapters):
    """The sha256sum lines of the chapters' exercise files as they are now."""
    return "".join(f"{_digest(p)}  {p.relative_to(ROOT).as_posix()}\n"
                   for ch in chapters for p in exercise_files(ch) if p.is_file())


def recorded():
    """{chapters/NN_name/file.cpp: sha256} from chapters/skeleton.sha256 ({} without it)."""
    if not FILE.is_file():
        return {}
    out = {}
    for line in FILE.read_text().splitlines():
        digest, _, path = line.partition("  ")
        if digest and path:
            out[path] = digest
    return out


def untouched(chapter, known=None):
    """Is every exercise file of the chapter byte for byte the skeleton it was handed out as?"""
    known = recorded() if known is None else known
    files = exercise_files(chapter)
    return bool(files) and all(
        p.is_file() and known.get(p.relative_to(ROOT).as_posix()) == _digest(p) for p in files)
