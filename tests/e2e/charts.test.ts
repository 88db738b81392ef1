import fc from "fast-check";
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, test } from "vitest";
import { computeDesign, DEFAULTS } from "../../src/index.ts";
import { FIGURES } from "../../src/charts/registry.ts";
import { ARTIFACTS, BASE_URL, CHROMIUM, SKIP_REASON, launch, watchErrors } from "./support.ts";
import { drawnSince, editInPage, markerOf, patchAgainstPlotly, plotted, recordDraws, scrollThroughCharts, settledBox, type ChartDom } from "./chartsSupport.ts";

const IDS = FIGURES.map((f) => f.id);
const expectedTraces = Object.fromEntries(FIGURES.map((f) => [f.id, f.build(DEFAULTS, computeDesign(DEFAULTS)).data.length]));

describe.skipIf(CHROMIUM === null)(`chart panel (${CHROMIUM === null ? SKIP_REASON : "Chromium"})`, () => {
  let browser: Browser;
  beforeAll(async () => { browser = await launch(); });
  afterAll(async () => { await browser.close(); });

  async function open(width = 1280, height = 800): Promise<{ page: Page; errors: string[] }> {
    const page = await browser.newPage({ viewport: { width, height }, acceptDownloads: true });
    const errors = watchErrors(page);
    await recordDraws(page);
    await page.goto(BASE_URL);
    // On a phone Plotly loads only when the panel approaches the viewport.
    await page.locator("#charts").scrollIntoViewIfNeeded();
    await page.waitForSelector("#charts[data-charts=ready]");
    await scrollThroughCharts(page);
    for (const id of IDS) await expect.poll(async () => (await plotted(page, id))?.length, { timeout: 10_000 }).toBe(expectedTraces[id]);
    return { page, errors };
  }

  test("all eleven charts render with their traces, in containers data-figure 3 … 13, without console errors", async () => {
    const { page, errors } = await open();
    expect(await page.locator("[data-figure]").evaluateAll((els) => els.map((e) => e.getAttribute("data-figure")))).toEqual(IDS);
    expect(await page.locator("[data-figure] .js-plotly-plot").count()).toBe(11);
    expect(errors).toEqual([]);
    await page.close();
  });

  test("editing m moves the marker up in Figs. 3, 5, 6, along x in Fig. 4, and not in Fig. 7", async () => {
    const { page, errors } = await open();
    const before = Object.fromEntries(await Promise.all(["3", "4", "5", "6", "7"].map(async (id) => [id, await markerOf(page, id)])));
    await page.fill("input[name=m]", "3");
    await scrollThroughCharts(page);
    await expect.poll(async () => (await markerOf(page, "4"))?.x, { timeout: 10_000 }).toBe(3);
    for (const id of ["3", "5", "6"]) {
      await expect.poll(async () => (await markerOf(page, id))?.y ?? 0, { timeout: 10_000 }).toBeGreaterThan((before[id]?.y ?? Infinity) * 1.3);
      expect((await markerOf(page, id))?.x).toBe(before[id]?.x);
    }
    const m = computeDesign({ ...DEFAULTS, m: 3 });
    expect((await markerOf(page, "3"))?.y).toBeCloseTo(m.pump.flow ?? NaN, 9);
    const eps = await markerOf(page, "7");
    expect(eps?.x).toBe(before["7"]?.x);
    expect(eps?.y).toBeCloseTo(before["7"]?.y ?? NaN, 12); // εα does not depend on m (to rounding)
    expect(errors).toEqual([]);
    await page.close();
  });

  test("a chart's CSV download holds the plotted numbers", async () => {
    const { page, errors } = await open();
    const traces = (await plotted(page, "3")) ?? [];
    const [download] = await Promise.all([page.waitForEvent("download"), page.click('[data-figure="3"] .csv-button')]);
    expect(download.suggestedFilename()).toBe("gear-pump-fig03.csv");
    const csv = readFileSync(await download.path(), "utf8");
    const marker = traces.find((t) => t.name === "Current design");
    expect(csv).toContain(`Current design,${marker?.x[0]},${marker?.y[0]},`);
    const v = traces.find((t) => t.name.startsWith("V:"));
    for (let i = 0; i < (v?.x.length ?? 0); i += 7) expect(csv).toContain(`,${v?.x[i]},${v?.y[i] ?? ""},`);
    // A "# title — caption" line, the header, one row per plotted point (the gap trace's
    // undrawn point, there when nothing fails, is no data).
    expect(csv).toMatch(/^# Fig\. 3 · /);
    const points = traces.reduce((n, t) => n + t.y.filter((y) => t.name !== "Not buildable (hover)" || y !== null).length, 0);
    expect(csv.trimEnd().split("\r\n")).toHaveLength(2 + points);
    expect(errors).toEqual([]);
    await page.close();
  });

  test("the PNG button downloads the chart as shown, drawn with its title (which the page shows as HTML)", async () => {
    const { page, errors } = await open();
    const card = page.locator('[data-figure="3"]');
    await card.scrollIntoViewIfNeeded();
    await card.hover();
    const [download] = await Promise.all([
      page.waitForEvent("download"),
      card.locator('.modebar-btn[data-title="Download plot as a PNG (with its title)"]').click(),
    ]);
    expect(download.suggestedFilename()).toBe("gear-pump-fig03.png");
    const png = readFileSync(await download.path());
    expect(png.subarray(1, 4).toString("latin1")).toBe("PNG");
    // IHDR: width and height at scale 2 of the plot box; taller than the page's plot, by the title lines.
    const plotBox = await settledBox(page, '[data-figure="3"] .chart-plot');
    expect(Math.abs(png.readUInt32BE(16) - 2 * plotBox.width)).toBeLessThanOrEqual(2);
    expect(png.readUInt32BE(20)).toBeGreaterThan(2 * plotBox.height);
    expect(errors).toEqual([]);
    await page.close();
  });

  test("an edit patches the drawn SVG at once, exactly as Plotly then redraws it, and Plotly's state catches up", async () => {
    const { page, errors } = await open();
    const svgOf = (d: ChartDom) => ({ lines: d.lines, points: d.points, hidden: d.hidden });
    // Every edit a new value, so Plotly's state before it (whichever edit it caught up with) differs.
    // Measured element counts (line segments / markers) of the x1 cases: Fig. 9 0.2 → 0.1: 5 → 4
    // segments, 35 → 37 markers; Fig. 7 −0.3 → −0.4: 5 → 8 markers; Fig. 12 0.5 → 0.4: 7 → 6.
    const cases = [
      ["3", "m", "2.45", "2.4"], ["4", "m", "2.35", "2.3"],
      ["9", "x1", "0.2", "0.1"], ["7", "x1", "-0.3", "-0.4"], ["12", "x1", "0.5", "0.4"],
    ] as const;
    for (const [id, field, warm, value] of cases) {
      await page.locator(`[data-figure="${id}"]`).scrollIntoViewIfNeeded();
      await page.waitForTimeout(300);
      // The first edit of a burst may need Plotly (an axis grows, a gap appears); the next one is a patch.
      const t0 = await page.evaluate(() => performance.now());
      await editInPage(page, id, field, warm);
      await drawnSince(page, id, t0);
      await page.waitForTimeout(40); // a frame or two: the next edit is drawn in its input task
      const { before, after } = await editInPage(page, id, field, value);
      // On screen the curves moved, while Plotly still holds the old data (hover catches up later).
      expect(svgOf(after), `Fig. ${id} redrawn`).not.toEqual(svgOf(before));
      expect(after.data, `Fig. ${id}: Plotly not called yet`).toEqual(before.data);
      // Reconciled after 150 ms without edits (the axes refit only after 700 ms).
      await page.waitForTimeout(400);
      const now = await editInPage(page, id, null, "");
      expect(now.before.data, `Fig. ${id}: Plotly caught up`).not.toEqual(before.data);
      // Plotly's own drawing of the new data: the same path strings, marker positions and visibility.
      expect(svgOf(now.before), `Fig. ${id}: patch = Plotly`).toEqual(svgOf(after));
      await page.waitForTimeout(600);
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  // Found, and fixed: a trace that empties or fills makes Plotly drop or add its legend
  // entry, which moves the plot area by a legend row (a patch or a traces-only redraw kept
  // the old one); and Plotly cuts a line 20 plot sizes off the plot, which a patch does not.
  test("property: after any edit of m, x1 or z1, each patched chart equals Plotly's own redraw of it", async () => {
    const { page, errors } = await open();
    await page.locator('[data-figure="7"]').scrollIntoViewIfNeeded();
    await page.waitForTimeout(300);
    const edit = fc.oneof(
      fc.record({ field: fc.constant("m"), value: fc.integer({ min: 15, max: 40 }).map((v) => String(v / 10)) }),
      fc.record({ field: fc.constant("x1"), value: fc.integer({ min: -40, max: 60 }).map((v) => String(v / 100)) }),
      fc.record({ field: fc.constant("z1"), value: fc.integer({ min: 9, max: 30 }).map(String) }),
    );
    let patched = 0;
    await fc.assert(fc.asyncProperty(fc.array(edit, { minLength: 2, maxLength: 4 }), async (edits) => {
      for (const e of edits) {
        for (const c of await patchAgainstPlotly(page, ["7", "8", "9", "10"], e.field, e.value)) {
          if (c.drawn === null) continue;
          patched++;
          expect(c.shown, `Fig. ${c.id} after ${e.field} = ${e.value}`).toBe(c.drawn);
        }
      }
    }), { numRuns: 12, seed: 1 });
    expect(patched, "some edits were patches").toBeGreaterThan(5);
    expect(errors).toEqual([]);
    await page.close();
  });

  test("a patch that draws a trace from a kept element after the colour scheme changed twice has the scheme's colours", async () => {
    // Found in review: the kept element was Plotly's own, which Plotly restyles in place.
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, colorScheme: "light" });
    const errors = watchErrors(page);
    await recordDraws(page);
    await page.goto(BASE_URL);
    await page.waitForSelector("#charts[data-charts=ready]");
    await page.locator('[data-figure="3"]').scrollIntoViewIfNeeded();
    await page.waitForTimeout(1000);
    // Fig. 3 has gaps at x1 = −0.2 and −0.3 (the second is patched and keeps a gap marker),
    // none at the paper's −0.08, and gaps again at −0.2: drawn from the kept marker.
    const steps = [["light", "-0.2"], ["light", "-0.3"], ["dark", "-0.31"], ["dark", "-0.08"], ["light", "-0.2"]] as const;
    let last: Awaited<ReturnType<typeof patchAgainstPlotly>> = [];
    for (const [scheme, x1] of steps) {
      await page.emulateMedia({ colorScheme: scheme });
      await page.waitForTimeout(1200);
      last = await patchAgainstPlotly(page, ["3"], "x1", x1);
    }
    expect(last[0]?.drawn, "patched, and not redrawn in between").not.toBeNull();
    expect(last[0]?.shown).toBe(last[0]?.drawn);
    expect(errors).toEqual([]);
    await page.close();
  });

  test("while the user is zoomed in, an edit is patched in the zoom's mapping, and hides the marker outside it as Plotly does", async () => {
    const { page, errors } = await open();
    const svgOf = (d: ChartDom) => ({ lines: d.lines, points: d.points, hidden: d.hidden });
    await page.locator('[data-figure="3"]').scrollIntoViewIfNeeded();
    await page.waitForTimeout(300);
    const t0 = await page.evaluate(() => performance.now());
    await editInPage(page, "3", "m", "2.5");
    await drawnSince(page, "3", t0);
    // Zoom as a user does: a box around the design marker.
    const traces = (await plotted(page, "3")) ?? [];
    const index = traces.findIndex((t) => t.name === "Current design");
    const dot = await page.locator('[data-figure="3"] .scatterlayer .trace').nth(index).locator("path.point").first().boundingBox();
    if (dot === null) throw new Error("no design marker");
    const [cx, cy] = [dot.x + dot.width / 2, dot.y + dot.height / 2];
    await page.mouse.move(cx - 40, cy - 30);
    await page.mouse.down();
    await page.mouse.move(cx + 40, cy + 30, { steps: 8 });
    await page.mouse.up();
    await page.waitForTimeout(400);
    // m = 4 moves the marker far up (Q ∝ m²), out of the zoomed view: Plotly hides it there.
    const { before, after } = await editInPage(page, "3", "m", "4");
    expect(before.hidden, "the marker is in the zoomed view").not.toContain("none");
    expect(after.hidden, "and leaves it").toContain("none");
    expect(svgOf(after), "redrawn").not.toEqual(svgOf(before));
    expect(after.data, "patched: Plotly not called yet").toEqual(before.data);
    await page.waitForTimeout(400);
    const now = await editInPage(page, "3", null, "");
    expect(now.before.data, "Plotly caught up").not.toEqual(before.data);
    expect(svgOf(now.before), "patch = Plotly, zoomed").toEqual(svgOf(after));
    expect(errors).toEqual([]);
    await page.close();
  });

  test("after a zoom reset (autorange) an edit is drawn by Plotly, not patched (the range follows the data)", async () => {
    const { page, errors } = await open();
    await page.locator('[data-figure="3"]').scrollIntoViewIfNeeded();
    const b = await settledBox(page, "[data-figure='3'] .nsewdrag");
    await page.mouse.dblclick(b.x + b.width / 2, b.y + b.height / 2);
    await page.waitForTimeout(300);
    await page.mouse.move(2, 2);
    // The first edit may grow the axis (a full redraw anyway); the second would be a patch.
    await page.fill("input[name=m]", "2.4");
    await page.waitForTimeout(50);
    const t0 = await page.evaluate(() => performance.now());
    await page.fill("input[name=m]", "2.38");
    // When the loop has drawn it (a frame or two later), Plotly holds the new data: not a patch.
    await drawnSince(page, "3", t0);
    expect((await markerOf(page, "3"))?.y ?? Number.NaN, "Plotly drew the edit itself").toBeCloseTo(computeDesign({ ...DEFAULTS, m: 2.38 }).pump.flow ?? Number.NaN, 6);
    expect(errors).toEqual([]);
    await page.close();
  });

  test("hovering a chart right after an edit shows the new design (Plotly is brought up to date on pointer entry)", async () => {
    const { page, errors } = await open();
    const card = page.locator('[data-figure="4"]');
    await card.scrollIntoViewIfNeeded();
    await page.waitForTimeout(300);
    await page.mouse.move(2, 2);
    const marker = (d: ChartDom | null) => d?.data.find((t) => t.name === "Current design")?.x[0];
    const { after, entered } = await editInPage(page, "4", "m", "3.1", true);
    // Patched, Plotly not called yet; pointer entry brings it up to date in the same task.
    expect([marker(after), marker(entered)], "caught up on pointer entry").toEqual([2.5, 3.1]);
    // And a real hover at the marker's new position reads the new design.
    const index = after.data.findIndex((t) => t.name === "Current design");
    const dot = await card.locator(".scatterlayer .trace").nth(index).locator("path.point").first().boundingBox();
    if (dot === null) throw new Error("no design marker");
    await page.mouse.move(dot.x + dot.width / 2, dot.y + dot.height / 2);
    await expect.poll(() => card.locator(".hoverlayer").textContent(), { timeout: 3000 }).toMatch(/m = 3\.10? mm/);
    expect(errors).toEqual([]);
    await page.close();
  });

  test("a sweep range typed in a chart is validated at the field and redraws the chart", async () => {
    const { page } = await open();
    await page.fill('[data-figure="3"] input[name="f3-to"]', "300");
    await expect.poll(() => page.textContent("#range-3-to-error")).toMatch(/from 5 to 200/);
    await page.fill('[data-figure="3"] input[name="f3-to"]', "20");
    await expect.poll(() => page.textContent("#range-3-to-error")).toBe("");
    await expect.poll(async () => (await plotted(page, "3"))?.[1]?.x.at(-1)).toBe(20);
    await page.close();
  });

  test("on a phone Plotly is fetched only when the chart panel approaches, on a laptop right after first paint", async () => {
    for (const [width, height, eager] of [[390, 844, false], [1280, 800, true]] as const) {
      const page = await browser.newPage({ viewport: { width, height } });
      const fetched: string[] = [];
      page.on("request", (r) => { if (/plotly/.test(r.url())) fetched.push(r.url()); });
      await page.goto(BASE_URL);
      await page.waitForSelector("[data-result='pump.flow']");
      await page.waitForTimeout(1500);
      expect(fetched.length > 0, `${width} px: Plotly fetched before scrolling`).toBe(eager);
      await page.locator("#charts").scrollIntoViewIfNeeded();
      await page.waitForSelector("#charts[data-charts=ready]");
      expect(fetched.length).toBe(1);
      await page.close();
    }
  });

  test("a zoom survives an edit; after a reset (autorange) the chart follows the design again", async () => {
    const { page } = await open();
    const yRange = () => page.evaluate(() => {
      const gd = document.querySelector("[data-figure='4'] .js-plotly-plot") as unknown as { layout: { yaxis: { range: number[] } } };
      return [...gd.layout.yaxis.range];
    });
    // Zoom as a user does: drag a box on the plot area; reset with a double click.
    await page.locator("[data-figure='4']").scrollIntoViewIfNeeded();
    const b2 = await settledBox(page, "[data-figure='4'] .nsewdrag");
    await page.mouse.move(b2.x + b2.width * 0.3, b2.y + b2.height * 0.3);
    await page.mouse.down();
    await page.mouse.move(b2.x + b2.width * 0.6, b2.y + b2.height * 0.6, { steps: 8 });
    await page.mouse.up();
    await expect.poll(async () => (await yRange())[1], { timeout: 5000 }).toBeLessThan(300);
    const zoomed = await yRange();
    await page.fill("input[name=m]", "3");
    await expect.poll(async () => (await markerOf(page, "4"))?.x, { timeout: 10_000 }).toBe(3);
    expect(await yRange()).toEqual(zoomed);
    await page.mouse.dblclick(b2.x + b2.width * 0.5, b2.y + b2.height * 0.5);
    await page.waitForTimeout(300);
    await page.fill("input[name=m]", "7");
    await expect.poll(async () => (await markerOf(page, "4"))?.x, { timeout: 10_000 }).toBe(7);
    const [, top] = await yRange();
    const marker = await markerOf(page, "4");
    expect(top).toBeGreaterThan(marker?.y ?? Infinity);
    await page.close();
  });

  test("after a zoom and a reset to the chart's own axes (double click or the home button), edits refit the axes again", async () => {
    // Found in exploratory testing: a reset sends ranges, not autorange, and counted as a zoom.
    const { page, errors } = await open();
    const yRange = () => page.evaluate(() => {
      const gd = document.querySelector("[data-figure='3'] .js-plotly-plot") as unknown as { layout: { yaxis: { range: number[] } } };
      return [...gd.layout.yaxis.range];
    });
    await page.locator("[data-figure='3']").scrollIntoViewIfNeeded();
    for (const reset of ["dblclick", "home"] as const) {
      const own = await yRange();
      const b = await settledBox(page, "[data-figure='3'] .nsewdrag");
      await page.mouse.move(b.x + b.width * 0.3, b.y + b.height * 0.3);
      await page.mouse.down();
      await page.mouse.move(b.x + b.width * 0.6, b.y + b.height * 0.6, { steps: 8 });
      await page.mouse.up();
      await expect.poll(async () => (await yRange())[1], { timeout: 5000 }).toBeLessThan(own[1] ?? 0);
      if (reset === "dblclick") await page.mouse.dblclick(b.x + b.width * 0.5, b.y + b.height * 0.5);
      else await page.locator("[data-figure='3'] .modebar-btn[data-attr='zoom'][data-val='reset']").click();
      await expect.poll(yRange, { timeout: 5000 }).toEqual(own);
      await page.mouse.move(2, 2);
      // Q ∝ n: 4× the speed needs about 4× the axis. Refitted 700 ms after the edit (during a
      // burst the axis only grows): the range the figure itself fits for that design.
      const p = { ...DEFAULTS, n: reset === "dblclick" ? 12000 : 3000 };
      await page.fill("input[name=n]", String(p.n));
      const fitted = FIGURES[0]?.build(p, computeDesign(p)).layout.yaxis.range;
      await expect.poll(yRange, { timeout: 5000 }).toEqual(fitted === undefined ? [] : [...fitted]);
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  test("reset after edits while zoomed, autorange then edits, and a reset of a chart that had no data all end on the design's axes", async () => {
    // Found in review of the reset fix: each of these left the curves off the chart for good.
    const { page, errors } = await open();
    const yRange = (id: string) => page.evaluate((f) => {
      const gd = document.querySelector(`[data-figure='${f}'] .js-plotly-plot`) as unknown as { layout: { yaxis: { range: number[] } } };
      return [...gd.layout.yaxis.range];
    }, id);
    const fitted = (id: string, p: typeof DEFAULTS) => {
      const r = FIGURES.find((f) => f.id === id)?.build(p, computeDesign(p)).layout.yaxis.range;
      return r === undefined ? [] : [...r];
    };
    const box = (id: string) => settledBox(page, `[data-figure='${id}'] .nsewdrag`);
    const dblclick = async (id: string) => {
      const b = await box(id);
      await page.mouse.dblclick(b.x + b.width * 0.5, b.y + b.height * 0.5);
      await page.mouse.move(2, 2);
      await page.waitForTimeout(300);
    };
    await page.locator("[data-figure='3']").scrollIntoViewIfNeeded();
    // (a) Zoom, edit while zoomed, reset: the axes refit to the design as edited.
    const b = await box("3");
    await page.mouse.move(b.x + b.width * 0.3, b.y + b.height * 0.3);
    await page.mouse.down();
    await page.mouse.move(b.x + b.width * 0.6, b.y + b.height * 0.6, { steps: 8 });
    await page.mouse.up();
    await page.mouse.move(2, 2);
    await page.waitForTimeout(300);
    await page.fill("input[name=n]", "12000");
    await page.waitForTimeout(1000);
    await dblclick("3");
    await expect.poll(() => yRange("3"), { timeout: 5000 }).toEqual(fitted("3", { ...DEFAULTS, n: 12000 }));
    // (b) Double click on the design's axes autoranges; later edits keep the data in view.
    await dblclick("3");
    await page.fill("input[name=n]", "3000");
    await page.waitForTimeout(1000);
    await page.fill("input[name=n]", "12000");
    const qMax = Math.max(...(FIGURES[0]?.build({ ...DEFAULTS, n: 12000 }, computeDesign({ ...DEFAULTS, n: 12000 })).data
      .filter((t) => t.meta.role === "V").flatMap((t) => t.y.filter((y): y is number => y !== null)) ?? []));
    await expect.poll(async () => (await yRange("3"))[1] ?? 0, { timeout: 5000 }).toBeGreaterThanOrEqual(qMax);
    // (c) Fig. 13 has no y range of its own while the design delivers nothing: a reset then
    // autoranges, and once the design delivers again the axes are its own.
    await page.fill("input[name=n]", "3000");
    await page.locator("[data-figure='13']").scrollIntoViewIfNeeded();
    await page.fill("input[name=x1]", "-0.5");
    await page.waitForTimeout(1000);
    await dblclick("13");
    await page.fill("input[name=x1]", "-0.08");
    await page.fill("input[name=m]", "5");
    const p13 = { ...DEFAULTS, m: 5 };
    await expect.poll(async () => { const [lo, hi] = await yRange("13"); const [flo, fhi] = fitted("13", p13); return (lo ?? 0) <= (flo ?? 0) && (hi ?? 0) >= (fhi ?? 0); }, { timeout: 5000 }).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });

  test("axe-core finds no serious or critical violation in the drawn chart panel (light and dark)", async () => {
    const axePath = createRequire(import.meta.url).resolve("axe-core/axe.min.js");
    for (const colorScheme of ["light", "dark"] as const) {
      // bypassCSP only so that axe can be injected; the CSP itself is asserted in page.test.ts.
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, colorScheme, bypassCSP: true });
      await page.goto(BASE_URL);
      await page.locator("#charts").scrollIntoViewIfNeeded();
      await page.waitForSelector("#charts[data-charts=ready]");
      await scrollThroughCharts(page);
      for (const id of IDS) await expect.poll(async () => (await plotted(page, id))?.length, { timeout: 10_000 }).toBe(expectedTraces[id]);
      await page.addScriptTag({ path: axePath });
      const serious = await page.evaluate(async () => {
        type V = { id: string; impact: string | null; nodes: { target: unknown }[] };
        const axe = (window as unknown as { axe: { run: (c: unknown) => Promise<{ violations: V[] }> } }).axe;
        const { violations } = await axe.run({ include: [["#charts"]] });
        return violations.filter((v) => v.impact === "serious" || v.impact === "critical")
          .map((v) => `${v.impact} ${v.id} at ${JSON.stringify(v.nodes.slice(0, 3).map((n) => n.target))}`);
      });
      expect(serious, colorScheme).toEqual([]);
      await page.close();
    }
  });

  test.each([[1280, 800], [390, 844]])("screenshot of the chart panel at %i×%i", async (width, height) => {
    const { page, errors } = await open(width, height);
    await page.locator("#charts").screenshot({ path: `${ARTIFACTS}/charts-${width}x${height}.png` });
    const columns = await page.locator(".chart-grid").evaluate((g) => getComputedStyle(g).gridTemplateColumns.split(" ").length);
    expect(columns).toBe(width >= 1280 ? 2 : 1);
    expect(errors).toEqual([]);
    await page.close();
  });
});
