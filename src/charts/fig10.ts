import { fmt } from "../model/format.ts";
import { THETA, Z1 } from "./axes.ts";
import { figureLayout, fitAxes } from "./layout.ts";
import { DEFAULT_RANGES } from "./ranges.ts";
import { slideAxis } from "./slideAxis.ts";
import { designSlide, fixedWheel, slidingCurves } from "./sliding.ts";
import type { Sample } from "./sweep.ts";
import { curveTrace, gapTrace, markerTrace } from "./traces.ts";
import type { FigureSpec, Trace } from "./types.ts";

const title = "Fig. 10 · Root sliding of pinion ϑA1 and wheel ϑB2 against z₁ (z₂ fixed)";
const caption = "[P] Figure 10: Dependency of specific slides on the sprocket cogs";

/**
 * Where two curves meet: a sample where both are defined and equal (a touch, counted
 * once, at its own sample, also right after a gap), and a strict change of sign of
 * a − b between neighbouring defined samples (linear interpolation). In x order.
 */
export function crossings(a: readonly Sample[], b: readonly Sample[]): { x: number; y: number }[] {
  const out: { x: number; y: number }[] = [];
  const diff = (i: number): number | null => {
    const [ai, bi] = [a[i]?.y, b[i]?.y];
    return ai == null || bi == null ? null : ai - bi;
  };
  for (let i = 0; i < a.length; i++) {
    const d1 = diff(i);
    const x1 = a[i]?.x;
    const a1 = a[i]?.y;
    if (d1 === null || x1 === undefined || a1 == null) continue;
    const d0 = i > 0 ? diff(i - 1) : null;
    const x0 = a[i - 1]?.x;
    const a0 = a[i - 1]?.y;
    if (d0 !== null && x0 !== undefined && a0 != null && d0 * d1 < 0) {
      const t = d0 / (d0 - d1);
      out.push({ x: x0 + t * (x1 - x0), y: a0 + t * (a1 - a0) });
    }
    if (d1 === 0) out.push({ x: x1, y: a1 });
  }
  return out;
}

/** The crossings as markers; without one, an undrawn point keeps the legend entry (see gapTrace). */
function crossingTrace(points: readonly { x: number; y: number }[], anyX: number): Trace {
  const none = points.length === 0;
  return {
    type: "scatter", mode: "markers", name: "equal root slides (Fig. 1 curve s)",
    x: none ? [anyX] : points.map((p) => p.x), y: none ? [null] : points.map((p) => p.y), connectgaps: false,
    marker: { color: "#8a8a8a", size: 10, symbol: "diamond-open", line: { width: 2 } },
    hovertemplate: "crossing at z₁ ≈ %{x:.2f}<br>ϑ = %{y:.3f}<extra></extra>",
    meta: { role: "crossing", unitX: "", unitY: "" },
  };
}

/** [P] Fig. 10: the root slides ϑA1 (pinion) and ϑB2 (wheel); their crossing is marked. */
export const fig10: FigureSpec = {
  id: "10", title, caption,
  build(p, result, ranges = DEFAULT_RANGES) {
    const range = ranges["10"];
    const curves = slidingCurves(p, "10", range, ["A1", "B2"]);
    const cross = crossings(curves[0]?.samples ?? [], curves[1]?.samples ?? []);
    const note = cross.length === 0
      ? "no crossing of ϑA1 and ϑB2 in this range"
      : `ϑA1 = ϑB2 at z₁ ≈ ${cross.map((c) => fmt(c.x)).join(", ")}`;
    const marks = (["A1", "B2"] as const).map((k) => ({ x: p.z1, y: designSlide(result, k) }));
    return fitAxes([
      ...curves.map((c) => curveTrace(c, Z1)), crossingTrace(cross, p.z1), markerTrace(marks, Z1, THETA), gapTrace(curves, Z1),
    ], figureLayout({
      title, caption: `${caption}; ${fixedWheel(p)}`, x: Z1, y: THETA, notes: [note],
      uirevision: `10:${range.from}~${range.to}`, yaxis: slideAxis(curves, [...marks.map((m) => m.y), ...cross.map((c) => c.y)]),
    }));
  },
};
