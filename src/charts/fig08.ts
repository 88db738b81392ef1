import { degToRad } from "../gear/angles.ts";
import { zMinCutter, zMinPractical, zMinRack } from "../gear/undercut.ts";
import type { Params } from "../model/params.ts";
import { ALPHA, Z1, Z_MIN } from "./axes.ts";
import { sweepGrid } from "./grid.ts";
import { figureLayout, fitAxes } from "./layout.ts";
import { DEFAULT_RANGES, rangeSpec } from "./ranges.ts";
import { seriesColor } from "./style.ts";
import { curveTrace, levelTrace, markerTrace, yAt, type Curve } from "./traces.ts";
import type { FigureSpec } from "./types.ts";

const title = "Fig. 8 · Minimum number of teeth z_min against the pressure angle α";
const caption = "[P] Figure 8: Dependency of min. number of cogs on meshing angle";

type Limit = (alphaDeg: number) => number;

function limits(p: Params): readonly { name: string; f: Limit }[] {
  return [
    { name: "rack tool, z_min = 2hₐ*/sin²α", f: (a) => zMinRack(p.haStar, degToRad(a)) },
    { name: "practical z′min = (5/6)·z_min", f: (a) => zMinPractical(p.haStar, degToRad(a)) },
    { name: `pinion cutter z₀ = ${p.z0} ([P] eq. 6)`, f: (a) => zMinCutter(p.z0, p.haStar, degToRad(a)) },
  ];
}

/** [P] Fig. 8: the three undercut limits against α (closed forms: no gaps). */
export const fig08: FigureSpec = {
  id: "8", title, caption,
  build(p, _result, ranges = DEFAULT_RANGES) {
    const range = ranges["8"];
    const xs = sweepGrid(rangeSpec("8"), range, p.alpha);
    const curves: Curve[] = limits(p).map((l, i) => ({
      name: l.name, role: "series", y: Z_MIN, line: { color: seriesColor(i), ...(i === 1 ? { dash: "dash" } : {}) },
      samples: xs.map((x) => ({ x, y: l.f(x), reason: null })),
    }));
    const marks = curves.map((c) => ({ x: p.alpha, y: yAt(c.samples, p.alpha) }));
    const x0 = xs[0] ?? range.from;
    const x1 = xs[xs.length - 1] ?? range.to;
    return fitAxes([
      ...curves.map((c) => curveTrace(c, ALPHA)),
      // The value is in the caption, not the name (a changing name redraws the whole chart).
      // Plotted on the z_min axis; its hover reads z₁, which it is.
      levelTrace("design z₁", "limit", ALPHA, Z1, x0, x1, p.z1),
      markerTrace(marks, ALPHA, Z_MIN),
    ], figureLayout({ title, caption: `${caption}; design z₁ = ${p.z1}`, x: ALPHA, y: Z_MIN, uirevision: `8:${range.from}~${range.to}` }));
  },
};
