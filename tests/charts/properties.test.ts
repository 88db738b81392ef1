import { DEFAULT_RANGES, type FigureId } from "../../src/charts/ranges.ts";
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { computeDesign, type Params } from "../../src/index.ts";
import { FIGURES } from "../../src/charts/registry.ts";
import type { Figure, FigureKey, Trace } from "../../src/charts/types.ts";
import { preset, pumpParams, validParams } from "./support.ts";

const RUNS = { numRuns: 60 };
const NV: readonly FigureKey[] = ["3", "4", "5", "6", "7"];
const byId = (id: FigureKey) => {
  const f = FIGURES.find((x) => x.id === id);
  if (f === undefined) throw new Error(`no figure ${id}`);
  return f;
};
const build = (id: FigureKey, p: Params): Figure => byId(id).build(p, computeDesign(p));
const role = (fig: Figure, r: string): Trace[] => fig.data.filter((t) => t.meta.role === r);
const close = (a: number, b: number) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a), Math.abs(b));

function yAt(t: Trace, x: number): number | null | undefined {
  const i = t.x.indexOf(x);
  return i < 0 ? undefined : t.y[i];
}

describe("figure properties over valid designs", () => {
  test("build() never puts NaN or Infinity in a trace, for any design in the hard ranges", () => {
    fc.assert(fc.property(validParams, (p) => {
      const r = computeDesign(p);
      for (const f of FIGURES) {
        for (const t of f.build(p, r).data) {
          for (const v of [...t.x, ...t.y]) expect(v === null || Number.isFinite(v)).toBe(true);
        }
      }
    }), { numRuns: 40 });
  });

  test("the design marker of Figures 3–7 and 12 is a vertex of the V curve when inside the sweep, else the curve stays in the sweep", () => {
    fc.assert(fc.property(fc.oneof(pumpParams, validParams), (p) => {
      for (const id of [...NV, "12"] as const) {
        const fig = build(id, p);
        const [marker] = role(fig, "marker");
        const [v] = role(fig, "V");
        if (marker === undefined || v === undefined) throw new Error(`figure ${id} lacks marker or V`);
        const x = marker.x[0] ?? NaN;
        const y = marker.y[0] ?? null;
        const { from, to } = DEFAULT_RANGES[id as FigureId];
        if (x < from || x > to) {
          // Outside the sweep the marker stands alone: no unsampled segment out to it.
          expect(v.x.every((vx) => vx >= from && vx <= to), `figure ${id}: V curve leaves ${from}…${to}`).toBe(true);
          continue;
        }
        const onV = yAt(v, x);
        expect(onV, `figure ${id} at x = ${x}`).not.toBeUndefined();
        if (y === null || onV === null || onV === undefined) expect(onV ?? null).toBe(y);
        else expect(close(y, onV), `figure ${id}: ${y} vs ${onV}`).toBe(true);
      }
    }), RUNS);
  });

  test("every drawn marker point of every figure lies on one of its curves", () => {
    fc.assert(fc.property(pumpParams, (p) => {
      for (const f of FIGURES) {
        const fig = f.build(p, computeDesign(p));
        const curves = fig.data.filter((t) => ["N", "V", "series"].includes(t.meta.role));
        for (const m of role(fig, "marker")) {
          m.x.forEach((x, i) => {
            const y = m.y[i];
            if (y === null || y === undefined) return;
            expect(curves.some((c) => { const cy = yAt(c, x); return typeof cy === "number" && close(cy, y); }),
              `figure ${f.id} marker (${x}, ${y})`).toBe(true);
          });
        }
      }
    }), RUNS);
  });

  test("Figures 3–7, 9, 10 and 12 keep the same legend for every design: no trace is ever empty", () => {
    // Plotly drops an empty trace from the legend; an entry that came and went with the
    // data would move the plot area by a legend row while the user edits.
    const legend = (fig: Figure) => fig.data.filter((t) => Math.min(t.x.length, t.y.length) > 0).map((t) => t.name);
    const ids = [...NV, "9", "10", "12"] as const;
    const first = new Map<string, string[]>();
    fc.assert(fc.property(fc.oneof(pumpParams, validParams), (p) => {
      for (const id of ids) {
        const fig = build(id, p);
        expect(legend(fig), `figure ${id}`).toEqual(fig.data.map((t) => t.name));
        // Figure 12's legend names the design's α; the others name only fixed things.
        if (id === "12") continue;
        const seen = first.get(id) ?? legend(fig);
        first.set(id, seen);
        expect(legend(fig), `figure ${id}`).toEqual(seen);
      }
    }), RUNS);
  });

  test("Figure 7 draws εα below 1 but never εα ≤ 0 (no contact at all: a gap with its reason)", () => {
    fc.assert(fc.property(fc.oneof(pumpParams, validParams), (p) => {
      const fig = build("7", p);
      for (const t of [...role(fig, "N"), ...role(fig, "V"), ...role(fig, "marker")]) {
        for (const y of t.y) if (y !== null) expect(y, `figure 7, ${t.name}`).toBeGreaterThan(0);
      }
    }), { numRuns: 200, seed: 3 });
    // Found in review (εα = −0.218 by an independent computation): the tips never meet.
    const p = { ...preset("paperV"), z1: 6, z2: 32, x1: 1.1, x2: -0.73, alpha: 10.5, haStar: 0.55 };
    const r = computeDesign(p);
    expect(r.epsAlpha ?? NaN).toBeLessThan(0);
    const [marker] = role(build("7", p), "marker");
    expect(marker?.y).toEqual([null]);
    const gaps = role(build("7", p), "gap")[0];
    expect(gaps?.text?.join(" ")).toMatch(/no contact/);
  });

  test("Figures 9 and 10 keep the design marker and the crossings on the chart up to |ϑ| = 100 (the cut at 10 widens)", () => {
    fc.assert(fc.property(fc.oneof(pumpParams, validParams), (p) => {
      for (const id of ["9", "10"] as const) {
        const fig = build(id, p);
        const range = fig.layout.yaxis.range;
        if (range === undefined) continue; // autorange: everything is in view
        for (const t of [...role(fig, "marker"), ...role(fig, "crossing")]) {
          for (const y of t.y) {
            if (y === null || Math.abs(y) > 100) continue;
            expect(y, `figure ${id}, ${t.name}`).toBeGreaterThanOrEqual(Math.min(...range));
            expect(y, `figure ${id}, ${t.name}`).toBeLessThanOrEqual(Math.max(...range));
          }
        }
      }
    }), RUNS);
  });

  test("N and V coincide when x1 = x2 = 0 (Figures 3–7)", () => {
    fc.assert(fc.property(pumpParams, (q) => {
      const p = { ...q, x1: 0, x2: 0 };
      for (const id of NV) {
        const fig = build(id, p);
        const [n, v] = [role(fig, "N")[0], role(fig, "V")[0]];
        expect(n?.x).toEqual(v?.x);
        expect(n?.y).toEqual(v?.y);
      }
    }), RUNS);
  });

  test("Figures 5 and 6 are straight lines through the origin (Q/b and Q/n constant)", () => {
    fc.assert(fc.property(pumpParams, (p) => {
      for (const id of ["5", "6"] as const) {
        for (const t of [...role(build(id, p), "N"), ...role(build(id, p), "V")]) {
          const slopes = t.x.flatMap((x, i) => { const y = t.y[i]; return x > 0 && typeof y === "number" ? [y / x] : []; });
          for (const s of slopes) expect(close(s, slopes[0] ?? s)).toBe(true);
          t.x.forEach((x, i) => { if (x === 0 && t.y[i] !== null) expect(t.y[i]).toBe(0); });
        }
      }
    }), RUNS);
  });
});
