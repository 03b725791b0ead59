// The page: sliders in, pointer in, pixels out. All physics is C++ (cloth.js + cloth.wasm).
// window.demoApp exposes the state to the browser test (demo/test/browser_test.mjs).
"use strict";

const canvas = document.getElementById("cloth");
const ctx = canvas.getContext("2d");
const banner = document.getElementById("banner");
const bannerText = document.getElementById("banner-text");
const readout = document.getElementById("readout");

const COLORS = { link: "#555", particle: "#333", pin: "#d62728", grab: "#1f77b4", pull: "#1f77b4" };

const app = {
  mode: "article",
  build: { build: "reference", workbook: false },
  module: null,
  article: null,
  workbook: null,
  halted: null,   // {kind: 'diverged'|'not_implemented'|'error', message} once a simulation stops
  frames: 0,
  stats: { msPerStep: NaN, stepsPerSecond: NaN, energy: NaN, steps: 0 },
  ready: false,
  error: null,
};
window.demoApp = app;

// ---------------------------------------------------------------- sliders
// Each slider: its id, the parameter, its default, and the bounds the C++ side declares.
const articleSliders = [
  { id: "stiffness", key: "stiffness", value: 0.8, digits: 2 },
  { id: "damping", key: "damping", value: 0.99, digits: 3 },
  { id: "gravity", key: "gravity", value: 0.3, digits: 2 },
  { id: "spacing", key: "spacing", value: 25, digits: 0 },
];
const workbookSliders = [
  { id: "wb-k", key: "k", digits: 0 },
  { id: "wb-damping", key: "damping", digits: 2 },
  { id: "wb-dt", key: "dt", digits: 4 },
  { id: "wb-mass", key: "mass", digits: 1 },
  { id: "wb-n", key: "n", digits: 0, format: (v) => `${v} \u00d7 ${v}` },
];

function formatValue(s, v) {
  return s.format ? s.format(v) : String(parseFloat(Number(v).toFixed(s.digits)));
}

function setupSliders(sliders, bounds, defaults, onChange) {
  for (const s of sliders) {
    const input = document.getElementById(s.id);
    const [lo, hi, step] = bounds[s.key];
    input.min = lo;
    input.max = hi;
    if (step !== undefined) input.step = step > 0 ? step : "any";  // 0: any value (dt = 1/60)
    input.value = s.value !== undefined ? s.value : defaults[s.key];
    s.input = input;
    s.output = document.querySelector(`output[for="${s.id}"]`);
    const show = () => { s.output.textContent = formatValue(s, Number(input.value)); };
    show();
    input.addEventListener("input", () => { show(); onChange(s.key); });
  }
}

function sliderValues(sliders) {
  const v = {};
  for (const s of sliders) v[s.key] = Number(s.input.value);
  return v;
}

// ---------------------------------------------------------------- drawing
function clear() {
  ctx.fillStyle = "#fafafa";
  ctx.fillRect(0, 0, canvas.width, canvas.height);
}

// xy(i) -> [px, py]; edges: Int32Array of index pairs; pins: indices drawn red.
function drawCloth(count, xy, edges, pins, grabbed, radius) {
  ctx.strokeStyle = COLORS.link;
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let e = 0; e < edges.length; e += 2) {
    const a = xy(edges[e]), b = xy(edges[e + 1]);
    ctx.moveTo(a[0], a[1]);
    ctx.lineTo(b[0], b[1]);
  }
  ctx.stroke();
  if (radius > 0.8) {
    ctx.fillStyle = COLORS.particle;
    ctx.beginPath();
    for (let i = 0; i < count; ++i) {
      const p = xy(i);
      ctx.moveTo(p[0] + radius, p[1]);
      ctx.arc(p[0], p[1], radius, 0, 2 * Math.PI);
    }
    ctx.fill();
  }
  ctx.fillStyle = COLORS.pin;
  for (const i of pins) {
    const p = xy(i);
    ctx.beginPath();
    ctx.arc(p[0], p[1], 5, 0, 2 * Math.PI);
    ctx.fill();
  }
  if (grabbed >= 0) {
    const p = xy(grabbed);
    ctx.strokeStyle = COLORS.grab;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(p[0], p[1], 7, 0, 2 * Math.PI);
    ctx.stroke();
  }
}

