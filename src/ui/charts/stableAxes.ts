import type { Axis, Figure } from "../../charts/types.ts";

type Range = readonly [number, number];

/** The y range a chart shows, kept across edits while the data fits it. */
export interface AxesState {
  readonly uirevision: string;
  readonly y: Range | null;
  /** Set when the user zooms or pans: the ranges then stay as given, so Plotly keeps the zoom (uirevision). */
  zoomed: boolean;
}

/**
 * While the user edits, a range the data outgrows grows by this fraction of the span
 * the data and the old range cover together: 1 doubles it, so a drag over a quantity
 * that grows like m² rescales the axis about once per factor √2 of m, not every edit.
 */
const GROW = 1;

/**
 * The range to show. Settled (no edit for a moment, or the first draw): the build's
 * fitted range, so a design always ends on the same axes. During a burst of edits:
 * prev while next (the fitted range) lies inside it, never shrinking (that would
 * redraw every chart's axes on every edit back); a side the data passed grows by
 * GROW. A range that stays put lets an edit redraw only the traces (update.ts).
 */
export function stabilize(prev: Range | null, next: Range, settled: boolean): Range {
  if (prev === null || settled) return next;
  const [p0, p1] = prev;
  const [n0, n1] = next;
  if (n0 >= p0 && n1 <= p1) return prev;
  const span = Math.max(p1, n1) - Math.min(p0, n0);
  // A quantity that is never negative gets a zero floor instead of a negative pad.
  const lo = n0 < p0 ? (n0 >= 0 ? Math.max(0, n0 - GROW * span) : n0 - GROW * span) : p0;
  const hi = n1 > p1 ? n1 + GROW * span : p1;
  return [lo, hi];
}

/** The figure with its y range stabilized against what the chart showed before (prev). */
export function stableAxes(fig: Figure, prev: AxesState | null, settled: boolean): { figure: Figure; axes: AxesState } {
  const { uirevision, yaxis } = fig.layout;
  const same = prev !== null && prev.uirevision === uirevision;
  const next = yaxis.range ?? null;
  const zoomed = same && prev.zoomed;
  const y = next === null ? null : zoomed ? prev.y ?? next : stabilize(same ? prev.y : null, next, settled);
  const axes: AxesState = { uirevision, y, zoomed };
  if (y === null || y === next) return { figure: fig, axes };
  const stable: Axis = { ...yaxis, range: y, autorange: false };
  return { figure: { data: fig.data, layout: { ...fig.layout, yaxis: stable } }, axes };
}

/** The ranges a chart's axes show, as Plotly reports them after a zoom, pan or reset. */
export interface View {
  readonly x: Range | null;
  readonly y: Range | null;
}

const sameRange = (a: Range | null, b: Range | null | undefined): boolean => {
  if (a === null || b === null || b === undefined) return a === null && (b === null || b === undefined);
  const tol = 1e-9 * Math.max(Math.abs(b[1] - b[0]), Number.MIN_VALUE);
  return Math.abs(a[0] - b[0]) <= tol && Math.abs(a[1] - b[1]) <= tol;
};

/**
 * Whether the user's view is a zoom: ranges other than the figure's own. Plotly's
 * reset (a double click, or the modebar's home) puts the figure's own ranges back,
 * and that is no zoom: the panel's ranges then refit again after edits.
 */
export function isZoom(view: View, own: Figure): boolean {
  return !(sameRange(view.x, own.layout.xaxis.range) && sameRange(view.y, own.layout.yaxis.range));
}
