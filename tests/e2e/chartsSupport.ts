import type { Page } from "playwright-core";

export interface PlottedTrace {
  readonly name: string;
  readonly x: readonly number[];
  readonly y: readonly (number | null)[];
}

/** The traces Plotly holds for a figure (gd.data), or null before it is drawn. */
export async function plotted(page: Page, figure: string): Promise<PlottedTrace[] | null> {
  return page.evaluate((id) => {
    const gd = document.querySelector(`[data-figure="${id}"] .js-plotly-plot`) as (HTMLElement & { data?: PlottedTrace[] }) | null;
    if (gd === null || gd.data === undefined) return null;
    return gd.data.map((t) => ({ name: t.name, x: [...t.x], y: [...t.y] }));
  }, figure);
}

/** The design marker (x, y) of a figure as plotted. */
export async function markerOf(page: Page, figure: string): Promise<{ x: number; y: number | null } | null> {
  const traces = await plotted(page, figure);
  const m = traces?.find((t) => t.name === "Current design");
  if (m === undefined || m.x[0] === undefined) return null;
  return { x: m.x[0], y: m.y[0] ?? null };
}

/** Scrolls every chart card into view once, so the viewport-first loop draws it now. */
export async function scrollThroughCharts(page: Page): Promise<void> {
  for (const card of await page.locator("[data-figure]").all()) {
    await card.scrollIntoViewIfNeeded();
    await page.waitForTimeout(30);
  }
}

/**
 * The box of the first element matching `selector` once it stops moving (two reads
 * 100 ms apart agree): cards scrolled in are laid out then, and may change size.
 */
export async function settledBox(page: Page, selector: string): Promise<{ x: number; y: number; width: number; height: number }> {
  let last = "";
  for (let i = 0; i < 50; i++) {
    const b = await page.locator(selector).first().boundingBox();
    const key = JSON.stringify(b);
    if (b !== null && key === last) return b;
    last = key;
    await page.waitForTimeout(100);
  }
  throw new Error(`${selector} did not settle`);
}

export interface ChartDom {
  readonly lines: readonly (string | null)[];
  readonly points: readonly (string | null)[];
  readonly hidden: readonly (string | null)[];
  /** Plotly's data (gd.data), as PlottedTrace. */
  readonly data: readonly PlottedTrace[];
}

/**
 * In one task inside the page (no round trips, so nothing else can run in between, such
 * as the idle catch-up 150 ms after an edit): the chart's SVG and Plotly data, then an
 * input event on `field` (the first edit within a frame is drawn in the input task
 * itself), the same again, and (with `enter`) after a pointerenter. Synchronous on
 * purpose: V8 may collect a promise that only the debugger protocol awaits.
 */
export function editInPage(page: Page, figure: string, field: string | null, value: string, enter = false): Promise<{ before: ChartDom; after: ChartDom; entered: ChartDom | null }> {
  return page.evaluate(([fig, name, v, pointer]) => {
    const root = document.querySelector(`[data-figure="${fig}"] .js-plotly-plot`) as (HTMLElement & { data?: PlottedTrace[] }) | null;
    const attrs = (sel: string, a: string) => [...(root?.querySelectorAll(sel) ?? [])].map((e) => e.getAttribute(a));
    const dom = (): ChartDom => ({
      lines: attrs(".scatterlayer path.js-line", "d"),
      points: attrs(".scatterlayer path.point", "transform"),
      hidden: attrs(".scatterlayer path.point", "display"),
      data: (root?.data ?? []).map((t) => ({ name: t.name, x: [...t.x], y: [...t.y] })),
    });
    const before = dom();
    const input = name === null ? null : document.querySelector(`input[name=${name}]`) as HTMLInputElement;
    if (input !== null) { input.value = v; input.dispatchEvent(new Event("input", { bubbles: true })); }
    const after = dom();
    if (!pointer) return { before, after, entered: null };
    root?.dispatchEvent(new PointerEvent("pointerenter"));
    return { before, after, entered: dom() };
  }, [figure, field, value, enter] as const);
}

/** Records the render loop's draws (its timing hook, as scripts/bench-ui.mjs uses it); call before goto. */
export async function recordDraws(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { __draws: [string, number][]; __gpdBench: unknown };
    w.__draws = [];
    w.__gpdBench = { drawn: (id: string, at: number) => { w.__draws.push([id, at]); }, frameEnd: () => undefined };
  });
}

/** Waits until the chart `figure` was drawn after `since` (performance.now() in the page). */
export async function drawnSince(page: Page, figure: string, since: number): Promise<void> {
  await page.waitForFunction(([f, t]) => (window as unknown as { __draws: [string, number][] }).__draws.some(([id, at]) => id === f && at > t), [figure, since] as const);
}

/** A patched chart's SVG on screen, and Plotly's own redraw of the same data (null: not comparable). */
export interface PatchCheck {
  readonly id: string;
  readonly shown: string;
  readonly drawn: string | null;
}

/**
 * Edits `field` a frame or two after the last edit (so the edit is drawn in its input
 * task), then for each chart: its SVG as one string (line paths, marker positions,
 * visibility, and each element's inline style, clip and class, which a clone must match)
 * and, after pointer entry made Plotly redraw a patched chart from the new data, Plotly's
 * own SVG. `drawn` is null where the chart was not patched, or where the render loop drew
 * it again in between (the axes refit 700 ms after the last edit).
 */
export async function patchAgainstPlotly(page: Page, figures: readonly string[], field: string, value: string): Promise<PatchCheck[]> {
  await page.waitForTimeout(40);
  // In one page task: the edit (patched at once), each chart's SVG and Plotly data, then pointer entry...
  const out = await page.evaluate(([figs, name, v]) => {
    const w = window as unknown as { chartSvg: (root: Element) => string };
    w.chartSvg = (root) => ["d", "transform", "display", "style", "clip-path", "class"].map((a) =>
      [...root.querySelectorAll(".scatterlayer path.js-line, .scatterlayer path.point")].map((el) => el.getAttribute(a)).join("|")).join("#");
    const input = document.querySelector(`input[name=${name}]`) as HTMLInputElement;
    input.value = v;
    input.dispatchEvent(new Event("input", { bubbles: true }));
    const at = performance.now();
    return figs.map((id) => {
      const root = document.querySelector(`[data-figure="${id}"] .js-plotly-plot`) as HTMLElement & { data: unknown[] };
      const data = JSON.stringify(root.data);
      const shown = w.chartSvg(root);
      root.dispatchEvent(new PointerEvent("pointerenter"));
      return { id, at, wasPatch: JSON.stringify(root.data) !== data, shown };
    });
  }, [figures, field, value] as const);
  // ... and, in the next task (Plotly may finish its redraw in a microtask), what Plotly drew.
  const drawn = await page.evaluate(([figs, at]) => figs.map((id) => {
    const w = window as unknown as { chartSvg: (r: Element) => string; __draws: [string, number][] };
    const redrawn = w.__draws.some(([f, t]) => f === id && t > at);
    return redrawn ? null : w.chartSvg(document.querySelector(`[data-figure="${id}"] .js-plotly-plot`) as Element);
  }), [figures, out[0]?.at ?? 0] as const);
  return out.map((c, k) => ({ id: c.id, shown: c.shown, drawn: c.wasPatch ? drawn[k] ?? null : null }));
}