// ---------------------------------------------------------------- pointer
function canvasPoint(event) {
  const r = canvas.getBoundingClientRect();
  return [(event.clientX - r.left) * (canvas.width / r.width),
          (event.clientY - r.top) * (canvas.height / r.height)];
}

const pointer = { down: false, px: 0, py: 0 };
canvas.addEventListener("pointerdown", (event) => {
  if (!app.ready || app.halted) return;
  [pointer.px, pointer.py] = canvasPoint(event);
  pointer.down = true;
  canvas.setPointerCapture(event.pointerId);
  current().grab(pointer.px, pointer.py);
  canvas.classList.add("dragging");
});
canvas.addEventListener("pointermove", (event) => {
  if (!pointer.down) return;
  [pointer.px, pointer.py] = canvasPoint(event);
  current().dragTo(pointer.px, pointer.py);
});
function pointerUp() {
  if (!pointer.down) return;
  pointer.down = false;
  canvas.classList.remove("dragging");
  if (app.ready) current().release();
}
canvas.addEventListener("pointerup", pointerUp);
canvas.addEventListener("pointercancel", pointerUp);
canvas.addEventListener("lostpointercapture", pointerUp);

// ---------------------------------------------------------------- the article's cloth
const article = {
  sim: null,
  init(Module) {
    this.sim = new Module.ArticleDemo(canvas.width, canvas.height);
    const b = Module.ArticleDemo.bounds();
    setupSliders(articleSliders, b, {}, (key) => this.apply(key));
    this.apply();
  },
  apply() {
    const v = sliderValues(articleSliders);
    this.sim.setParams(v.stiffness, v.damping, v.gravity, v.spacing);
  },
  grab(x, y) { return this.sim.grab(x, y); },
  dragTo(x, y) { this.sim.dragTo(x, y); },
  release() { this.sim.release(); },
  reset() { this.sim.reset(); },
  frame() {
    this.sim.step();  // one step per animation frame, as in the article
    if (!this.sim.finite()) {
      halt("diverged", "The cloth diverged: a particle position is no longer a number. " +
           "The simulation stopped instead of drawing garbage.");
    }
  },
  draw() {
    const x = this.sim.positions();
    drawCloth(this.sim.count(), (i) => [x[2 * i], x[2 * i + 1]], this.sim.links(),
              this.sim.pins(), this.sim.grabbed(), 2);
  },
  state() {
    const p = this.sim.params();
    return { positions: Array.from(this.sim.positions()), pins: Array.from(this.sim.pins()),
             links: this.sim.links().length / 2, grabbed: this.sim.grabbed(), params: p,
             columns: app.module.ARTICLE_COLUMNS, rows: app.module.ARTICLE_ROWS,
             passes: app.module.ARTICLE_PASSES, grabRadius: app.module.GRAB_RADIUS_PX };
  },
  corrupt() { this.sim.debugCorrupt(); },
};

// ---------------------------------------------------------------- the workbook's cloth
// World: metres, y up; the cloth's top edge at y = 0. Canvas: pixels, y down.
const VIEW = { scale: 380, x0: 400, y0: 60 };
const toPx = (x, y) => [VIEW.x0 + VIEW.scale * x, VIEW.y0 - VIEW.scale * y];
const toWorld = (px, py) => [(px - VIEW.x0) / VIEW.scale, (VIEW.y0 - py) / VIEW.scale];

