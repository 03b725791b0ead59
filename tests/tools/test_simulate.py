"""Tests of `./workbook simulate` (run by ctest, label "simulate"):
  example NAME  data/scenes/NAME.json runs briefly (--duration) and writes every output, non-empty
                (gnuplot-iostream exits 0 even without gnuplot, so the files are what is checked);
                the chapters' reference functions (--textbook) give the same energies and positions
  bad           every scene of tests/tools/scenes/ that must be refused is, with an error naming
                its field and what was expected, and writes nothing; the diverging scene stops
                with its step, the stable-dt bound and what to change
  student       --student on the untouched skeleton names the exercise to write, writes nothing
Usage: test_simulate.py --build-dir BUILD --out DIR {example NAME | bad | student}"""
import argparse
import json
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCENES = Path(__file__).resolve().parent / "scenes"

# fixture -> what its error must say (the field's path, and what was expected or what came)
BAD = {
    "missing_field": ["dt: missing (a required field)", "time step"],
    "wrong_type": ["dt: '0.01' is not of type 'number'"],
    "pin_out_of_range": ["pins[1]", "[0, 29]", "got 30"],
    "unknown_integrator": ["integrator: 'verlet' is not one of", "linearly_implicit"],
    "negative_mass": ["mass.per_vertex: -0.01 is less than or equal to the minimum of 0", "> 0"],
    "malformed_obj": ["mesh.file", "malformed.obj", "vertex 7"],
    "diverging": ["diverged at step", "stable step bound", "What to change", "linearly_implicit"],
    "stiff_cloth_exact": ["stopped before step", "is indefinite", "smallest", '"hessian": "projected"'],
}


def simulate(args, scene, out, *extra):
    cmd = [sys.executable, str(ROOT / "tools" / "wb.py"), "simulate", str(scene), "--no-build",
           "--build-dir", args.build_dir, "--out", str(out), *extra]
    return subprocess.run(cmd, capture_output=True, text=True)


def fail(message, proc=None):
    if proc is not None:
        message += f"\n--- stdout\n{proc.stdout}\n--- stderr\n{proc.stderr}"
    print("FAIL: " + message)
    sys.exit(1)


def nonempty(path):
    return path.is_file() and path.stat().st_size > 0


def example(args, name):
    scene = ROOT / "data" / "scenes" / f"{name}.json"
    out = Path(args.out) / "example" / name
    shutil.rmtree(out, ignore_errors=True)
    duration, fps = 0.2, json.loads(scene.read_text()).get("fps", 30)
    proc = simulate(args, scene, out, "--duration", str(duration))
    if proc.returncode != 0:
        fail(f"{name} did not run", proc)
    frames = int(duration * fps + 1e-9) + 1
    pngs = sorted((out / "frames").glob("frame_*.png"))
    objs = sorted((out / "obj").glob("frame_*.obj"))
    if len(pngs) != frames or len(objs) != frames:
        fail(f"{name}: expected {frames} PNG frames and OBJ files, found {len(pngs)} and {len(objs)}", proc)
    empty = [p.name for p in pngs + objs if not nonempty(p)]
    empty += [f for f in ("energy.csv", "energy.png", "energy.svg", "summary.txt") if not nonempty(out / f)]
    if empty:
        fail(f"{name}: missing or empty: {', '.join(empty)}", proc)
    rows = (out / "energy.csv").read_text().splitlines()
    if rows[0] != "t,T,V_springs,V_gravity,total" or len(rows) != frames + 1:
        fail(f"{name}: energy.csv has header {rows[0]!r} and {len(rows) - 1} rows (expected {frames})")
    values = [float(x) for row in rows[1:] for x in row.split(",")]
    if any(v != v or abs(v) == float("inf") for v in values):
        fail(f"{name}: energy.csv holds a non-finite value")
    vertices = sum(line.startswith("v ") for line in objs[-1].read_text().splitlines())
    if vertices < 2:
        fail(f"{name}: {objs[-1].name} has {vertices} vertices")
    if name not in (out / "summary.txt").read_text() or name not in proc.stdout:
        fail(f"{name}: the summary line does not name the scene", proc)
    video = out / f"{name}.mp4"
    if shutil.which("ffmpeg") and not nonempty(video):
        fail(f"{name}: ffmpeg is installed but {video.name} was not made", proc)
    print(f"ok: {name}: {frames} frames, {vertices} vertices; {proc.stdout.strip().splitlines()[0]}")
    agree_with_textbook(args, name, scene, out, duration)


def numbers(out):
    """energy.csv's values and the last frame's positions, as one list of floats."""
    rows = (out / "energy.csv").read_text().splitlines()[1:]
    last = sorted((out / "obj").glob("frame_*.obj"))[-1]
    return ([float(x) for row in rows for x in row.split(",")] +
            [float(x) for line in last.read_text().splitlines() if line.startswith("v ") for x in line.split()[1:]])


def agree_with_textbook(args, name, scene, fast_out, duration):
    """The fast engine and the chapters' reference functions (--textbook) take the same steps:
    the energies and the positions agree to the fast engine's CG tolerance (1e-8, relative)."""
    out = Path(args.out) / "textbook" / name
    shutil.rmtree(out, ignore_errors=True)
    proc = simulate(args, scene, out, "--duration", str(duration), "--textbook")
    if proc.returncode != 0:
        fail(f"{name} --textbook did not run", proc)
    fast, textbook = numbers(fast_out), numbers(out)
    worst = max(abs(a - b) for a, b in zip(fast, textbook)) if len(fast) == len(textbook) else float("inf")
    if not worst <= 1e-6:
        fail(f"{name}: the fast engine and the textbook path differ by {worst:.3g} (energies, positions; "
             f"tolerance 1e-6)")
    print(f"ok: {name}: the fast engine and the textbook path agree to {worst:.2g}")


def bad(args):
    for name, expected in BAD.items():
        out = Path(args.out) / "bad" / name
        shutil.rmtree(out, ignore_errors=True)
        proc = simulate(args, SCENES / f"{name}.json", out)
        said = proc.stdout + proc.stderr
        if proc.returncode == 0:
            fail(f"{name}: the scene was accepted", proc)
        missing = [e for e in expected if e not in said]
        if missing:
            fail(f"{name}: the error does not say {missing}", proc)
        if out.exists():
            fail(f"{name}: {out} was written although the scene was refused")
        if "Traceback" in said:
            fail(f"{name}: a Python traceback instead of a message", proc)
        print(f"ok: {name}: " + next(l for l in said.splitlines() if expected[0] in l).strip())


def student(args):
    out = Path(args.out) / "student"
    shutil.rmtree(out, ignore_errors=True)
    proc = simulate(args, ROOT / "data" / "scenes" / "hanging_cloth.json", out, "--student", "--duration", "0.1")
    if proc.returncode == 0:
        fail("--student ran on the skeleton", proc)
    if "not implemented yet" not in proc.stderr or "chapters/" not in proc.stderr:
        fail("--student on the skeleton does not name the exercise to write", proc)
    if out.exists():
        fail(f"{out} was written although nothing was simulated")
    print("ok: " + next(l for l in proc.stderr.splitlines() if "not implemented" in l).strip())


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build-dir", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("what", choices=["example", "bad", "student"])
    p.add_argument("name", nargs="?")
    args = p.parse_args()
    if args.what == "example":
        example(args, args.name)
    else:
        globals()[args.what](args)


if __name__ == "__main__":
    main()
