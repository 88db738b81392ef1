// UI benchmark (npm run bench:ui): the built page in headless Chromium at 1280×800.
// Run `npm run build` first. Reports edit → update latencies, load timings, JS size and heap.
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { gzipSync } from "node:zlib";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, findChromium } from "./chromium.mjs";
import { serveStatic } from "./serve-static.mjs";

const EDITS = 60;
/** The field edited (default m); `npm run bench:ui -- x1` drags the profile shift instead. */
const FIELD = process.argv[2] ?? "m";
/** 20 values swept up, then again from the start (m 2.0 … 3.9 mm; x1 −0.3 … 0.65). */
const valueAt = (i) => (FIELD === "m" ? 2 + (i % 20) * 0.1 : FIELD === "x1" ? -0.3 + (i % 20) * 0.05 : FIELD === "z1" ? 10 + (i % 20) : Number.NaN);
const SETTLE_MS = 40;
const chromiumPath = findChromium();
if (chromiumPath === null) { console.error("bench:ui needs Chromium at /usr/bin/chromium"); process.exit(1); }

/**
 * Installed before the page's scripts: the render loop reports to it (absent in normal use).
 * A chart counts as drawn when a message posted at its draw arrives: after the promise
 * work Plotly left (microtasks) and after the frame that shows it was rendered (tasks
 * queued during a frame run after its paint; a draw outside a frame posts from the next
 * frame). `at` is when the draw call returned; `frames` holds the end of each frame's
 * chart callback. Reconciles (Plotly catching up after patches) are counted apart.
 */
function installHook() {
  window.__gpdLog = { drawn: [], frames: [], kinds: {}, reconciled: [] };
  window.__gpdBench = {
    drawn: (id, at, inFrame) => {
      const d = { id, at, done: null };
      window.__gpdLog.drawn.push(d);
      const ch = new MessageChannel();
      ch.port1.onmessage = () => { d.done = performance.now(); };
      // Drawn outside a frame (in the input task or idle time): on screen after the next frame.
      if (inFrame) ch.port2.postMessage(0);
      else requestAnimationFrame(() => ch.port2.postMessage(0));
    },
    frameEnd: (at) => window.__gpdLog.frames.push(at),
    update: (id, kind) => { window.__gpdLog.kinds[kind] = (window.__gpdLog.kinds[kind] ?? 0) + 1; },
    reconciled: (id, at) => { window.__gpdLog.reconciled.push({ id, at }); },
  };
}

/**
 * One edit of a field inside the page; resolves with its latencies (ms from the input
 * event). `frame` is when the first animation frame after the input began on the main
 * thread; the first visible chart is drawn in the input task itself or in that frame.
 */
function editOnce([field, value]) {
  return new Promise((resolve) => {
    const log = window.__gpdLog;
    const input = document.querySelector(`input[name=${field}]`);
    const results = document.querySelector("#results") ?? document.body;
    const visible = [...document.querySelectorAll("[data-figure]")].filter((c) => {
      const r = c.getBoundingClientRect();
      return r.bottom > 0 && r.top < innerHeight;
    }).map((c) => c.dataset.figure);
    // The results count as updated when the frame after their first DOM write was rendered.
    let resultsAt = null;
    let resultsWritten = false;
    const mo = new MutationObserver(() => {
      if (resultsWritten) return;
      resultsWritten = true;
      const ch = new MessageChannel();
      ch.port1.onmessage = () => { resultsAt = performance.now(); };
      requestAnimationFrame(() => ch.port2.postMessage(0));
    });
    mo.observe(results, { subtree: true, childList: true, characterData: true });
    const d0 = log.drawn.length;
    // Requested before the input, so it runs first in the next frame: when that frame began.
    let frame = NaN;
    requestAnimationFrame(() => { frame = performance.now(); });
    const t0 = performance.now();
    input.value = String(value);
    input.dispatchEvent(new Event("input", { bubbles: true }));
    const poll = () => {
      const drawn = log.drawn.slice(d0);
      if (Number.isNaN(frame) || new Set(drawn.map((d) => d.id)).size < 11 || drawn.some((d) => d.done === null) || resultsAt === null) { setTimeout(poll, 5); return; }
      mo.disconnect();
      const vis = drawn.filter((d) => visible.includes(d.id));
      const first = vis.reduce((a, d) => (a === null || d.done < a.done ? d : a), null);
      resolve({
        frameWait: frame - t0,
        // Drawn in the input task (before the frame) or in the first frame's callbacks.
        firstFrame: first !== null && (first.at < frame || first.at <= (log.frames.find((f) => f >= frame) ?? -Infinity)) ? 1 : 0,
        results: resultsAt - t0,
        firstVisible: vis.length === 0 ? NaN : Math.min(...vis.map((d) => d.done)) - t0,
        allVisible: vis.length === 0 ? NaN : Math.max(...vis.map((d) => d.done)) - t0,
        all: Math.max(...drawn.map((d) => d.done)) - t0,
        visibleCount: visible.length,
      });
    };
    poll();
  });
}

