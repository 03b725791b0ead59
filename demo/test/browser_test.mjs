// End-to-end test of the cloth page in Debian's headless Chromium, driven by playwright-core.
//
//   node browser_test.mjs --site DIR [--screenshots DIR] [--chromium /usr/bin/chromium]
//
// Serves DIR on 127.0.0.1 (a port the system picks), opens it in a fresh Chromium profile with
// the flags that keep Chromium off the network, drives it as a person would (mouse, keyboard)
// and reads the simulation's state through window.demoApp. Prints one line per check and
// "N passed, N failed" last; exits non-zero when any check failed.
import { chromium } from "playwright-core";
import { createServer } from "node:http";
import { mkdtempSync, mkdirSync, readFileSync, rmSync, statSync, existsSync } from "node:fs";
import { loadavg, tmpdir } from "node:os";
import { extname, join, resolve, sep } from "node:path";

// ---------------------------------------------------------------- arguments
const args = process.argv.slice(2);
function option(name, fallback) {
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : fallback;
}
const site = resolve(option("--site", ""));
const shots = resolve(option("--screenshots", join(site, "..", "screenshots")));
const executablePath = option("--chromium", "/usr/bin/chromium");
if (!option("--site", "") || !existsSync(join(site, "index.html"))) {
  console.error(`browser_test: no built page at '${site}' (build it with demo/build.sh)`);
  process.exit(2);
}
if (!existsSync(executablePath)) {
  console.error(`browser_test: no Chromium at ${executablePath} (apt-get install chromium)`);
  process.exit(2);
}
mkdirSync(shots, { recursive: true });
const build = JSON.parse(readFileSync(join(site, "build.json"), "utf8"));

// ---------------------------------------------------------------- a static server on loopback
const TYPES = { ".html": "text/html; charset=utf-8", ".js": "text/javascript", ".css": "text/css",
                ".wasm": "application/wasm", ".json": "application/json", ".png": "image/png" };
const server = createServer((req, res) => {
  const path = decodeURIComponent(new URL(req.url, "http://127.0.0.1").pathname);
  const file = resolve(site, "." + (path.endsWith("/") ? path + "index.html" : path));
  if (!(file === site || file.startsWith(site + sep)) || !existsSync(file) || !statSync(file).isFile()) {
    res.writeHead(404, { "Content-Type": "text/plain" });
    res.end("not found");
    return;
  }
  res.writeHead(200, { "Content-Type": TYPES[extname(file)] || "application/octet-stream",
                       "Cache-Control": "no-store" });
  res.end(readFileSync(file));
});
await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
const origin = `http://127.0.0.1:${server.address().port}`;

// ---------------------------------------------------------------- checks
const results = [];
function record(name, ok, detail) {
  results.push({ name, ok });
  console.log(`${ok ? "PASS" : "FAIL"}  ${name}${detail ? `\n        ${detail}` : ""}`);
}
function skip(name, why) {
  results.push({ name, ok: true, skipped: true });
  console.log(`SKIP  ${name}\n        ${why}`);
}
async function check(name, body) {
  try {
    const detail = await body();
    record(name, true, detail);
  } catch (e) {
    record(name, false, e && e.message ? e.message.split("\n").slice(0, 6).join("\n        ") : String(e));
  }
}
function expect(condition, message) {
  if (!condition) throw new Error(message);
}
const near = (a, b, tol) => Math.abs(a - b) <= tol;
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

// ---------------------------------------------------------------- the browser
const profile = mkdtempSync(join(tmpdir(), "demo-chromium-"));
const context = await chromium.launchPersistentContext(profile, {
  executablePath,
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  viewport: { width: 1000, height: 1000 },
});
// Nothing leaves the machine: every request but the page's own is refused.
await context.route("**/*", (route) =>
  route.request().url().startsWith(origin) ? route.continue() : route.abort());
