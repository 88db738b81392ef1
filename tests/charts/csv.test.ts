import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { computeDesign } from "../../src/index.ts";
import { figureCsv } from "../../src/charts/csv.ts";
import { fig03 } from "../../src/charts/fig03.ts";
import { crossings } from "../../src/charts/fig10.ts";
import { fig09 } from "../../src/charts/fig09.ts";
import { preset } from "./support.ts";

describe("figureCsv()", () => {
  test("figureCsv() lists every plotted point with full precision under the axis titles", () => {
    const p = preset("paperV");
    const r = computeDesign(p);
    const fig = fig03.build(p, r);
    const [about, ...lines] = figureCsv(fig).trimEnd().split("\r\n");
    // The design's shifts are in the caption (first line), not in the curve's name.
    expect(about).toBe("# Fig. 3 · Flow Q against the number of teeth z₁ (z₂ − z₁ kept) — [P] Figure 3: Inflow dependency on the number of cogs; V: x₁ = −0.08, x₂ = −0.08");
    expect(lines[0]).toBe("curve,Teeth of gear 1 z₁,Flow Q (l/min),note");
    expect(lines).toContain(`"V: design shifts x₁, x₂",13,${r.pump.flow},`);
    expect(lines).toContain(`Current design,13,${r.pump.flow},`);
    // Every point of every trace, but not the gap trace's undrawn point (Fig. 3 of paperV has no gap).
    const gapTrace = fig.data.find((t) => t.meta.role === "gap");
    expect(gapTrace?.y).toEqual([null]);
    expect(lines.length - 1).toBe(fig.data.reduce((n, t) => n + t.x.length, 0) - 1);
    expect(lines.some((l) => l.startsWith("Not buildable"))).toBe(false);
  });

  test("figureCsv() writes a gap as an empty y with its reason", () => {
    const p = preset("paperV");
    const csv = figureCsv(fig09.build(p, computeDesign(p)));
    expect(csv).toMatch(/"ϑB2, wheel root",13,,gap/);
    expect(csv).toMatch(/Not buildable \(hover\),13,,"?.*interference/);
    expect(csv).not.toContain("<br>"); // several reasons read "a; b", not Plotly's hover markup
  });
});

describe("crossings()", () => {
  test("crossings() interpolates where two curves cross and skips gaps", () => {
    const a = [{ x: 1, y: 0, reason: null }, { x: 2, y: 2, reason: null }, { x: 3, y: null, reason: "g" }];
    const b = [{ x: 1, y: 1, reason: null }, { x: 2, y: 1, reason: null }, { x: 3, y: 0, reason: null }];
    expect(crossings(a, b)).toEqual([{ x: 1.5, y: 1 }]);
  });

  test("crossings() finds a touch on the first and on a middle sample, once each", () => {
    const a = [{ x: 1, y: 1, reason: null }, { x: 2, y: 3, reason: null }, { x: 3, y: 2, reason: null }, { x: 4, y: 0, reason: null }];
    const b = [{ x: 1, y: 1, reason: null }, { x: 2, y: 2, reason: null }, { x: 3, y: 2, reason: null }, { x: 4, y: 1, reason: null }];
    expect(crossings(a, b)).toEqual([{ x: 1, y: 1 }, { x: 3, y: 2 }]);
  });

  test("crossings() finds a touch on the first sample after a gap (paper N: ϑA1 = ϑB2 at z₁ = 13)", () => {
    // Found in review: the values of [P] design N's Fig. 10 around z₁ = 13 (ϑA1 is a gap at 12).
    const a = [{ x: 12, y: null, reason: "g" }, { x: 13, y: -45, reason: null }, { x: 14, y: -16, reason: null }];
    const b = [{ x: 12, y: -34, reason: null }, { x: 13, y: -45, reason: null }, { x: 14, y: -65, reason: null }];
    expect(crossings(a, b)).toEqual([{ x: 13, y: -45 }]);
  });

  test("property: crossings() lie between neighbouring samples where a − b changes sign or is 0, one per change", () => {
    const y = fc.option(fc.integer({ min: -3, max: 3 }), { nil: null, freq: 4 });
    fc.assert(fc.property(fc.array(fc.tuple(y, y), { minLength: 1, maxLength: 12 }), (pairs) => {
      const a = pairs.map(([ya], i) => ({ x: i, y: ya, reason: null }));
      const b = pairs.map(([, yb], i) => ({ x: i, y: yb, reason: null }));
      const d = pairs.map(([ya, yb]) => (ya === null || yb === null ? null : ya - yb));
      // Expected count, by another route: touches, plus strict sign changes between defined neighbours.
      let n = 0;
      d.forEach((v, i) => {
        const u = d[i - 1];
        if (v === 0) n++;
        if (v !== null && u !== null && u !== undefined && u * v < 0) n++;
      });
      const found = crossings(a, b);
      expect(found).toHaveLength(n);
      for (const c of found) {
        const i = Math.ceil(c.x);
        expect(d[i] === 0 || (d[i - 1] ?? 0) * (d[i] ?? 0) < 0, `x = ${c.x}`).toBe(true);
      }
      for (let k = 1; k < found.length; k++) expect((found[k]?.x ?? 0) > (found[k - 1]?.x ?? 0)).toBe(true);
    }), { numRuns: 300, seed: 5 });
  });
});