const pct = (xs, q) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(q * s.length))] ?? NaN; };
const f1 = (v) => (Number.isFinite(v) ? v.toFixed(1) : "—");

function bundleSizes() {
  const dir = "dist/assets";
  const files = readdirSync(dir).filter((f) => f.endsWith(".js"));
  let raw = 0; let gz = 0;
  for (const f of files) { const b = readFileSync(join(dir, f)); raw += b.length; gz += gzipSync(b, { level: 9 }).length; }
  return { raw, gz, files: files.length };
}

const server = await serveStatic("dist", "/tools/gear-pump/");
const browser = await chromium.launch({ executablePath: chromiumPath, args: CHROMIUM_ARGS });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.addInitScript(installHook);
  await page.goto(server.url);
  await page.waitForFunction(() => window.__gpdLog.drawn.length >= 11, null, { timeout: 30_000 });
  const load = await page.evaluate(() => ({
    fcp: performance.getEntriesByName("first-contentful-paint")[0]?.startTime ?? NaN,
    firstChart: Math.min(...window.__gpdLog.drawn.map((d) => d.done ?? d.at)),
    allCharts: Math.max(...window.__gpdLog.drawn.map((d) => d.done ?? d.at)),
  }));
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("HeapProfiler.collectGarbage");
  const heap = (await cdp.send("Runtime.getHeapUsage")).usedSize;
  await page.locator("#charts .chart-grid").scrollIntoViewIfNeeded();
  await page.waitForTimeout(300);
  await page.evaluate(() => { window.__gpdLog.kinds = {}; });
  const runs = [];
  let lastEdit = 0;
  for (let i = 0; i < EDITS; i++) {
    lastEdit = await page.evaluate(() => performance.now());
    runs.push(await page.evaluate(editOnce, [FIELD, valueAt(i)]));
    await page.waitForTimeout(SETTLE_MS);
  }
  // After the last edit: Plotly catches up (hover) once the edits pause, and the axes refit.
  const after = await page.evaluate(async (t0) => {
    await new Promise((r) => setTimeout(r, 2500));
    const log = window.__gpdLog;
    const rec = log.reconciled.filter((r) => r.at > t0);
    const drawn = log.drawn.filter((d) => d.at > t0 + 300);
    return { reconciled: rec.length === 0 ? NaN : Math.max(...rec.map((r) => r.at)) - t0, refit: drawn.length === 0 ? NaN : Math.max(...drawn.map((d) => d.done ?? d.at)) - t0 };
  }, lastEdit);
  const { raw, gz, files } = bundleSizes();
  const row = (name, xs, target) => [name, f1(pct(xs, 0.5)), f1(pct(xs, 0.95)), target];
  const rows = [
    ["metric", "median ms", "p95 ms", "target"],
    row("input → results table on screen", runs.map((r) => r.results), "p95 ≤ 17"),
    row("input → first visible chart on screen", runs.map((r) => r.firstVisible), "p95 ≤ 17"),
    row("  of which: input → next frame begins", runs.map((r) => r.frameWait), ""),
    row("  of which: frame begins → first visible chart on screen", runs.map((r) => r.firstVisible - r.frameWait), ""),
    ["  first visible chart drawn in the first frame after the input", `${runs.filter((r) => r.firstFrame === 1).length} of ${runs.length}`, "", ""],
    row(`input → all visible charts (${runs[0]?.visibleCount ?? 0}) on screen`, runs.map((r) => r.allVisible), "p95 ≤ 50"),
    row("input → all eleven charts drawn", runs.map((r) => r.all), "p95 ≤ 120"),
    ["last edit → every chart's Plotly state caught up (hover)", f1(after.reconciled), "", ""],
    ["last edit → axes refitted to the data (settled)", f1(after.refit), "", ""],
    ["navigation → form + results painted (FCP)", f1(load.fcp), "", "≤ 300"],
    ["navigation → first chart drawn", f1(load.firstChart), "", "≤ 800"],
    ["navigation → all eleven charts drawn", f1(load.allCharts), "", ""],
    ["JS bundle raw / gzip (kB)", (raw / 1024).toFixed(1), (gz / 1024).toFixed(1), `gzip ≤ 430 (${files} files)`],
    ["JS heap after load (MB)", (heap / 1048576).toFixed(1), "", ""],
  ];
  const widths = rows[0].map((_, c) => Math.max(...rows.map((r) => String(r[c]).length)));
  for (const r of rows) console.log(r.map((v, c) => String(v).padEnd(widths[c])).join("  "));
  const kinds = await page.evaluate(() => window.__gpdLog.kinds);
  console.log(`(${EDITS} edits of ${FIELD} at 1280×800, ${SETTLE_MS} ms apart after each is drawn — a drag: Plotly catches up only after 150 ms without edits;`);
  console.log(` chart panel scrolled into view; chart updates by kind, "reconcile" = Plotly catching up: ${JSON.stringify(kinds)})`);
} finally {
  await browser.close();
  await server.close();
}
