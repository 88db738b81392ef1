import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { clipRun, MAX_SCREENS_AWAY, type Pt } from "../../../src/ui/charts/lineClip.ts";

// A 300 × 200 px plot: Plotly cuts lines at a box 20 plot sizes around it.
const [W, H] = [300, 200];
const box = { x0: -W * MAX_SCREENS_AWAY, x1: W * (1 + MAX_SCREENS_AWAY), y0: -H * MAX_SCREENS_AWAY, y1: H * (1 + MAX_SCREENS_AWAY) };
const inBox = ([x, y]: Pt, eps = 1e-6) => x >= box.x0 - eps && x <= box.x1 + eps && y >= box.y0 - eps && y <= box.y1 + eps;
/** Pixel points as c2p gives them (0.01 px), a few of them up to 200 plot heights away. */
const coord = (span: number) => fc.integer({ min: -span * 100, max: span * 100 }).map((v) => v / 100);
const point: fc.Arbitrary<Pt> = fc.oneof(
  fc.tuple(coord(W), coord(H)),
  fc.tuple(coord(W), coord(H * 200)),
  fc.tuple(coord(W * 200), coord(H * 200)),
);

describe("clipRun (Plotly's cut of a line far off the plot)", () => {
  test("a run inside the box is returned as it is", () => {
    const run: Pt[] = [[0, 0], [150, 4000], [300, -3900]];
    expect(clipRun(run, W, H)).toBe(run);
  });

  test("a line out to 100 plot heights below and back is cut where it crosses the box edge", () => {
    // From (0, 100) down to (10, 20100) and back to (20, 100): the box's bottom edge is y = 4200.
    const out = clipRun([[0, 100], [10, 20100], [20, 100]], W, H);
    expect(out).not.toBeNull();
    const [a, b, c, d] = out ?? [];
    expect(a).toEqual([0, 100]);
    expect(b?.[1]).toBe(box.y1);
    expect(b?.[0]).toBeCloseTo((4100 / 20000) * 10, 9);
    expect(c?.[1]).toBe(box.y1);
    expect(c?.[0]).toBeCloseTo(20 - (4100 / 20000) * 10, 9);
    expect(d).toEqual([20, 100]);
    expect(out).toHaveLength(4);
  });

  test("property: every point drawn lies in the box, and the run's points inside it are kept, in order", () => {
    fc.assert(fc.property(fc.array(point, { minLength: 1, maxLength: 30 }), (run) => {
      const out = clipRun(run, W, H);
      if (out === null) return; // Plotly's steps found no crossing: the patch declines
      for (const p of out) expect(inBox(p), `${p}`).toBe(true);
      let k = 0;
      for (const p of run.filter((q) => inBox(q, 0))) {
        while (k < out.length && (out[k]?.[0] !== p[0] || out[k]?.[1] !== p[1])) k++;
        expect(k < out.length, `inside point ${p} kept`).toBe(true);
        k++;
      }
    }), { numRuns: 300, seed: 7 });
  });
});
