"""`bench`: builds and runs the benchmarks (bench/*.cpp), draws their plots (bench/*.gp) and
writes the tables into one Markdown file, bench/out/summary.md. `--first-hour` times a
student's first hour and the grading on a fresh clone instead (first_hour.py).

The programs time their cases side by side in interleaved rounds and keep the minimum (the
machine is shared); --quick is the smoke test CI runs (under two minutes): coarse sweeps, few
rounds, small scenes. Its numbers are for seeing that everything runs, not for quoting."""
import csv
import datetime
import os
import platform
import shutil
import subprocess
import time
from pathlib import Path

from . import first_hour
from .common import DEFAULT_BUILD, ROOT, WorkbookError, cmake_build, draw_gnuplot, say
from .common import gnuplot_quote as quote

WP_PROBLEMS = {
    "spring": "1D spring, 10 periods",
    "chain": "3D chain, 20 particles, gravity, one end pinned, 1 s",
    "cloth": "Cloth 8 x 8, gravity, top corners pinned, 0.5 s",
}

# (program, what it measures, the CSV files it must write, its plots)
BENCHMARKS = [
    ("work_precision", "run time against error: the workbook, GSL, Boost.Odeint",
     ["work_precision.csv"], [("wp_" + p, "work_precision", {"problem": p}) for p in WP_PROBLEMS]
     + [("wp_" + p + "_drift", "work_precision", {"problem": p, "drift": True}) for p in WP_PROBLEMS]),
    ("rk4_step", "RK4 per step at the same h: the workbook, odeint, GSL", ["rk4_step.csv"], []),
    ("linear_scenes", "linear scenes: the step map computed once", ["linear_scenes.csv"], []),
    ("cloth_scaling", "implicit cloth 16^2 ... 128^2, per phase",
     ["cloth_scaling.csv", "cloth_scaling_fit.csv"], [("cloth_scaling", "cloth_scaling", {})]),
    ("skips", "each skip on and off", ["skips.csv"], []),
    ("stability", "stability measured against theory",
     ["stability_z.csv", "stability_dt.csv", "stability_stiff_cloth.csv"],
     [("stability_dt", "stability_dt", {})]),
    ("demo_step", "the demo's step, native and WebAssembly (node), side by side",
     ["demo_step.csv"], []),
]


def register(sub):
    p = sub.add_parser("bench", help="run the benchmarks: tables, CSV and plots into bench/out/")
    p.add_argument("--quick", action="store_true",
                   help="the smoke test: small, coarse, two rounds (under two minutes; CI runs it)")
    p.add_argument("--out", default=None, help="output folder (default bench/out/)")
    p.add_argument("--only", action="append", default=[], metavar="NAME",
                   help="run only this benchmark (repeatable): " + ", ".join(b[0] for b in BENCHMARKS))
    p.add_argument("--rounds", type=int, default=None,
                   help="timing rounds (default 5, or 2 with --quick); the minimum is kept")
    p.add_argument("--build-dir", default=str(DEFAULT_BUILD))
    p.add_argument("--no-build", action="store_true", help="use what is already built")
    p.add_argument("--check", action="store_true",
                   help="fail unless every CSV and plot was written and is not empty (ctest bench.quick)")
    first_hour.register_options(p)
    p.set_defaults(func=run)


def count_blocks(path):
    """The methods in a work-precision data file: one header line (a quoted name) per block."""
    if not path.is_file():
        return 0
    return sum(1 for line in path.read_text().splitlines() if line.startswith('"'))


