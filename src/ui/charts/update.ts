import type * as PlotlyTypes from "plotly.js";
import type { Figure, Trace } from "../../charts/types.ts";
import type { PlotlyApi } from "./plotly.ts";

/**
 * `next` with every sub-tree that deep-equals the one at the same place in `prev`
 * replaced by prev's object. Plotly.react compares arrays by identity, so a shared
 * array is "unchanged" and an equal figure is `prev` itself.
 */
export function share<T>(prev: unknown, next: T): T {
  if (prev === next || typeof next !== "object" || next === null || typeof prev !== "object" || prev === null) {
    return (Object.is(prev, next) ? prev : next) as T;
  }
  if (Array.isArray(next)) {
    if (!Array.isArray(prev)) return next;
    let same = prev.length === next.length;
    const out = next.map((v: unknown, i) => {
      const s = share(prev[i], v);
      if (s !== prev[i]) same = false;
      return s;
    });
    return (same ? prev : out) as T;
  }
  if (Array.isArray(prev)) return next;
  const p = prev as Record<string, unknown>;
  const n = next as Record<string, unknown>;
  const out: Record<string, unknown> = {};
  let same = true;
  for (const k of Object.keys(n)) {
    const s = share(p[k], n[k]);
    out[k] = s;
    if (s !== p[k] || !(k in p)) same = false;
  }
  // Keys Plotly adds to its input (uid, private _keys) do not make a difference.
  for (const k of Object.keys(p)) if (!(k in n) && k !== "uid" && !k.startsWith("_")) same = false;
  return (same ? prev : out) as T;
}

/**
 * How a chart is brought from the figure it shows to the next one:
 * - none: equal figures, nothing to do;
 * - data: only trace x, y (and hover text) changed, the layout (so the axis ranges)
 *   did not: Plotly.react with a zero-length transition, which redraws the traces
 *   only (no axes, legend, titles, margins): ≈ 3–5 ms instead of ≈ 10–20 ms;
 * - full: anything else (axis range, names, titles, styles, trace count, a trace that
 *   empties or fills, so its legend entry goes or comes): a plain
 *   Plotly.react. (A layout-only react for a range change, then the data step, measured
 *   no faster than one full react.)
 */
export type UpdateKind = "new" | "none" | "data" | "full";

export interface Update {
  readonly kind: UpdateKind;
  /** The figure to hand to Plotly (shares prev's unchanged objects). */
  readonly figure: Figure;
}

const DATA_KEYS = new Set(["x", "y", "text"]);

/** No point at all (Plotly's trace length is the shorter of x and y). */
const isEmpty = (t: Trace): boolean => Math.min(t.x.length, t.y.length) === 0;

/** Plan the update from prev (null before the first draw) to next. */
export function planUpdate(prev: Figure | null, next: Figure): Update {
  if (prev === null) return { kind: "new", figure: next };
  const figure = share(prev, next);
  if (figure === prev) return { kind: "none", figure };
  if (figure.data.length !== prev.data.length) return { kind: "full", figure };
  if (figure.layout !== prev.layout) return { kind: "full", figure };
  let xy = false;
  let text = false;
  for (const [i, t] of figure.data.entries()) {
    const old = prev.data[i];
    if (old === undefined || t === old) continue;
    // Plotly hides an empty trace with its legend entry: one that empties or fills changes
    // the legend, and with it the margins (a traces-only redraw would keep the old ones).
    if (isEmpty(t) !== isEmpty(old)) return { kind: "full", figure };
    for (const k of new Set([...Object.keys(t), ...Object.keys(old)]) as Set<keyof Trace>) {
      if (t[k] === old[k]) continue;
      if (!DATA_KEYS.has(k)) return { kind: "full", figure };
      if (k === "text") text = true; else xy = true;
    }
  }
  // New hover text is written into the old arrays (below), which Plotly re-reads only
  // when it recomputes the traces, i.e. when some x or y changed.
  if (text && !xy) return { kind: "full", figure };
  return { kind: "data", figure };
}

