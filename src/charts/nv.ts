import { fmt } from "../model/format.ts";
import type { Params } from "../model/params.ts";
import type { DesignCore } from "../model/types.ts";
import type { Quantity } from "./axes.ts";
import { geometryFailure } from "./failure.ts";
import { sweepGrid } from "./grid.ts";
import { figureLayout, fitAxes } from "./layout.ts";
import { DEFAULT_RANGES, rangeSpec, type FigureId, type FigureRanges } from "./ranges.ts";
import { COLOR_N, COLOR_V } from "./style.ts";
import { samplesOf, sweepCores, type SampleRule, type SweepKind } from "./sweep.ts";
import { curveTrace, gapTrace, markerTrace, type Curve } from "./traces.ts";
import type { Figure, Num, Trace } from "./types.ts";

/** A figure of one quantity against one swept input, standard N beside adjusted V ([P] Figs. 3–7). */
export interface NvConfig {
  readonly figure: FigureId;
  readonly title: string;
  readonly caption: string;
  readonly kind: SweepKind;
  readonly x: Quantity;
  readonly y: Quantity;
  readonly value: (core: DesignCore) => Num;
  readonly nullReason: (core: DesignCore) => string;
  /** Segments of a continuous sweep (default CONTINUOUS_SEGMENTS). */
  readonly segments?: number;
  readonly allowLowContact?: boolean;
  readonly extra?: (x0: number, x1: number) => Trace[];
  readonly notes?: readonly string[];
}

/**
 * Names of the two gearings. V's shifts are not in its name (a legend entry is layout
 * for Plotly: a name that changed with x₁ would redraw the whole chart on every edit);
 * the caption quotes them (vShifts).
 */
export const GEARING_NAMES = { N: "N: standard, x₁ = x₂ = 0", V: "V: design shifts x₁, x₂" } as const;

/** The design's shifts, as the caption of an N/V figure quotes them. */
export const vShifts = (p: Params): string => `V: x₁ = ${fmt(p.x1)}, x₂ = ${fmt(p.x2)}`;

/** The swept value of the current design. */
export function designX(p: Params, kind: SweepKind): number {
  return kind === "z1KeepDiff" ? p.z1 : p[kind];
}

export function ruleOf(c: NvConfig): SampleRule {
  return { value: c.value, nullReason: c.nullReason, failure: (core) => geometryFailure(core, c.allowLowContact) };
}

/** Build an N/V figure: two curves, the design marker on V, the gaps, and extras. */
export function buildNv(c: NvConfig, p: Params, result: DesignCore, ranges: FigureRanges = DEFAULT_RANGES): Figure {
  const range = ranges[c.figure];
  const x0 = designX(p, c.kind);
  const xs = sweepGrid(rangeSpec(c.figure), range, x0, c.segments);
  const rule = ruleOf(c);
  const names = GEARING_NAMES;
  const n: Curve = { name: names.N, role: "N", y: c.y, line: { color: COLOR_N, dash: "dash" },
    samples: samplesOf(sweepCores({ ...p, x1: 0, x2: 0 }, c.kind, xs), rule) };
  const v: Curve = { name: names.V, role: "V", y: c.y, line: { color: COLOR_V },
    samples: samplesOf(sweepCores(p, c.kind, xs), rule) };
  const failed = rule.failure(result);
  const marked = failed === null ? rule.value(result) : null;
  const first = xs[0] ?? range.from;
  const last = xs[xs.length - 1] ?? range.to;
  return fitAxes([
    curveTrace(n, c.x), curveTrace(v, c.x), ...(c.extra?.(first, last) ?? []),
    markerTrace([{ x: x0, y: marked }], c.x, c.y), gapTrace([n, v], c.x),
  ], figureLayout({
    title: c.title, caption: `${c.caption}; ${vShifts(p)}`, x: c.x, y: c.y,
    uirevision: `${c.figure}:${range.from}~${range.to}`, ...(c.notes === undefined ? {} : { notes: c.notes }),
  }));
}
