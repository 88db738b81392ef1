import { THETA, Z1 } from "./axes.ts";
import { figureLayout, fitAxes } from "./layout.ts";
import { DEFAULT_RANGES } from "./ranges.ts";
import { designSlide, fixedWheel, slidingCurves, type SlideKey } from "./sliding.ts";
import { curveTrace, gapTrace, markerTrace } from "./traces.ts";
import type { FigureSpec } from "./types.ts";
import { slideAxis } from "./slideAxis.ts";

const title = "Fig. 9 · Specific sliding ϑ at the ends of contact against z₁ (z₂ fixed)";
const caption = "[P] Figure 9: Dependency of specific slides on the sprocket cogs ([P] eq. 9–13)";
const KEYS: readonly SlideKey[] = ["A1", "A2", "B1", "B2", "sumAbs"];

/** [P] Fig. 9: ϑA1, ϑA2, ϑB1, ϑB2 and Σ|ϑ| against z1 at the design's z2, x1, x2. */
export const fig09: FigureSpec = {
  id: "9", title, caption,
  build(p, result, ranges = DEFAULT_RANGES) {
    const range = ranges["9"];
    const curves = slidingCurves(p, "9", range, KEYS);
    const marks = KEYS.map((k) => ({ x: p.z1, y: designSlide(result, k) }));
    return fitAxes([...curves.map((c) => curveTrace(c, Z1)), markerTrace(marks, Z1, THETA), gapTrace(curves, Z1)], figureLayout({
      title, caption: `${caption}; ${fixedWheel(p)}`, x: Z1, y: THETA,
      uirevision: `9:${range.from}~${range.to}`, yaxis: slideAxis(curves, marks.map((m) => m.y)),
    }));
  },
};