const page = context.pages()[0] || (await context.newPage());
const problems = [];
page.on("console", (m) => { if (m.type() === "error") problems.push(`console: ${m.text()}`); });
page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
page.on("requestfailed", (r) => problems.push(`request failed: ${r.url()}`));
page.on("response", (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });

const state = (mode) => page.evaluate((m) => window.demoApp[m].state(), mode);
const frames = () => page.evaluate(() => window.demoApp.frames);
async function waitFrames(n) {
  const start = await frames();
  await page.waitForFunction((s) => window.demoApp.frames >= s, start + n, { timeout: 20000 });
}
// Canvas pixels -> page coordinates (the canvas may be drawn scaled by CSS).
async function toPage(px, py) {
  const box = await page.locator("#cloth").boundingBox();
  const size = await page.evaluate(() => [document.getElementById("cloth").width,
                                          document.getElementById("cloth").height]);
  return [box.x + px * box.width / size[0], box.y + py * box.height / size[1]];
}
// How much of the canvas is drawn on, and how much of it is the pins' red.
const canvasInk = () => page.evaluate(() => {
  const c = document.getElementById("cloth");
  const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  let ink = 0, red = 0;
  for (let i = 0; i < d.length; i += 4) {
    const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
    if (Math.abs(r - 250) + Math.abs(g - 250) + Math.abs(b - 250) > 30) ++ink;
    if (r > 180 && g < 90 && b < 90) ++red;
  }
  return { ink: ink / (c.width * c.height), red };
});
const bannerShown = () => page.evaluate(() => {
  const b = document.getElementById("banner");
  return b.hidden ? null : { text: b.innerText, reset: !document.getElementById("banner-reset").hidden };
});

let failedToStart = null;
try {
  await page.goto(`${origin}/index.html`);
  await page.waitForFunction(() => window.demoApp && (window.demoApp.ready || window.demoApp.error),
                             null, { timeout: 30000 });
  await waitFrames(30);
} catch (e) {
  failedToStart = e;
}

await check("page loads and starts the simulation", async () => {
  expect(!failedToStart, `the page did not start: ${failedToStart}`);
  const error = await page.evaluate(() => window.demoApp.error);
  expect(!error, `the page reported: ${error}`);
  return `${origin}/index.html, ${build.build} build, workbook mode ${build.workbook ? "built" : "not built"}`;
});

// ---------------------------------------------------------------- the article's mode
const initial = failedToStart ? null : await state("article");

await check("article: 20x15 grid, structural links, three pins, the article's slider defaults", async () => {
  const s = initial;
  expect(s.positions.length === 2 * 300, `expected 300 particles, got ${s.positions.length / 2}`);
  expect(s.links === 19 * 15 + 20 * 14, `expected ${19 * 15 + 20 * 14} structural links, got ${s.links}`);
  expect(JSON.stringify(s.pins) === "[0,10,19]", `pins should be the top corners and middle, got ${s.pins}`);
  expect(s.passes === 3, `expected 3 relaxation passes, got ${s.passes}`);
  const p = s.params;
  expect(p.stiffness === 0.8 && p.damping === 0.99 && p.gravity === 0.3 && p.spacing === 25,
         `defaults should be 0.8/0.99/0.3/25, got ${JSON.stringify(p)}`);
  const labels = await page.locator("#controls-article").innerText();
  for (const want of ["Stiffness: 0.8", "Damping: 0.99", "External Force: 0.3", "Spacing: 25"]) {
    expect(labels.includes(want), `slider label '${want}' missing in: ${labels.replace(/\n/g, " | ")}`);
  }
  return "300 particles, 565 links, pins [0, 10, 19], labels Stiffness: 0.8, Damping: 0.99, External Force: 0.3, Spacing: 25";
});

await check("article: the canvas is not blank (cloth lines and red pins drawn)", async () => {
  const ink = await canvasInk();
  expect(ink.ink > 0.01, `only ${(100 * ink.ink).toFixed(2)}% of the canvas is drawn on`);
  expect(ink.red > 30, `no red pins drawn (${ink.red} red pixels)`);
  return `${(100 * ink.ink).toFixed(1)}% of the canvas drawn, ${ink.red} red pin pixels`;
});

