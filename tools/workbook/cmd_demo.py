"""`demo`: the interactive cloth page. Builds the C++ (the article's Verlet cloth and the
workbook's implicit mass-spring cloth of chapters 5-7) to WebAssembly with emscripten, serves
the page on 127.0.0.1 and prints its URL; runs until Ctrl-C.

    ./workbook demo [--port N] [--student] [--no-open]

With --student the workbook mode runs the student's chapters 05-07; an exercise not written yet
is named on the page."""
import functools
import http.server
import os
import shutil
import subprocess
import sys
import webbrowser
from pathlib import Path

try:  # the shared helpers of the workbook CLI; standard library only if they are missing
    from .common import ROOT, WorkbookError, say
except ImportError:  # pragma: no cover
    ROOT = Path(__file__).resolve().parents[2]

    class WorkbookError(Exception):
        pass

    def say(*parts):
        print(*parts, flush=True)

DEMO = ROOT / "demo"


def register(sub):
    p = sub.add_parser("demo", help="build the interactive cloth page (WebAssembly) and serve it "
                       "on 127.0.0.1")
    p.add_argument("--port", type=int, default=8000,
                   help="port on 127.0.0.1 (default 8000; 0 picks a free one)")
    p.add_argument("--student", action="store_true",
                   help="the workbook mode runs your chapters 05-07 instead of the reference")
    p.add_argument("--no-open", action="store_true", help="do not open a web browser")
    p.add_argument("--build-dir", default=None,
                   help="build folder (default: build-demo/reference or build-demo/student)")
    p.set_defaults(func=run)


class Handler(http.server.SimpleHTTPRequestHandler):
    """Static files with the WebAssembly MIME type, never cached, quiet unless something fails."""
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                      ".wasm": "application/wasm", ".js": "text/javascript"}

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        super().end_headers()

    def log_message(self, fmt, *args):
        if len(args) > 1 and str(args[1])[:1] in "45":
            sys.stderr.write("demo server: " + (fmt % args) + "\n")


def ensure_emscripten():
    """The Debian packages are the ./workbook bootstrap's to install (tools/packages/demo.txt,
    for demo and test); here only a clear word when it could not."""
    if not shutil.which("emcc"):
        raise WorkbookError("emcc not found: the demo needs Debian's emscripten. Run ./workbook demo "
                            "as root to have it installed, or: sudo apt-get install emscripten")


def build(student, build_dir):
    ensure_emscripten()
    out = Path(build_dir) if build_dir else ROOT / "build-demo" / ("student" if student else "reference")
    cmd = ["bash", str(DEMO / "build.sh"), "--out", str(out)] + (["--student"] if student else [])
    say(f"building the demo ({'student' if student else 'reference'}) with emscripten ...")
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        log = (result.stdout + result.stderr).strip().splitlines()
        raise WorkbookError("building the demo failed:\n" + "\n".join(log[-60:]))
    for line in (result.stdout + result.stderr).splitlines():
        if "not all there" in line or "warning" in line.lower():
            say("  " + line)
    return out / "site"


def run(args):
    site = build(args.student, args.build_dir)
    handler = functools.partial(Handler, directory=str(site))
    try:
        server = http.server.ThreadingHTTPServer(("127.0.0.1", args.port), handler)
    except OSError as e:
        raise WorkbookError(f"cannot serve on 127.0.0.1:{args.port} ({e.strerror}); "
                            "pick another port with --port N")
    url = f"http://127.0.0.1:{server.server_address[1]}/"
    say(f"serving the demo at {url}  (Ctrl-C to stop)")
    if not args.no_open and (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
                             or sys.platform == "darwin"):
        webbrowser.open(url)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        say("\nstopped")
    finally:
        server.server_close()
    return 0