/** Trace text arrays of `next` written into prev's arrays (same identity: Plotly sees no text change). */
function textInPlace(prev: Figure, next: Figure): Figure {
  const data = next.data.map((t, i) => {
    const old = prev.data[i]?.text;
    if (t.text === undefined || old === undefined || old === t.text) return t;
    const arr = old as string[];
    arr.length = t.text.length;
    for (const [j, v] of t.text.entries()) arr[j] = v;
    return { ...t, text: arr };
  });
  return { data, layout: next.layout };
}

/** A zero-length transition: Plotly.react redraws only the traces when only x and y changed. */
const NO_ANIMATION = { duration: 0 } as const;

type Data = PlotlyTypes.Data[];
type PLayout = Partial<PlotlyTypes.Layout>;

type FullAxis = { _rangeInitial0?: unknown; _rangeInitial1?: unknown; autorange?: unknown };
const fullAxis = (gd: HTMLElement, key: "xaxis" | "yaxis"): FullAxis | undefined =>
  (gd as HTMLElement & { _fullLayout?: Record<string, FullAxis | undefined> })._fullLayout?.[key];

/**
 * Makes the figure's own axis ranges the ones Plotly's reset (a double click, the
 * modebar's home) returns to. Plotly keeps the ranges of its first drawing for that
 * (`_rangeInitial0/1` of each full-layout axis, internal, stable since v1.x); the
 * panel's ranges follow the design, so a reset there would show an old design's axes,
 * and the panel took it for a zoom (its refit then stood back).
 */
function resetRangesTo(gd: HTMLElement, fig: Figure): void {
  for (const key of ["xaxis", "yaxis"] as const) {
    const r = fig.layout[key].range;
    const ax = fullAxis(gd, key);
    if (ax === undefined) continue;
    // No range of its own (no data to fit): undefined makes Plotly's reset an autorange.
    ax._rangeInitial0 = r?.[0];
    ax._rangeInitial1 = r?.[1];
  }
}

/**
 * Whether Plotly autoranges an axis of the chart (the user double-clicked it; uirevision
 * keeps that). A traces-only react with a transition then computes the new range
 * itself and reports it as a relayout, which the panel would take for a user's zoom.
 */
const autoranged = (gd: HTMLElement): boolean => fullAxis(gd, "xaxis")?.autorange === true || fullAxis(gd, "yaxis")?.autorange === true;

/** Applies a planned update to the chart `gd`; returns the figure it now shows. */
export function applyUpdate(
  plotly: PlotlyApi, gd: HTMLElement, prev: Figure | null, u: Update, config: Partial<PlotlyTypes.Config>,
): Figure {
  // Plotly keeps the layout and traces it is given and writes into them (a resize deletes
  // the height, a zoom sets ranges, a legend click sets a trace's visible): it gets copies,
  // so the figures compared here stay as built. Trace copies are shallow: the x, y and text
  // arrays stay shared, which is what Plotly's diff (by identity) and textInPlace rely on.
  const data = (f: Figure) => f.data.map((t) => ({ ...t })) as unknown as Data;
  const layout = (f: Figure) => structuredClone(f.layout) as unknown as PLayout;
  let shown = u.figure;
  switch (u.kind) {
    case "none": return prev ?? u.figure;
    case "new": void plotly.react(gd, data(shown), layout(shown), config); break;
    case "full": void plotly.react(gd, data(shown), layout(shown)); break;
    case "data": {
      if (prev === null) throw new Error("a data update needs the figure shown");
      shown = textInPlace(prev, u.figure);
      const look = autoranged(gd) ? layout(shown) : { ...layout(shown), transition: NO_ANIMATION } as PLayout;
      void plotly.react(gd, data(shown), look);
      break;
    }
  }
  resetRangesTo(gd, shown);
  return shown;
}
