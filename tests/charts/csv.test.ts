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
});