const workbook = {
  sim: null,
  accumulated: 0,
  last: null,
  window: { steps: 0, ms: 0, since: 0 },
  // The kernels: the fast engine where the build has it, unless the address asks for the
  // textbook ones (?kernels=textbook); the student's build has only its own (textbook).
  init(Module) {
    const wanted = new URLSearchParams(location.search).get("kernels");
    this.sim = new Module.WorkbookDemo(wanted === "textbook" ? "textbook" : "fast");
    const b = Module.WorkbookDemo.bounds();
    const d = this.sim.params();
    setupSliders(workbookSliders, b, d, () => this.apply());
    document.getElementById("build-name").textContent = app.build.build;
    this.apply();
  },
  apply() {
    const v = sliderValues(workbookSliders);
    this.sim.setParams(v.k, v.damping, v.dt, v.mass, v.n);
    document.getElementById("kernels").textContent = this.sim.kernels();
    this.check();
  },
  grab(px, py) { const [x, y] = toWorld(px, py); return this.sim.grab(x, y, 30 / VIEW.scale); },
  dragTo(px, py) { const [x, y] = toWorld(px, py); this.sim.dragTo(x, y); },
  release() { this.sim.release(); },
  reset() { this.sim.reset(); this.accumulated = 0; this.last = null; this.check(); },
  // Simulated time follows the wall clock while the steps keep up; when they cannot, the
  // cloth runs as fast as it can (slow motion) within a budget of 40 ms a frame, so the page
  // stays responsive, and a backlog past a few steps is dropped rather than piled up. (A
  // 64 x 64 cloth's steps of ~12 ms and a frame's drawing need about 35 ms a frame to keep
  // real time on a loaded machine: a 25 ms budget, and dropping every backlog of one step,
  // made it lose a third of the time there.)
  frame(now) {
    const dt = this.sim.params().dt;
    const elapsed = this.last === null ? 1 / 60 : Math.min((now - this.last) / 1000, 1 / 20);
    this.last = now;
    this.accumulated += elapsed;
    const start = performance.now();
    let steps = 0;
    while (this.accumulated >= dt && performance.now() - start < 40) {
      if (!this.sim.step()) break;
      this.accumulated -= dt;
      ++steps;
    }
    if (this.accumulated > 3 * dt) this.accumulated = 0;  // fell behind: drop the backlog
    const ms = performance.now() - start;
    if (!this.check()) return;
    const w = this.window;
    w.steps += steps;
    w.ms += ms;
    app.stats.steps += steps;
    if (now - w.since >= 1000) {
      if (w.steps > 0) {
        app.stats.msPerStep = w.ms / w.steps;
        app.stats.stepsPerSecond = w.steps * 1000 / (now - w.since);
      }
      w.steps = 0; w.ms = 0; w.since = now;
    }
    app.stats.energy = this.sim.energy();
    const n = this.sim.params().n;
    const speed = app.stats.stepsPerSecond * dt;
    readout.textContent =
      `${n}\u00d7${n} cloth: ${fmt(app.stats.msPerStep, 2)} ms per step, ` +
      `${fmt(app.stats.stepsPerSecond, 0)} steps/s (${fmt(speed, 2)}\u00d7 real time), ` +
      `energy ${fmt(app.stats.energy, 3)} J`;
  },
  // Shows why the simulation stopped, if it did (only while this mode is on screen).
  check() {
    const s = this.sim.status();
    if (s.state === "ok" || app.mode !== "workbook") return s.state === "ok";
    if (s.state === "not_implemented") {
      const where = s.file ? ` in <code>${escapeHtml(s.file)}</code>` : "";
      halt("not_implemented", `The workbook mode runs your code, and an exercise is still to ` +
           `write: <code>${escapeHtml(s.exercise)}</code>${where}.<br>` +
           (s.file ? "" : `${escapeHtml(s.message)}.<br>`) +
           `<small>To see the reference cloth, run <code>./workbook demo</code> without ` +
           `--student.</small>`, true);
    } else if (s.state === "diverged") {
      halt("diverged", `${escapeHtml(s.message)} The simulation stopped instead of drawing ` +
           `garbage. Try a smaller dt or a softer stiffness, then reset.`, true);
    } else {
      halt("error", `The simulation stopped on an error from the code it runs: ` +
           `<code>${escapeHtml(s.message)}</code>`, true);
    }
    return false;
  },
  draw() {
    const q = this.sim.positions();
    if (q.length === 0) return;
    const xy = (i) => toPx(q[3 * i], q[3 * i + 1]);
    const n = this.sim.params().n;
    // (no particle dots past 40 x 40: they would only blur the lines, and cost a frame's time)
    drawCloth(this.sim.count(), xy, this.sim.springs(), this.sim.pins(), this.sim.grabbed(),
              n <= 24 ? 2 : n <= 40 ? 1.5 : 0);
    const g = this.sim.grabbed();
    if (g >= 0) {  // the mouse spring
      const a = xy(g);
      ctx.strokeStyle = COLORS.pull;
      ctx.setLineDash([4, 4]);
      ctx.beginPath();
      ctx.moveTo(a[0], a[1]);
      ctx.lineTo(pointer.px, pointer.py);
      ctx.stroke();
      ctx.setLineDash([]);
    }
  },
  state() {
    return { positions: Array.from(this.sim.positions()), pins: Array.from(this.sim.pins()),
             springs: this.sim.springs().length / 2, grabbed: this.sim.grabbed(),
             params: this.sim.params(), status: this.sim.status(), energy: this.sim.energy(),
             stats: { ...app.stats }, build: app.build.build, kernels: this.sim.kernels() };
  },
  corrupt(how) { this.sim.debugCorrupt(how || "explode"); },
};

