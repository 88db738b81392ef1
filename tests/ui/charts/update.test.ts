import { describe, expect, test } from "vitest";
import { computeDesign } from "../../../src/model/compute.ts";
import { DEFAULTS } from "../../../src/model/params.ts";
import { fig04 } from "../../../src/charts/fig04.ts";
import { DEFAULT_RANGES } from "../../../src/charts/ranges.ts";
import type { Figure } from "../../../src/charts/types.ts";
import { planUpdate, share } from "../../../src/ui/charts/update.ts";

const build = (m: number): Figure => { const p = { ...DEFAULTS, m }; return fig04.build(p, computeDesign(p), DEFAULT_RANGES); };

describe("ui/charts/update", () => {
  test("share() keeps prev's objects where next deep-equals them", () => {
    const prev = { a: [1, 2], b: { c: "x" }, d: [3] };
    const next = share(prev, { a: [1, 2], b: { c: "x" }, d: [4] });
    expect(next.a).toBe(prev.a);
    expect(next.b).toBe(prev.b);
    expect(next.d).toEqual([4]);
    expect(share(prev, structuredClone(prev))).toBe(prev);
  });

  test("planUpdate(): equal figures need nothing; a moved marker (same axes) is a data update", () => {
    expect(planUpdate(null, build(2.5)).kind).toBe("new");
    expect(planUpdate(build(2.5), build(2.5)).kind).toBe("none");
    // Fig. 4 sweeps m: an edit of m moves only the design marker along the curve.
    const prev = build(2.5);
    const u = planUpdate(prev, build(3));
    expect(u.kind).toBe("data");
    // The layout is prev's own object (Plotly sees it unchanged), and so is every unchanged array.
    expect(u.figure.layout).toBe(prev.layout);
    expect(u.figure.data.map((t) => t.hovertemplate)).toEqual(prev.data.map((t) => t.hovertemplate));
  });

  test("planUpdate(): a layout or style change, or new hover text alone, is a full update", () => {
    const a = build(2.5);
    expect(planUpdate(a, { ...a, layout: { ...a.layout, uirevision: "other" } }).kind).toBe("full");
    expect(planUpdate(a, { ...a, data: a.data.map((t, i) => (i === 0 ? { ...t, name: `${t.name}!` } : t)) }).kind).toBe("full");
    // Hover text (e.g. a gap's reason) that changes while x and y stay.
    const texted = (s: string): Figure => ({ ...a, data: a.data.map((t, i) => (i === 0 ? { ...t, text: t.x.map(() => s) } : t)) });
    expect(planUpdate(texted("a"), texted("b")).kind).toBe("full");
  });

  test("planUpdate(): a trace that empties or fills is a full update (Plotly then drops or adds its legend entry)", () => {
    const a = build(2.5);
    const i = a.data.findIndex((t) => t.meta.role === "marker");
    const emptied: Figure = { ...a, data: a.data.map((t, k) => (k === i ? { ...t, x: [], y: [] } : t)) };
    expect(planUpdate(a, emptied).kind).toBe("full");
    expect(planUpdate(emptied, a).kind).toBe("full");
    // Other x and y alone stay a data update.
    const moved: Figure = { ...a, data: a.data.map((t, k) => (k === i ? { ...t, x: [3], y: [1] } : t)) };
    expect(planUpdate(a, moved).kind).toBe("data");
  });
});
