"""`simulate SCENE.json`: a scene file (data/scenes/) checked against its schema, simulated by the
fast engine (or the student's chapters), and written as PNG frames, an MP4 video, an OBJ
sequence, energy.csv and an energy plot."""
import json
import shutil
import subprocess
from pathlib import Path

from .common import DEFAULT_BUILD, ROOT, WorkbookError, cmake_build, exe, say

SCHEMA = ROOT / "data" / "scenes" / "scene.schema.json"


def register(sub):
    p = sub.add_parser("simulate", help="simulate a scene file: PNG frames, MP4, OBJ sequence, energy plot")
    p.add_argument("scene", help="a scene file, e.g. data/scenes/hanging_cloth.json (format: "
                                 "data/scenes/scene.schema.json)")
    p.add_argument("--out", default=None, help="output folder (default plots/out/simulate/NAME/, "
                                               "or plots/out/student/simulate/NAME/ with --student)")
    p.add_argument("--student", action="store_true",
                   help="run your own chapters' code (the textbook path) instead of the fast engine")
    p.add_argument("--textbook", action="store_true",
                   help="run the chapters' functions through their drivers (the reference's; with "
                        "--student, yours), not the fast engine: to compare the two")
    p.add_argument("--duration", type=float, default=None,
                   help="simulate this many seconds instead of the scene's duration (a short try)")
    p.add_argument("--build-dir", default=str(DEFAULT_BUILD))
    p.add_argument("--no-build", action="store_true", help="use what is already built")
    p.set_defaults(func=run)


# ---------------------------------------------------------------- the schema

def field_path(error):
    """jsonschema's path of an error as the scene file spells it: mesh.size[1], pins[2]."""
    text = ""
    for part in error.absolute_path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def describe(error):
    """One error: where, what came, and what the field is (the schema's description)."""
    where = field_path(error)
    if error.validator == "required":
        missing = error.message.split("'")[1]
        where = f"{where}.{missing}" if where else missing
        what = "missing (a required field)"
        desc = error.schema.get("properties", {}).get(missing, {}).get("description")
    elif error.validator == "additionalProperties":
        what = error.message + f"; the fields are: {', '.join(error.schema.get('properties', {}))}"
        desc = None
    elif error.validator is False or error.validator == "false" or "False schema" in error.message:
        what = "this field does not belong to this kind of mesh"
        desc = None
    else:
        what = error.message
        desc = error.schema.get("description")
    return f"{where or '(the file)'}: {what}" + (f" (expected: {desc})" if desc else "")


def check_scene(path):
    """Raises WorkbookError listing every problem of the scene file, before anything runs."""
    try:
        import jsonschema
    except ImportError:
        raise WorkbookError("the scene schema's checker is missing: apt-get install python3-jsonschema "
                            "(./workbook simulate installs it when run as root)")
    try:
        scene = json.loads(Path(path).read_text())
    except OSError as e:
        raise WorkbookError(f"cannot read the scene file {path}: {e.strerror}")
    except json.JSONDecodeError as e:
        raise WorkbookError(f"{path}: not valid JSON: {e.msg} at line {e.lineno}, column {e.colno}")
    validator = jsonschema.Draft202012Validator(json.loads(SCHEMA.read_text()))
    errors = sorted(validator.iter_errors(scene), key=lambda e: (list(map(str, e.absolute_path)), e.message))
    if errors:
        raise WorkbookError(f"{path} is not a valid scene ({SCHEMA.relative_to(ROOT)}):\n" +
                            "\n".join("  " + describe(e) for e in errors[:12]))
    return scene


# ---------------------------------------------------------------- the run

def program(args):
    """The simulate program of the build asked for (the handout, without solutions, has only the
    student's, which is then its reference too)."""
    mode = "student" if args.student or not (ROOT / "solutions").is_dir() else "reference"
    target = f"simulate_{mode}"
    if not args.no_build:
        cmake_build(args.build_dir, targets=[target])
    return exe(Path(args.build_dir) / "apps" / "simulate", target)


def encode_video(frames, fps, video):
    """frames/frame_%04d.png -> an H.264 MP4 at fps, with ffmpeg; False without ffmpeg."""
    if not shutil.which("ffmpeg"):
        return False
    proc = subprocess.run(["ffmpeg", "-y", "-loglevel", "error", "-framerate", str(fps),
                           "-i", str(frames / "frame_%04d.png"), "-c:v", "libx264", "-pix_fmt", "yuv420p",
                           "-movflags", "+faststart", str(video)], capture_output=True, text=True)
    if proc.returncode != 0 or not video.is_file() or video.stat().st_size == 0:
        raise WorkbookError(f"ffmpeg could not make {video}:\n{proc.stderr.strip()}")
    return True


def check_outputs(out, frames):
    """Every output is there and non-empty: gnuplot and its pipe can fail without a word."""
    pngs = sorted((out / "frames").glob("frame_*.png"))
    objs = sorted((out / "obj").glob("frame_*.obj"))
    rows = (out / "energy.csv").read_text().splitlines()[1:] if (out / "energy.csv").is_file() else []
    problems = [f"{what}: {len(found)} of {frames}" for what, found in
                (("PNG frames", pngs), ("OBJ files", objs), ("rows of energy.csv", rows)) if len(found) != frames]
    problems += [f"{p.relative_to(out)} is empty" for p in pngs + objs if p.stat().st_size == 0]
    problems += [f"{name} is missing or empty" for name in ("energy.png", "energy.svg")
                 if not (out / name).is_file() or (out / name).stat().st_size == 0]
    if problems:
        raise WorkbookError(f"the output in {out} is incomplete: " + "; ".join(problems))


def run(args):
    scene_path = Path(args.scene).resolve()
    scene = check_scene(scene_path)
    if args.duration is not None and not args.duration > 0:
        raise WorkbookError(f"--duration must be > 0 (got {args.duration})")
    simulate = program(args)
    name = scene_path.stem
    out = Path(args.out or ROOT / "plots" / "out" / ("student" if args.student else "") / "simulate" / name).resolve()
    cmd = [str(simulate), str(scene_path), "--out", str(out)]
    if args.duration:
        cmd += ["--duration", repr(args.duration)]
    if args.textbook:
        cmd += ["--textbook"]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)   # stderr: its progress and errors
    if proc.returncode != 0:
        raise WorkbookError(f"{args.scene} was not simulated (see above); nothing was written")
    summary = proc.stdout.strip().splitlines()[-1]
    frames = len((out / "energy.csv").read_text().splitlines()) - 1
    check_outputs(out, frames)
    video = out / f"{name}.mp4"
    have_video = encode_video(out / "frames", scene.get("fps", 30), video)
    say(summary)
    say(f"  -> {out}: {frames} frames in frames/, "
        + (f"the video {video.name}, " if have_video else "no video (ffmpeg is not installed), ")
        + f"{frames} OBJ files in obj/, energy.csv, energy.png")
    return 0
