import { hoverTemplate, type Quantity } from "./axes.ts";
import type { Sample } from "./sweep.ts";
import { COLOR_GAP, COLOR_LIMIT, COLOR_MARKER, GAP_MARK_Y } from "./style.ts";
import type { Num, Trace, TraceLine, TraceRole } from "./types.ts";

/** A named curve of a figure, as samples (y null = gap). */
export interface Curve {
  readonly name: string;
  readonly role: TraceRole;
  readonly samples: readonly Sample[];
  readonly line: TraceLine;
  /** The y quantity of this curve (a figure may plot several, e.g. ϑA1 … Σ|ϑ|). */
  readonly y: Quantity;
}

const meta = (role: TraceRole, x: Quantity, y: Quantity) => ({ role, unitX: x.unit, unitY: y.unit });

/** A line trace; gaps stay gaps (connectgaps false), never zero or NaN. */
export function curveTrace(c: Curve, x: Quantity): Trace {
  return {
    type: "scatter", mode: "lines", name: c.name,
    x: c.samples.map((s) => s.x), y: c.samples.map((s) => s.y),
    connectgaps: false, line: { width: 2, ...c.line },
    hovertemplate: hoverTemplate(x, c.y, c.name), meta: meta(c.role, x, c.y),
  };
}

/** The current design, drawn on its curve(s); y null points are not drawn (the gap trace explains). */
export function markerTrace(points: readonly { x: number; y: Num }[], x: Quantity, y: Quantity): Trace {
  return {
    type: "scatter", mode: "markers", name: "Current design",
    x: points.map((p) => p.x), y: points.map((p) => p.y), connectgaps: false,
    marker: { color: COLOR_MARKER, size: 11, symbol: "circle", line: { color: "#ffffff", width: 1.5 } },
    hovertemplate: hoverTemplate(x, y, "Current design"), meta: meta("marker", x, y), cliponaxis: false,
  };
}

/**
 * Hover-only markers at the gaps of all curves, on a hidden 0…1 axis near the
 * bottom of the plot (no invented y value), text = curve name and reason. Without
 * gaps it holds one undrawn point (y null): Plotly drops an empty trace from the
 * legend, and an entry that came and went with the gaps would move the plot area by
 * a legend row while the user edits.
 */
export function gapTrace(curves: readonly Curve[], x: Quantity): Trace {
  const byX = new Map<number, string[]>();
  for (const c of curves) {
    for (const s of c.samples) {
      if (s.y !== null) continue;
      const lines = byX.get(s.x) ?? [];
      lines.push(`${c.name}: ${s.reason ?? "not computable"}`);
      byX.set(s.x, lines);
    }
  }
  const xs = [...byX.keys()].sort((a, b) => a - b);
  const none = xs.length === 0;
  const anyX = curves[0]?.samples[0]?.x ?? 0;
  return {
    type: "scatter", mode: "markers", name: "Not buildable (hover)", x: none ? [anyX] : xs,
    y: none ? [null] : xs.map(() => GAP_MARK_Y), yaxis: "y2",
    text: none ? [""] : xs.map((v) => (byX.get(v) ?? []).join("<br>")), connectgaps: false,
    marker: { color: COLOR_GAP, size: 7, symbol: "x-thin", line: { color: COLOR_GAP, width: 1.5 } },
    hovertemplate: `${x.symbol} = %{x}<br>%{text}<extra>gap</extra>`,
    meta: { role: "gap", unitX: x.unit, unitY: "" },
  };
}

/** A horizontal reference line from x0 to x1 (e.g. εα = 1, Qmean). */
export function levelTrace(name: string, role: TraceRole, x: Quantity, y: Quantity, x0: number, x1: number, level: number): Trace {
  return {
    type: "scatter", mode: "lines", name, x: [x0, x1], y: [level, level], connectgaps: false,
    line: { color: COLOR_LIMIT, dash: "dot", width: 1.5 },
    hovertemplate: hoverTemplate(x, y, name), meta: meta(role, x, y),
  };
}

/** The y of a curve at x (exact vertex), for markers; null when x is a gap or absent. */
export function yAt(samples: readonly Sample[], x: number): Num {
  return samples.find((s) => s.x === x)?.y ?? null;
}
