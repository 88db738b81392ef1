import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { computeDesign } from "../../../src/model/compute.ts";
import { DEFAULTS } from "../../../src/model/params.ts";
import { fig03 } from "../../../src/charts/fig03.ts";
import { DEFAULT_RANGES } from "../../../src/charts/ranges.ts";
import type { Figure } from "../../../src/charts/types.ts";
import { isZoom, stabilize, stableAxes, type AxesState } from "../../../src/ui/charts/stableAxes.ts";

type R = readonly [number, number];
const range = fc.tuple(fc.double({ min: -1e3, max: 1e3, noNaN: true }), fc.double({ min: 1e-3, max: 1e3, noNaN: true }))
  .map(([a, w]): R => [a, a + w]);

describe("ui/charts/stableAxes", () => {
  test("settled (or first draw): the fitted range itself, so a design always ends on the same axes", () => {
    expect(stabilize(null, [0, 50], false)).toEqual([0, 50]);
    expect(stabilize([0, 200], [0, 50], true)).toEqual([0, 50]);
  });

  test("during a burst a range never shrinks and grows only on the side the data passed, doubling", () => {
    const prev: R = [0, 50];
    expect(stabilize(prev, [0, 20], false)).toBe(prev);
    expect(stabilize(prev, [0, 60], false)).toEqual([0, 120]);
    expect(stabilize([10, 50], [-5, 40], false)).toEqual([-60, 50]);
    // A quantity that is never negative keeps a zero floor instead of a negative pad.
    expect(stabilize([10, 50], [5, 40], false)).toEqual([0, 50]);
  });

  test("property: during a burst the range shown covers both the old range and the data", () => {
    fc.assert(fc.property(range, range, (prev, next) => {
      const [a, b] = stabilize(prev, next, false);
      return a <= Math.min(prev[0], next[0]) && b >= Math.max(prev[1], next[1]);
    }));
  });

  test("dragging m from 2 to 4 mm in 0.1 mm steps rescales Fig. 3's y axis (Q ∝ m²) at most twice; settling refits it", () => {
    let shown: AxesState | null = null;
    const ranges: string[] = [];
    for (let m = 2; m <= 4.0001; m += 0.1) {
      const p = { ...DEFAULTS, m };
      const out = stableAxes(fig03.build(p, computeDesign(p), DEFAULT_RANGES), shown, shown === null);
      const data = out.figure.data.flatMap((t) => (t.yaxis === undefined ? t.y : [])).filter((v): v is number => v !== null);
      const [lo, hi] = out.figure.layout.yaxis.range ?? [NaN, NaN];
      expect(Math.max(...data)).toBeLessThanOrEqual(hi);
      expect(Math.min(...data)).toBeGreaterThanOrEqual(lo);
      shown = out.axes;
      ranges.push(JSON.stringify(out.axes.y));
    }
    expect(new Set(ranges).size).toBeLessThanOrEqual(3);
    const p = { ...DEFAULTS, m: 4 };
    const fitted = fig03.build(p, computeDesign(p), DEFAULT_RANGES);
    expect(stableAxes(fitted, shown, true).figure.layout.yaxis.range).toEqual(fitted.layout.yaxis.range);
  });

  test("a zoomed chart keeps its range; a new uirevision (a new sweep range) starts afresh", () => {
    const p = { ...DEFAULTS };
    const fig = fig03.build(p, computeDesign(p), DEFAULT_RANGES);
    const zoomed: AxesState = { uirevision: fig.layout.uirevision, y: [1, 2], zoomed: true };
    expect(stableAxes(fig, zoomed, false).axes.y).toEqual([1, 2]);
    const other: AxesState = { ...zoomed, uirevision: `${fig.layout.uirevision}-other` };
    expect(stableAxes(fig, other, false).axes.y).toEqual(fig.layout.yaxis.range);
  });
});

describe("isZoom", () => {
  const own = { data: [], layout: { xaxis: { range: [5.32, 40.68] }, yaxis: { range: [0, 400] } } } as unknown as Figure;
  test("the figure's own ranges (a reset) are no zoom; any other range on either axis is", () => {
    expect(isZoom({ x: [5.32, 40.68], y: [0, 400] }, own)).toBe(false);
    expect(isZoom({ x: [5.32, 40.68 + 1e-12], y: [0, 400] }, own)).toBe(false); // rounding
    expect(isZoom({ x: [10, 20], y: [0, 400] }, own)).toBe(true);
    expect(isZoom({ x: [5.32, 40.68], y: [10, 100] }, own)).toBe(true);
    expect(isZoom({ x: null, y: [0, 400] }, own)).toBe(true);
  });
});
