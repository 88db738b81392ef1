import { geometryOf, pumpGeometryOf } from "../model/compute.ts";
import type { Params } from "../model/params.ts";
import type { DesignCore, PumpResult } from "../model/types.ts";
import { flowAtAngle } from "../pump/flow.ts";
import { PHI1, Q_FLOW } from "./axes.ts";
import { geometryFailure } from "./failure.ts";
import { figureLayout, fitAxes } from "./layout.ts";
import { COLOR_V } from "./style.ts";
import { curveTrace, levelTrace } from "./traces.ts";
import type { Curve } from "./traces.ts";
import type { FigureSpec, Trace } from "./types.ts";

const title = "Fig. 13 · Instantaneous flow Q over one revolution of gear 1";
const caption = "Beyond [P]: the kinematic ripple behind δ ([P] eq. 16–17, general form)";
export const ASSUMPTION = "Kinematic ripple only (no leakage, no compressibility); symmetric relief grooves: "
  + "the sealing point sweeps ±pb/2 about the pitch point once per base pitch";
const FULL_TURN_DEG = 360;
/** Samples per revolution aimed at; each pitch gets a multiple of 4, ≥ MIN_PER_PITCH. */
const SAMPLES_PER_TURN = 240;
const MIN_PER_PITCH = 8;

/** φ1 grid, °: every pitch-point contact (Qmax) and every s = ±pb/2 (Qmin) is a vertex. */
export function angleGrid(z1: number): number[] {
  // A multiple of 4: the pitch point (Qmax) and both pitch ends (Qmin) fall on even indices.
  const quarter = Math.max(MIN_PER_PITCH / 4, Math.ceil(SAMPLES_PER_TURN / z1 / 4));
  const perPitch = 4 * quarter;
  const total = z1 * perPitch;
  const xs: number[] = [];
  for (let i = 0; i <= total; i++) xs.push((FULL_TURN_DEG * i) / total);
  return xs;
}

function flowCurve(p: Params, result: DesignCore): { curve: Curve; why: string | null } {
  const g = pumpGeometryOf(p, geometryOf(p));
  const why = geometryFailure(result) ?? (g === null || result.pump.flow === null ? "no delivery" : null);
  const xs = why === null ? angleGrid(p.z1) : [];
  const samples = xs.map((x) => ({
    x, y: g === null ? null : flowAtAngle(g, p.n, (x * Math.PI) / (FULL_TURN_DEG / 2)), reason: null,
  }));
  return { curve: { name: "Q(φ₁), instantaneous", role: "V", y: Q_FLOW, line: { color: COLOR_V }, samples }, why };
}

function levels(pump: PumpResult | null): Trace[] {
  if (pump === null) return [];
  const { flow, Qmax, Qmin } = pump;
  const out: Trace[] = [];
  const add = (name: string, v: number | null) => {
    // No value in the name: names are layout for Plotly, and a changing name would force
    // a full redraw on every edit. The value is in the hover and in the results table.
    if (v !== null) out.push(levelTrace(name, "limit", PHI1, Q_FLOW, 0, FULL_TURN_DEG, v));
  };
  add("Qmean", flow);
  add("Qmax", Qmax);
  add("Qmin", Qmin);
  return out;
}

/** Figure 13: Q(φ1) over one turn of gear 1 with Qmean, Qmax, Qmin (they equal result.pump). */
export const fig13: FigureSpec = {
  id: "13", title, caption,
  build(p, result) {
    const { curve, why } = flowCurve(p, result);
    // The subtitle holds no number (as above): δ and f stand in the results beside it.
    const facts = why === null ? "δ = (Qmax − Qmin)/Qmean, ripple frequency f = z₁n/60" : `not drawn: ${why}`;
    return fitAxes([curveTrace(curve, PHI1), ...levels(why === null ? result.pump : null)], figureLayout({
      title, caption: `${caption}. ${ASSUMPTION}. ${facts}`, x: PHI1, y: Q_FLOW, uirevision: "13",
      xaxis: { range: [0, FULL_TURN_DEG], autorange: false },
    }));
  },
};