await check("article: the cloth hangs under gravity and stays inside the canvas", async () => {
  await sleep(1500);
  const s = await state("article");
  // At rest the grid's bottom row is 14 spacings below the pinned top row.
  const restBottom = s.positions[1] + 14 * s.params.spacing;
  const bottom = [];
  for (let c = 0; c < 20; ++c) bottom.push(s.positions[2 * (14 * 20 + c) + 1]);
  const sag = Math.max(...bottom) - restBottom;
  expect(sag > 2, `the bottom row does not hang below its rest height (sag ${sag.toFixed(2)} px)`);
  for (let i = 0; i < s.positions.length; i += 2) {
    const [x, y] = [s.positions[i], s.positions[i + 1]];
    expect(x >= 0 && x <= 800 && y >= 0 && y <= 560, `particle ${i / 2} left the canvas: (${x}, ${y})`);
  }
  return `the bottom row hangs ${sag.toFixed(1)} px below its rest height; all 300 particles inside 800x560`;
});

await check("article: a drag moves the grabbed particle to the cursor, the pins stay put", async () => {
  const before = await state("article");
  const target = 9 * 20 + 7;  // a free particle in the middle of the cloth
  const [x0, y0] = [before.positions[2 * target], before.positions[2 * target + 1]];
  const [px, py] = await toPage(x0, y0);
  await page.mouse.move(px, py);
  await page.mouse.down();
  const [cx, cy] = [x0 + 140, y0 + 70];
  const [qx, qy] = await toPage(cx, cy);
  await page.mouse.move(qx, qy, { steps: 12 });
  await waitFrames(20);
  const during = await state("article");
  const [gx, gy] = [during.positions[2 * during.grabbed], during.positions[2 * during.grabbed + 1]];
  await page.mouse.up();
  await waitFrames(3);
  const after = await state("article");
  expect(during.grabbed === target, `grabbed particle ${during.grabbed}, expected ${target} (nearest to the cursor)`);
  expect(near(gx, cx, 1) && near(gy, cy, 1),
         `the grabbed particle is at (${gx.toFixed(1)}, ${gy.toFixed(1)}), the cursor at (${cx.toFixed(1)}, ${cy.toFixed(1)})`);
  for (const i of initial.pins) {
    for (const s of [during, after]) {
      expect(s.positions[2 * i] === initial.positions[2 * i] && s.positions[2 * i + 1] === initial.positions[2 * i + 1],
             `pin ${i} moved to (${s.positions[2 * i]}, ${s.positions[2 * i + 1]})`);
    }
  }
  expect(after.grabbed === -1, `releasing the mouse should drop the particle (grabbed = ${after.grabbed})`);
  // A press far from every particle grabs nothing.
  const [fx, fy] = await toPage(20, 540);
  await page.mouse.move(fx, fy);
  await page.mouse.down();
  await waitFrames(2);
  const far = await state("article");
  await page.mouse.up();
  expect(far.grabbed === -1, `a press 30+ px away from the cloth grabbed particle ${far.grabbed}`);
  return `particle ${target} followed the cursor to (${gx.toFixed(1)}, ${gy.toFixed(1)}); pins unmoved; a far press grabs nothing`;
});

await check("article: the spacing slider rebuilds the grid", async () => {
  await page.locator("#spacing").focus();
  for (let i = 0; i < 5; ++i) await page.keyboard.press("ArrowRight");
  await waitFrames(2);
  const s = await state("article");
  const label = await page.locator("#controls-article").innerText();
  expect(s.params.spacing === 30, `spacing should be 30 after five steps right, got ${s.params.spacing}`);
  expect(label.includes("Spacing: 30"), "the label does not show Spacing: 30");
  const [a, b] = [s.pins[0], s.pins[2]];
  const width = s.positions[2 * b] - s.positions[2 * a];
  expect(near(width, 19 * 30, 1e-9), `top row should span 19 x 30 = 570 px, spans ${width}`);
  expect(s.positions.length === 600, "the rebuilt grid should still have 300 particles");
  for (let i = 0; i < 5; ++i) await page.keyboard.press("ArrowLeft");
  await waitFrames(2);
  const back = await state("article");
  const width25 = back.positions[2 * back.pins[2]] - back.positions[2 * back.pins[0]];
  expect(near(width25, 19 * 25, 1e-9), `back at 25 the top row should span 475 px, spans ${width25}`);
  return "Spacing: 30 -> the pinned top row spans 570 px; back to 25 -> 475 px";
});