function fmt(x, digits) { return Number.isFinite(x) ? x.toFixed(digits) : "\u2013"; }
function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
}

// ---------------------------------------------------------------- halting and modes
function halt(kind, html, isHtml) {
  app.halted = { kind, message: isHtml ? html.replace(/<[^>]+>/g, "") : html };
  bannerText.innerHTML = isHtml ? html : escapeHtml(html);
  banner.className = `banner ${kind}`;
  banner.hidden = false;
  document.getElementById("banner-reset").hidden = kind === "not_implemented";
  pointerUp();
}

function resume() {
  app.halted = null;
  banner.hidden = true;
}

function current() { return app.mode === "article" ? article : workbook; }

function reset() {
  resume();
  current().reset();
}

function setMode(mode) {
  if (mode === "workbook" && !app.workbook) {
    showUnavailable();
  }
  pointerUp();
  app.mode = mode;
  for (const b of document.querySelectorAll(".modes button")) {
    b.setAttribute("aria-selected", String(b.dataset.mode === mode));
  }
  for (const c of document.querySelectorAll(".controls")) c.hidden = c.dataset.mode !== mode;
  resume();
  if (mode === "workbook") {
    if (!app.workbook) { showUnavailable(); return; }
    workbook.last = null;
    workbook.window = { steps: 0, ms: 0, since: performance.now() };
    workbook.check();
  }
}

function showUnavailable() {
  halt("error", "This page was built without the workbook mode: chapters 05&ndash;07 were not " +
       "found when it was built. Rebuild with <code>./workbook demo</code>.", true);
}

document.getElementById("reset").addEventListener("click", reset);
document.getElementById("banner-reset").addEventListener("click", reset);
for (const b of document.querySelectorAll(".modes button")) {
  b.addEventListener("click", () => setMode(b.dataset.mode));
}

function frame(now) {
  try {
    if (!app.halted) {
      current().frame(now);
    }
    clear();
    if (!(app.mode === "workbook" && !app.workbook)) {
      if (!(app.halted && app.halted.kind === "diverged")) current().draw();
    }
    app.frames += 1;
  } catch (e) {
    app.error = String(e);
    halt("error", `The page hit an error: ${String(e)}`);
    console.error(e);
  }
  requestAnimationFrame(frame);
}

// ---------------------------------------------------------------- start
async function start() {
  try {
    const response = await fetch("build.json");
    if (response.ok) app.build = await response.json();
  } catch (e) { /* keep the defaults */ }
  const Module = await createClothModule();
  app.module = Module;
  article.init(Module);
  app.article = article;
  if (app.build.workbook && Module.WorkbookDemo) {
    workbook.init(Module);
    app.workbook = workbook;
  }
  app.setMode = setMode;
  app.reset = reset;
  app.ready = true;
  const wanted = new URLSearchParams(location.search).get("mode");
  if (wanted === "workbook" || wanted === "article") setMode(wanted);
  requestAnimationFrame(frame);
}

start().catch((e) => {
  app.error = String(e);
  halt("error", `The simulation could not start: ${String(e)}`);
  console.error(e);
});
