import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { computeDesign } from "../../src/index.ts";
import { DEFAULT_RANGES, RANGES, validateRange } from "../../src/charts/ranges.ts";
import { FIGURES } from "../../src/charts/registry.ts";
import { preset } from "./support.ts";

describe("validateRange()", () => {
  test("validateRange() accepts every default range", () => {
    for (const r of RANGES) expect(validateRange(r.figure, r.from, r.to)).toEqual({ from: null, to: null });
    expect(Object.keys(DEFAULT_RANGES)).toHaveLength(10);
  });

  test("validateRange() names the limit of a bound outside the RangeSpec", () => {
    expect(validateRange("3", 4, 40).from).toBe("from must be an integer from 5 to 200; got 4");
    expect(validateRange("4", 0.5, 60).to).toBe("to must be a number from 0.1 mm to 50 mm; got 60");
    expect(validateRange("8", 10, 36).to).toMatch(/from 10° to 35°/);
  });

  test("validateRange() rejects from ≥ to at the 'to' field, and non-integers for tooth numbers", () => {
    expect(validateRange("6", 3000, 3000)).toEqual({ from: null, to: "to must be greater than from (3000)" });
    expect(validateRange("11", 10.5, 40).from).toMatch(/integer/);
    expect(validateRange("5", Number.NaN, 40).from).toMatch(/must be a number/);
  });
});

describe("validateRange() over any typed numbers (property)", () => {
  // What a number field can hand over: any double, NaN (not a number typed) and ±Infinity.
  const bound = fc.oneof(fc.double(), fc.integer({ min: -300, max: 30000 }), fc.double({ min: -10, max: 250, noNaN: true }));
  const figure = fc.constantFrom(...RANGES.map((r) => r.figure));

  test("accepts exactly the ranges inside the limits with from < to, and names the field of every issue", () => {
    fc.assert(fc.property(figure, bound, bound, (id, from, to) => {
      const spec = RANGES.find((r) => r.figure === id);
      if (spec === undefined) throw new Error(id);
      const ok = (v: number) => Number.isFinite(v) && v >= spec.min && v <= spec.max && (!spec.integer || Number.isInteger(v));
      const issues = validateRange(id, from, to);
      expect(issues.from === null && issues.to === null).toBe(ok(from) && ok(to) && from < to);
      if (issues.from !== null) expect(issues.from).toMatch(/^from must be /);
      if (issues.to !== null) expect(issues.to).toMatch(/^to must be /);
      if (!ok(from)) expect(issues.from).not.toBeNull();
      if (!ok(to)) expect(issues.to).not.toBeNull();
    }), { numRuns: 2000, seed: 9 });
  });

  test("every accepted range gives its figure a sweep inside it with no NaN or Infinity", () => {
    const p = preset("paperV");
    const r = computeDesign(p);
    // Bounds drawn inside each figure's limits (integers where the input is a tooth number).
    const ranged = figure.chain((id) => {
      const spec = RANGES.find((r) => r.figure === id) ?? RANGES[0];
      if (spec === undefined) throw new Error(id);
      const v = spec.integer ? fc.integer({ min: spec.min, max: spec.max }) : fc.double({ min: spec.min, max: spec.max, noNaN: true });
      return fc.tuple(fc.constant(id), v, v);
    });
    let accepted = 0;
    fc.assert(fc.property(ranged, ([id, a, b]) => {
      const [from, to] = [Math.min(a, b), Math.max(a, b)];
      const issues = validateRange(id, from, to);
      if (from === to) { expect(issues.to).not.toBeNull(); return; }
      expect(issues).toEqual({ from: null, to: null });
      accepted++;
      const fig = FIGURES.find((f) => f.id === id)?.build(p, r, { ...DEFAULT_RANGES, [id]: { from, to } });
      const curves = (fig?.data ?? []).filter((t) => ["N", "V", "series"].includes(t.meta.role));
      expect(curves.length).toBeGreaterThan(0);
      for (const t of curves) {
        for (const x of t.x) { expect(x).toBeGreaterThanOrEqual(from); expect(x).toBeLessThanOrEqual(to); }
        for (const y of t.y) expect(y === null || Number.isFinite(y)).toBe(true);
      }
    }), { numRuns: 300, seed: 10 });
    expect(accepted).toBeGreaterThan(250);
  });
});
