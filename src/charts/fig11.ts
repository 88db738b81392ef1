import { degToRad } from "../gear/angles.ts";
import { zMinCutter } from "../gear/undercut.ts";
import { fmt } from "../model/format.ts";
import { Z0, Z_MIN, type Quantity } from "./axes.ts";
import type { Sample } from "./sweep.ts";
import { sweepGrid } from "./grid.ts";
import { figureLayout, fitAxes } from "./layout.ts";
import { DEFAULT_RANGES, rangeSpec } from "./ranges.ts";
import { seriesColor } from "./style.ts";
import { curveTrace, markerTrace, yAt, type Curve } from "./traces.ts";
import type { FigureSpec } from "./types.ts";

const title = "Fig. 11 · Minimum teeth z_min of a gear cut by a pinion-type cutter against its teeth z₀";
const caption = "[P] Figure 11: Dependency of the number of cogs of a wheel on the number of cogs of the (Fellows) cutter";
/** Pressure angles of [P] Fig. 11 and 12, °. */
export const PAPER_ALPHAS = [15, 20, 25, 30] as const;

/** The paper's angles plus the design's α when it is not one of them, ascending. */
export function alphasWithDesign(alpha: number): number[] {
  const list: number[] = [...PAPER_ALPHAS];
  if (!list.includes(alpha)) list.push(alpha);
  return list.sort((a, b) => a - b);
}

export const alphaName = (a: number, design: number): string => `α = ${fmt(a)}°${a === design ? " (design)" : ""}`;

/** One curve per pressure angle (the paper's and the design's), the design's drawn as V. */
export function alphaCurves(alpha: number, y: Quantity, samplesAt: (a: number) => Sample[]): Curve[] {
  return alphasWithDesign(alpha).map((a, i) => ({
    name: alphaName(a, alpha), role: a === alpha ? "V" : "series", y,
    line: { color: seriesColor(i), width: a === alpha ? 3 : 2 },
    samples: samplesAt(a),
  }));
}

/** [P] Fig. 11: [P] eq. 6 against z0 for α = 15…30° (and the design's α); a closed form, so no gaps and no gap trace. */
export const fig11: FigureSpec = {
  id: "11", title, caption,
  build(p, _result, ranges = DEFAULT_RANGES) {
    const range = ranges["11"];
    const xs = sweepGrid(rangeSpec("11"), range, p.z0);
    const curves = alphaCurves(p.alpha, Z_MIN,
      (a) => xs.map((x) => ({ x, y: zMinCutter(x, p.haStar, degToRad(a)), reason: null })));
    const own = curves.find((c) => c.role === "V");
    const marks = own === undefined ? [] : [{ x: p.z0, y: yAt(own.samples, p.z0) }];
    return fitAxes([...curves.map((c) => curveTrace(c, Z0)), markerTrace(marks, Z0, Z_MIN)], figureLayout({ title, caption, x: Z0, y: Z_MIN, uirevision: `11:${range.from}~${range.to}` }));
  },
};
