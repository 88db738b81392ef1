import { describe, expect, test } from "vitest";
import { computeDesign } from "../../src/index.ts";
import { FIGURES } from "../../src/charts/registry.ts";
import { preset, round } from "./support.ts";

describe.each(["paperN", "paperV"])("FIGURES[].build() for preset %s", (id) => {
  const p = preset(id);
  const result = computeDesign(p);
  test.each(FIGURES.map((f) => [f.id, f] as const))("figure %s matches its rounded snapshot", (_, f) => {
    expect(round(f.build(p, result))).toMatchSnapshot();
  });
});

describe("FIGURES", () => {
  test("FIGURES lists Figures 3 to 13 in order, each titled with its number", () => {
    expect(FIGURES.map((f) => f.id)).toEqual(["3", "4", "5", "6", "7", "8", "9", "10", "11", "12", "13"]);
    for (const f of FIGURES) expect(f.title).toMatch(new RegExp(`^Fig\\. ${f.id} `));
  });

  test("build() returns fresh arrays on every call (Plotly.react diffs by identity)", () => {
    const p = preset("paperV");
    const r = computeDesign(p);
    for (const f of FIGURES) {
      const a = f.build(p, r);
      const b = f.build(p, r);
      expect(a.data).not.toBe(b.data);
      a.data.forEach((t, i) => { expect(t.x).not.toBe(b.data[i]?.x); expect(t.y).not.toBe(b.data[i]?.y); });
    }
  });

  test("build() names every trace, titles both axes and sets uirevision and connectgaps false", () => {
    const p = preset("paperN");
    const r = computeDesign(p);
    for (const f of FIGURES) {
      const fig = f.build(p, r);
      expect(fig.layout.xaxis.title?.text).toBeTruthy();
      expect(fig.layout.yaxis.title?.text).toBeTruthy();
      expect(fig.layout.uirevision).toMatch(new RegExp(`^${f.id}`));
      for (const t of fig.data) { expect(t.name.length).toBeGreaterThan(0); expect(t.connectgaps).toBe(false); }
    }
  });

  test("Fig. 10 marks paper N's equal root slides at z₁ = 13 (a touch right after a gap) and says so", () => {
    const p = preset("paperN");
    const fig = FIGURES[7]?.build(p, computeDesign(p));
    const cross = fig?.data.find((t) => t.meta.role === "crossing");
    expect(cross?.x).toEqual([13]);
    expect(fig?.layout.annotations[0]?.text).toBe("ϑA1 = ϑB2 at z₁ ≈ 13");
  });

  test("Fig. 8's design line reads z₁ in its hover, not z_min", () => {
    const p = preset("paperV");
    const line = FIGURES[5]?.build(p, computeDesign(p)).data.find((t) => t.name === "design z₁");
    expect(line?.hovertemplate).toMatch(/^α = .*<br>z₁ = /);
  });
});
