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