await check("article: sliders are bounded (page and C++)", async () => {
  const r = await page.evaluate(() => {
    const input = document.getElementById("gravity");
    input.value = "1e9";
    input.dispatchEvent(new Event("input"));
    const slider = Number(input.value);
    const sim = window.demoApp.article.sim;
    sim.setParams(NaN, -5, 1e9, 1e9);  // straight to C++: every value out of range
    const p = sim.params();
    input.value = "0.3";
    input.dispatchEvent(new Event("input"));  // back to the defaults (spacing rebuilds at 25)
    return { slider, p };
  });
  expect(r.slider === 2, `the External Force slider accepted ${r.slider} (its maximum is 2)`);
  expect(r.p.stiffness === 0.8 && r.p.damping === 0.8 && r.p.gravity === 2 && r.p.spacing === 40,
         `C++ should bound (NaN, -5, 1e9, 1e9) to (0.8, 0.8, 2, 40), got ${JSON.stringify(r.p)}`);
  await page.evaluate(() => window.demoApp.article.reset());
  return "slider 1e9 -> 2; setParams(NaN, -5, 1e9, 1e9) -> (0.8, 0.8, 2, 40)";
});

await check("article: a diverged state stops, says so, and offers a reset", async () => {
  await page.evaluate(() => window.demoApp.article.corrupt());
  await waitFrames(3);
  const b = await bannerShown();
  expect(b && /diverged/i.test(b.text), `no 'diverged' message shown (banner: ${JSON.stringify(b)})`);
  expect(b.reset, "no reset button offered");
  await page.locator("#banner-reset").click();
  await waitFrames(5);
  const after = await bannerShown();
  const s = await state("article");
  expect(!after, "the banner stayed after reset");
  expect(s.positions.every(Number.isFinite), "positions are not finite after reset");
  return `shown: "${b.text.split("\n")[0].slice(0, 80)}..."; reset restores the cloth`;
});

await check("article: screenshot (the article's defaults, after 2.5 s)", async () => {
  await page.evaluate(() => {
    for (const [id, v] of [["stiffness", 0.8], ["damping", 0.99], ["gravity", 0.3], ["spacing", 25]]) {
      const input = document.getElementById(id);
      input.value = String(v);
      input.dispatchEvent(new Event("input"));
    }
    window.demoApp.reset();
  });
  await sleep(2500);
  const label = await page.locator("#controls-article").innerText();
  for (const want of ["Stiffness: 0.8", "Damping: 0.99", "External Force: 0.3", "Spacing: 25"]) {
    expect(label.includes(want), `slider label '${want}' missing before the screenshot`);
  }
  const path = join(shots, "article.png");
  await page.screenshot({ path, fullPage: true });
  return path;
});