def read_csv(path):
    """The rows of a benchmark's CSV (harness Csv quotes a field that holds a comma)."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def plot_vars(out, script, extra):
    if script == "work_precision":
        problem = extra["problem"]
        v = {"problem": quote(problem),
             "column": "3" if extra.get("drift") else "2",
             "what": quote("energy drift |E(T) - E(0)| / (|E(0)| + T_{ref}(T))" if extra.get("drift")
                           else "final-state error |y - y_{ref}| / |y_{ref}|"),
             "ptitle": quote(("Energy drift: " if extra.get("drift") else "Work-precision: ")
                             + WP_PROBLEMS[problem])}
        for family in ("workbook", "GSL", "odeint"):
            v["n_" + family] = str(count_blocks(out / f"wp_{problem}_{family}.dat"))
        return v
    if script == "cloth_scaling":
        fit = {row["variant"]: row for row in read_csv(out / "cloth_scaling_fit.csv")}["best"]
        return {"p_best": fit["exponent"], "c_best": fit["coefficient"],
                "n_from": fit["from_unknowns"], "n_to": fit["to_unknowns"]}
    return {}


def render(out, figure, script, extra, build):
    """Draws bench/<script>.gp into out/<figure>.png and .svg (the terminals plots/ uses)."""
    gp = ROOT / "bench" / f"{script}.gp"
    png, svg = out / f"{figure}.png", out / f"{figure}.svg"
    variables = {"datadir": quote(str(out) + "/"), **plot_vars(out, script, extra)}
    draw_gnuplot(gp, png, svg, variables, build_dir=build)
    say(f"  drew {png.name} and {svg.name}")


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return f"{cpu}, {os.cpu_count()} cores, load average {load:.2f} at the start"


def shown(x, spec, unit=""):
    """x formatted with `spec` and `unit`, or "-" when it is NaN (a row without wasm)."""
    return "-" if x != x else f"{x:{spec}}{unit}"


def demo_step(args, build, out):
    """The demo's step natively (bench_demo_step) and in WebAssembly under node (demo_step.js,
    built by demo/build.sh --bench with the page's flags), the two programs run one after the
    other, twice, the minimum of each row kept: demo_step.csv and the section demo_step.md.
    Without emcc or node (or, with --no-build, without demo_step.js) the wasm rows are left
    out and the section says so."""
    wasm_dir = build / "demo-bench"
    wasm = wasm_dir / "bench" / "demo_step.js"
    if not args.no_build and shutil.which("emcc"):
        say("  building the demo's step for node (demo/build.sh --bench) ...")
        if subprocess.run([str(ROOT / "demo" / "build.sh"), "--reference", "--bench",
                           "--out", str(wasm_dir)]).returncode != 0:
            raise WorkbookError("demo/build.sh --bench failed")
    programs = [("native", [str(build / "bench" / "bench_demo_step")])]
    if wasm.is_file() and shutil.which("node"):
        programs.append(("wasm", ["node", str(wasm)]))
    options = (["--quick"] if args.quick else []) + (["--rounds", str(args.rounds)] if args.rounds else [])
    best, loads = {}, []
    for _ in range(2):
        for platform_name, cmd in programs:
            loads.append(os.getloadavg()[0])
            if subprocess.run(cmd + ["--out", str(out)] + options).returncode != 0:
                raise WorkbookError(f"the demo's step ({platform_name}) failed")
            for row in read_csv(out / f"demo_step_{platform_name}.csv"):
                key = (platform_name, int(row["n"]), row["kernels"])
                if key not in best or float(row["per_step_min"]) < float(best[key]["per_step_min"]):
                    best[key] = row
    rows = sorted({(n, k) for _, n, k in best}, key=lambda nk: (nk[0], nk[1] != "fast"))
    header = ["n", "kernels", "native per step", "wasm per step", "wasm / native", "wasm steps/s"]
    lines = ["## The demo's step, native and WebAssembly", "",
             "demo::ImplicitCloth::step (demo/src) on the demo's cloth (n x n, structural + shear, "
             "two pins, dt = 1/60 s): the fast kernels (sim/) and the textbook ones (chapter 7's "
             "driver, reference). The same source natively and compiled by demo/build.sh --bench "
             "(the page's flags) under node, the two programs run alternately twice; minimum per "
             f"step. Load average {min(loads):.2f} to {max(loads):.2f}.", "",
             "| " + " | ".join(header) + " |", "|---|" + "---:|" * (len(header) - 1)]
    if len(programs) == 1:
        lines[3:3] = ["No wasm rows: emcc or node is missing, or demo_step.js was not built.", ""]
    with open(out / "demo_step.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["n", "kernels", "description", "native_per_step", "wasm_per_step",
                    "wasm_over_native", "wasm_steps_per_second"])
        for n, k in rows:
            nat, was = best.get(("native", n, k)), best.get(("wasm", n, k))
            t_n = float(nat["per_step_min"]) if nat else float("nan")
            t_w = float(was["per_step_min"]) if was else float("nan")
            description = (nat or was)["description"]
            w.writerow([n, k, description, t_n, t_w, t_w / t_n, 1 / t_w])
            lines.append(f"| {n}^2 | {description} | {shown(1e3 * t_n, '.2f', ' ms')} | "
                         f"{shown(1e3 * t_w, '.2f', ' ms')} | {shown(t_w / t_n, '.2f', 'x')} | "
                         f"{shown(1 / t_w, '.0f')} |")
    (out / "demo_step.md").write_text("\n".join(lines) + "\n")
    say("\n".join(lines))


def run(args):
    if args.first_hour:
        return first_hour.run(args)
    names = [b[0] for b in BENCHMARKS]
    unknown = [n for n in args.only if n not in names]
    if unknown:
        raise WorkbookError(f"no benchmark {', '.join(unknown)}; they are: {', '.join(names)}")
    selected = [b for b in BENCHMARKS if not args.only or b[0] in args.only]
    build = Path(args.build_dir)
    if not args.no_build:
        say("building the benchmarks ...")
        cmake_build(build, targets=[f"bench_{b[0]}" for b in selected] + ["render_figure"])
    out = Path(args.out or ROOT / "bench" / "out").resolve()
    out.mkdir(parents=True, exist_ok=True)
    command = "./workbook bench" + (" --quick" if args.quick else "") + \
        (f" --build-dir {args.build_dir}" if Path(args.build_dir).resolve() != DEFAULT_BUILD.resolve() else "") + \
        (f" --rounds {args.rounds}" if args.rounds else "") + "".join(f" --only {n}" for n in args.only)
    header = [f"# Benchmarks{' (--quick: a smoke test, not for quoting)' if args.quick else ''}", "",
              f"Last command: `{command}`, {datetime.datetime.now().strftime('%Y-%m-%d %H:%M')}; "
              f"{machine()}. Every time is the minimum over interleaved rounds (medians in the CSV "
              "files); ratios are measured side by side, within one program run. Each section "
              "says which command measured it.", ""]
    missing, started = [], time.time()
    for name, what, csvs, plots in selected:
        program = build / "bench" / f"bench_{name}"
        if not program.is_file():
            raise WorkbookError(f"{program} was not built (run without --no-build)")
        cmd = [str(program), "--out", str(out)] + (["--quick"] if args.quick else []) + \
            (["--rounds", str(args.rounds)] if args.rounds else [])
        say(f"\n>>> {name}: {what}")
        t0 = time.time()
        if name == "demo_step":
            demo_step(args, build, out)
        elif subprocess.run(cmd).returncode != 0:
            raise WorkbookError(f"bench_{name} failed")
        for figure, script, extra in plots:
            render(out, figure, script, extra, build)
        say(f"  ({time.time() - t0:.0f} s)")
        (out / f"{name}.run").write_text(
            f"Measured by `{command}` on {datetime.datetime.now().strftime('%Y-%m-%d %H:%M')} "
            f"in {time.time() - t0:.0f} s.\n")
        for f in csvs + [p[0] + ext for p in plots for ext in (".png", ".svg")]:
            path = out / f
            if not path.is_file() or path.stat().st_size == 0:
                missing.append(str(path))
    # every benchmark's section found in `out`, in order (a run with --only keeps the others)
    sections = []
    for name, *_ in BENCHMARKS:
        md, stamp = out / f"{name}.md", out / f"{name}.run"
        if md.is_file():
            text = md.read_text().rstrip() + "\n\n"
            if stamp.is_file():
                text += "_" + stamp.read_text().strip() + "_\n"
            sections.append(text)
    summary = out / "summary.md"
    summary.write_text("\n".join(header) + "\n" + "\n".join(sections))
    say(f"\nsummary: {summary} ({time.time() - started:.0f} s in all); CSV and plots in {out}")
    if args.check and missing:
        raise WorkbookError("missing or empty outputs:\n  " + "\n  ".join(missing))
    return 0
