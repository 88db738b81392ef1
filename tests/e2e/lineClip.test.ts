import fc from "fast-check";
import { createRequire } from "node:module";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, test } from "vitest";
import { clipRun, type Pt } from "../../src/ui/charts/lineClip.ts";
import { CHROMIUM, SKIP_REASON, launch } from "./support.ts";

/**
 * clipRun against Plotly itself: random lines, some points out to 300 plot sizes off the
 * plot in x, y or both, drawn by the Plotly bundle the page ships (as a classic script in a blank page),
 * and the path Plotly wrote compared with "M" + clipRun(its own pixel points).join("L").
 */
const PLOTLY = createRequire(import.meta.url).resolve("plotly.js-basic-dist-min/plotly-basic.min.js");
const [W, H] = [400, 250];

describe.skipIf(CHROMIUM === null)(`clipRun = Plotly's line cut (${CHROMIUM === null ? SKIP_REASON : "Chromium"})`, () => {
  let browser: Browser;
  let page: Page;
  beforeAll(async () => {
    browser = await launch();
    page = await browser.newPage();
    await page.setContent(`<div id="gd" style="width:${W}px;height:${H}px"></div>`);
    await page.addScriptTag({ path: PLOTLY });
  });
  afterAll(async () => { await browser.close(); });

  /** Plotly's path for a line through (xs, ys) on 0…10 axes, and the pixel points of its run. */
  function draw(xs: readonly number[], ys: readonly number[]): Promise<{ d: string | null; pts: Pt[]; xLen: number; yLen: number }> {
    return page.evaluate(async ([x, y, w, h]) => {
      const P = (window as unknown as { Plotly: { react(gd: HTMLElement, data: unknown[], layout: unknown): Promise<unknown> } }).Plotly;
      const gd = document.getElementById("gd") as HTMLElement & { _fullLayout: Record<string, { c2p(v: number): number; _length: number }> };
      await P.react(gd, [{ type: "scatter", mode: "lines", x, y, line: { simplify: false } }], {
        width: w, height: h, margin: { l: 0, r: 0, t: 0, b: 0 }, showlegend: false,
        xaxis: { range: [0, 10] }, yaxis: { range: [0, 10] },
      });
      const xa = gd._fullLayout.xaxis;
      const ya = gd._fullLayout.yaxis;
      if (xa === undefined || ya === undefined) throw new Error("no axes");
      const paths = [...gd.querySelectorAll(".scatterlayer path.js-line")];
      return {
        d: paths.length === 1 ? paths[0]?.getAttribute("d") ?? null : null,
        pts: x.map((v, i) => [xa.c2p(v), ya.c2p(y[i] ?? NaN)] as [number, number]),
        xLen: xa._length, yLen: ya._length,
      };
    }, [xs, ys, W, H] as const);
  }

  test("a line that stays near the plot is drawn through its points", async () => {
    const { d, pts, xLen, yLen } = await draw([0, 4, 8, 10], [1, 5, 9, 3]);
    expect(d).toBe(`M${(clipRun(pts, xLen, yLen) ?? []).join("L")}`);
    expect(clipRun(pts, xLen, yLen)).toBe(pts);
  });

  test("property: for random lines reaching far off the plot, clipRun gives Plotly's path string", async () => {
    // Coordinates on the 0…10 axes: mostly near, some 30 or 300 plot sizes away (either side),
    // in x as after a zoom and in y as near a singularity of the sliding; x need not increase.
    const c = fc.oneof(
      fc.integer({ min: -200, max: 300 }).map((v) => v / 10),
      fc.integer({ min: -300, max: 300 }).map((v) => v * 10),
      fc.integer({ min: -300, max: 300 }).map((v) => v * 100),
    );
    let far = 0;
    await fc.assert(fc.asyncProperty(fc.array(fc.tuple(c, c), { minLength: 2, maxLength: 10 }), async (line) => {
      const { d, pts, xLen, yLen } = await draw(line.map((p) => p[0]), line.map((p) => p[1]));
      const run = clipRun(pts, xLen, yLen);
      if (run !== pts) far++;
      expect(run, "clipRun found the crossings Plotly found").not.toBeNull();
      expect(d, `(x, y) = ${line.join("; ")}`).toBe(`M${(run ?? []).join("L")}`);
    }), { numRuns: 200, seed: 11 });
    expect(far, "lines that reach beyond the cut").toBeGreaterThan(50);
  });
});