// ---------------------------------------------------------------- the workbook's mode
if (!build.workbook) {
  skip("workbook: implicit mass-spring cloth", "the page was built without chapters 05-07");
} else {
  await page.locator("#mode-workbook").click();
  await waitFrames(5);
  const first = await state("workbook");
  const notImplemented = first.status.state === "not_implemented";

  if (notImplemented) {
    await check("workbook (student build): the page names the exercise to write instead of crashing", async () => {
      const b = await bannerShown();
      expect(b && b.text.includes("chapters/"), `no message naming the file to edit: ${JSON.stringify(b)}`);
      expect(first.status.exercise && b.text.includes(first.status.exercise),
             `the message does not name the exercise (${JSON.stringify(first.status)})`);
      expect(first.status.file.startsWith("chapters/0") && b.text.includes(first.status.file),
             `the message does not name the file to edit (${JSON.stringify(first.status)})`);
      return b.text.replace(/\s+/g, " ").slice(0, 160);
    });
    await check("workbook: screenshot", async () => {
      const path = join(shots, "workbook.png");
      await page.screenshot({ path, fullPage: true });
      return path;
    });
  } else {
    await check("workbook: a 32x32 implicit cloth runs and reports its speed and energy", async () => {
      const s0 = await state("workbook");
      expect(s0.status.state === "ok", `status ${JSON.stringify(s0.status)}`);
      expect(s0.params.n === 32, `the default grid should be 32x32, got ${s0.params.n}`);
      expect(s0.positions.length === 3 * 32 * 32, `expected 1024 particles, got ${s0.positions.length / 3}`);
      await sleep(3000);
      const s = await state("workbook");
      const st = s.stats;
      expect(s.status.state === "ok", `status after 3 s: ${JSON.stringify(s.status)}`);
      expect(st.steps > 0, "no step was taken");
      expect(Number.isFinite(st.msPerStep) && Number.isFinite(st.stepsPerSecond) && Number.isFinite(s.energy),
             `the page reports no speed/energy: ${JSON.stringify(st)}`);
      const text = await page.locator("#readout").innerText();
      expect(/ms per step/.test(text) && /steps\/s/.test(text) && /energy/.test(text), `readout: '${text}'`);
      expect(s.kernels && (await page.locator("#controls-workbook").innerText()).includes(s.kernels),
             `the page does not say which kernels run (${JSON.stringify(s.kernels)})`);
      const fast = build.build === "reference";
      expect(fast ? /fast engine/.test(s.kernels) : /your chapter 5-7 code/.test(s.kernels),
             `the ${build.build} build should run ${fast ? "the fast engine" : "the student's code"}, runs: ${s.kernels}`);
      return `readout: "${text}"; kernels: ${s.kernels}`;
    });

    await check("workbook: the canvas shows the cloth with red pins", async () => {
      const ink = await canvasInk();
      expect(ink.ink > 0.01, `only ${(100 * ink.ink).toFixed(2)}% of the canvas is drawn on`);
      expect(ink.red > 30, `no red pins (${ink.red} red pixels)`);
      return `${(100 * ink.ink).toFixed(1)}% drawn, ${ink.red} red pin pixels`;
    });

    await check("workbook: the mouse pulls a particle through a spring; the pins stay put", async () => {
      const before = await state("workbook");
      const n = before.params.n;
      const target = Math.floor(n / 2);  // bottom row, middle
      const VIEW = { scale: 380, x0: 400, y0: 60 };
      const px = VIEW.x0 + VIEW.scale * before.positions[3 * target];
      const py = VIEW.y0 - VIEW.scale * before.positions[3 * target + 1];
      const [ax, ay] = await toPage(px, py);
      await page.mouse.move(ax, ay);
      await page.mouse.down();
      const [cx, cy] = [px + 150, py - 40];
      const [bx, by] = await toPage(cx, cy);
      await page.mouse.move(bx, by, { steps: 10 });
      await sleep(1500);
      const during = await state("workbook");
      await page.screenshot({ path: join(shots, "workbook-pull.png"), fullPage: true });
      await page.mouse.up();
      expect(during.grabbed >= 0, "nothing was grabbed");
      const g = during.grabbed;
      const dist = (s) => Math.hypot(VIEW.x0 + VIEW.scale * s.positions[3 * g] - cx,
                                     VIEW.y0 - VIEW.scale * s.positions[3 * g + 1] - cy);
      expect(dist(during) < dist(before) - 20,
             `the grabbed particle did not move towards the cursor (${dist(before).toFixed(0)} px -> ${dist(during).toFixed(0)} px)`);
      for (const i of before.pins) {
        for (let c = 0; c < 3; ++c) {
          expect(during.positions[3 * i + c] === first.positions[3 * i + c], `pin ${i} moved`);
        }
      }
      return `particle ${g}: ${dist(before).toFixed(0)} px from the cursor -> ${dist(during).toFixed(0)} px; ${before.pins.length} pins unmoved`;
    });

    await check("workbook: the grid slider rebuilds the cloth", async () => {
      await page.locator("#wb-n").focus();
      for (let i = 0; i < 16; ++i) await page.keyboard.press("ArrowLeft");
      await waitFrames(3);
      const s = await state("workbook");
      const label = await page.locator("#controls-workbook").innerText();
      for (let i = 0; i < 16; ++i) await page.keyboard.press("ArrowRight");
      await waitFrames(3);
      const back = await state("workbook");
      expect(s.params.n === 16 && s.positions.length === 3 * 256, `n = ${s.params.n}, ${s.positions.length / 3} particles`);
      expect(label.includes("Grid n: 16 \u00d7 16"), "the label does not show Grid n: 16 x 16");
      expect(s.springs === 2 * 16 * 15, `a 16x16 grid has ${2 * 16 * 15} structural springs (drawn), got ${s.springs}`);
      expect(back.params.n === 32 && back.positions.length === 3 * 1024, "back to 32 x 32 failed");
      return "Grid n: 16 x 16 -> 256 particles, 480 structural springs drawn; back to 32 x 32";
    });

    await check("workbook: sliders are bounded (page and C++)", async () => {
      const r = await page.evaluate(() => {
        const sim = window.demoApp.workbook.sim;
        const b = window.demoApp.module.WorkbookDemo.bounds();
        const input = document.getElementById("wb-dt");
        const before = input.value;
        input.value = "1e9";
        input.dispatchEvent(new Event("input"));
        const slider = Number(input.value);
        sim.setParams(-1, NaN, 1e9, 0, 1e6);
        const p = sim.params();
        input.value = before;
        input.dispatchEvent(new Event("input"));  // back to the sliders (and a 32x32 cloth)
        return { slider, p, b };
      });
      expect(r.slider === r.b.dt[1], `the dt slider accepted ${r.slider} (max ${r.b.dt[1]})`);
      const inside = (key) => r.p[key] >= r.b[key][0] && r.p[key] <= r.b[key][1];
      for (const key of ["k", "damping", "dt", "mass", "n"]) {
        expect(inside(key), `${key} = ${r.p[key]} is outside [${r.b[key]}]`);
      }
      return `dt slider 1e9 -> ${r.slider}; setParams(-1, NaN, 1e9, 0, 1e6) -> ${JSON.stringify(r.p)}`;
    });

    for (const [how, what] of [["explode", "exploding energy"], ["nan", "a NaN state"]]) {
      await check(`workbook: a diverging simulation (${what}) stops, says so, and offers a reset`, async () => {
        await page.evaluate((h) => window.demoApp.workbook.corrupt(h), how);
        await waitFrames(5);
        const b = await bannerShown();
        expect(b && /diverged/i.test(b.text), `no 'diverged' message (banner: ${JSON.stringify(b)})`);
        expect(b.reset, "no reset button offered");
        const ink = await canvasInk();
        expect(ink.red === 0, "the diverged cloth is still drawn");
        await page.locator("#banner-reset").click();
        await waitFrames(10);
        const s = await state("workbook");
        expect(!(await bannerShown()), "the banner stayed after reset");
        expect(s.status.state === "ok" && s.positions.every(Number.isFinite),
               `status after reset: ${JSON.stringify(s.status)}`);
        return `shown: "${b.text.split("\n")[0].slice(0, 110)}"; reset runs again`;
      });
    }

    await check("workbook: screenshot", async () => {
      await page.evaluate(() => window.demoApp.reset());
      await sleep(2500);
      const path = join(shots, "workbook.png");
      await page.screenshot({ path, fullPage: true });
      return path;
    });

    // The speed of the step at 32^2 and 64^2, dt = 1/60, with every set of kernels this build
    // has: printed (MEASURED), never asserted. "possible": steps back to back (the page's
    // step() called in a loop, the fastest 0.1 s window); "run": the animation, in real time.
    const kernelSets = build.build === "reference" ? ["fast", "textbook"] : ["textbook"];
    for (const kernels of kernelSets) {
      for (const n of [32, 64]) {
        await check(`workbook: ${n}x${n} cloth, ${kernels} kernels: runs and reports its speed (MEASURED)`, async () => {
          const shot = kernels === "fast" && n === 64 ? join(shots, "workbook-64.png") : null;
          const m = await measure(kernels, n, shot);
          expect(m.status === "ok" && m.steps > 0 && Number.isFinite(m.possible) && Number.isFinite(m.run),
                 `no speed reported: ${JSON.stringify(m)}`);
          // the slider's dt, read back from the scene the kernels step (its one home)
          expect(Math.abs(m.dt - 1 / 60) < 1e-12, `the dt slider set 1/60, the kernels' scene has ${m.dt}`);
          console.log(`        MEASURED: ${n}x${n} cloth (structural + shear, 2 pins), dt = ${m.dt.toFixed(5)} s, ` +
                      `${m.kernels}, ${build.build} build: ${m.msPerStep.toFixed(2)} ms per step, ` +
                      `${m.possible.toFixed(0)} steps/s possible, ${m.run.toFixed(0)} steps/s run (real time); ` +
                      `load average ${loadavg()[0].toFixed(2)}`);
          return `${m.steps} steps; readout: "${m.readout}"`;
        });
      }
    }
  }
}

// The workbook cloth of `kernels` at n x n and dt = 1/60, set through the sliders as a person
// would; after 3 s of animation, the page's own readout (steps/s in real time) and steps back
// to back (steps/s possible). A screenshot to `shot` (if given) before the latter.
async function measure(kernels, n, shot) {
  await page.goto(`${origin}/index.html?mode=workbook&kernels=${kernels}`);
  await page.waitForFunction(() => window.demoApp && window.demoApp.ready, null, { timeout: 30000 });
  await page.evaluate(([n]) => {
    for (const [id, v] of [["wb-dt", 1 / 60], ["wb-n", n]]) {
      const input = document.getElementById(id);
      input.value = String(v);
      input.dispatchEvent(new Event("input"));
    }
  }, [n]);
  await sleep(3000);
  if (shot) await page.screenshot({ path: shot, fullPage: true });
  return page.evaluate(() => {
    const app = window.demoApp, sim = app.workbook.sim;
    // steps back to back for 1.5 s, timed in windows of >= 0.1 s: the fastest window's ms per
    // step (the machine is shared: the minimum is the step's own cost, as in bench/)
    const t0 = performance.now();
    let steps = 0, ms = Infinity;
    while (performance.now() - t0 < 1500) {
      const w0 = performance.now();
      let k = 0;
      do { if (!sim.step()) break; ++k; } while (performance.now() - w0 < 100);
      if (k === 0) break;
      steps += k;
      ms = Math.min(ms, (performance.now() - w0) / k);
    }
    return { kernels: sim.kernels(), dt: sim.params().dt, status: sim.status().state, steps,
             msPerStep: ms, possible: 1000 / ms, run: app.stats.stepsPerSecond,
             readout: document.getElementById("readout").innerText };
  });
}

await check("no console errors, page errors or failed requests", async () => {
  expect(problems.length === 0, problems.slice(0, 5).join("\n"));
  return "none";
});

await context.close();
server.close();
rmSync(profile, { recursive: true, force: true });

const passed = results.filter((r) => r.ok && !r.skipped).length;
const failed = results.filter((r) => !r.ok).length;
const skipped = results.filter((r) => r.skipped).length;
console.log(`${build.build}: ${passed} passed, ${failed} failed${skipped ? `, ${skipped} skipped` : ""}`);
process.exit(failed ? 1 : 0);
