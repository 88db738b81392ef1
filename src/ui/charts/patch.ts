import type { Figure, Num, Trace } from "../../charts/types.ts";
import { clipRun, type Pt } from "./lineClip.ts";

/**
 * The fast path of a data-only edit: the new x, y written straight into the SVG that
 * Plotly drew (line paths and marker positions), with Plotly's own axis mapping
 * (c2p, which rounds to 0.01 px), so the result is what Plotly itself would draw for
 * traces with `line.simplify: false` (a browser test compares the two). It skips
 * Plotly's per-call work (supplyDefaults of the whole figure, calc, diff: ≈ 4 ms a
 * chart); Plotly's own state (hover) is brought up to date later, in idle time, by a
 * real Plotly.react (see painter.ts). A gap that opens or closes adds or removes line
 * segments and markers (clones of the ones drawn, or of a copy kept from an earlier
 * drawing when none is drawn now). Lines far off the plot are cut as Plotly cuts them
 * (lineClip.ts). What the fast path does not cover (a step line, a trace that empties or
 * fills, a trace never drawn in its style, a missing node) makes it decline before it
 * writes, and the caller falls back to Plotly.react.
 */

/** The parts of a Plotly axis the patch reads (Plotly internals, stable since v1). */
interface AxisLike {
  c2p(v: number): number;
  range: readonly [number, number];
  /** On after a double click (a reset): the range then follows the data, which a patch cannot. */
  autorange?: boolean | string;
  _id: string;
  /** Length of the axis on screen, px. */
  _length: number;
}

interface TraceGroup extends SVGGElement {
  __data__?: readonly [{ trace?: { index?: number } }];
}

interface PlotRoot extends HTMLElement {
  /** visible: "legendonly" when the user hid the trace, false when Plotly hid it (no points). */
  _fullData?: readonly ({ visible?: boolean | "legendonly" } | undefined)[];
  _fullLayout?: Record<string, unknown> & { _plots?: Record<string, { layerClipId?: string | null } | undefined> };
}

type Write = () => void;

/** A fixed-range axis of the chart, or null (missing, or autoranged: see AxisLike). */
function axisOf(gd: PlotRoot, key: string): AxisLike | null {
  const a = gd._fullLayout?.[key] as Partial<AxisLike> | undefined;
  const ok = a !== undefined && typeof a.c2p === "function" && Array.isArray(a.range) && typeof a._id === "string"
    && typeof a._length === "number" && a.autorange !== true;
  return ok ? (a as AxisLike) : null;
}

/**
 * Whether Plotly hides this subplot's markers outside the axis ranges (it does where the
 * subplot has a layer clip, i.e. some trace has cliponaxis: false); elsewhere it leaves
 * their display alone, and so does the patch.
 */
function hidesOutside(gd: PlotRoot, xa: AxisLike, ya: AxisLike): boolean {
  return Boolean(gd._fullLayout?._plots?.[`${xa._id}${ya._id}`]?.layerClipId);
}

/** Trace index → its `g.trace` element, from the calcdata Plotly binds to each group. */
function traceGroups(gd: HTMLElement): Map<number, TraceGroup> {
  const out = new Map<number, TraceGroup>();
  for (const g of gd.querySelectorAll<TraceGroup>(".scatterlayer > g.trace")) {
    const i = g.__data__?.[0]?.trace?.index;
    if (typeof i === "number") out.set(i, g);
  }
  return out;
}

const finite = (v: Num | undefined): v is number => typeof v === "number" && Number.isFinite(v);

/**
 * Pixel points of the trace, split into runs at gaps (connectgaps: false), and cut far
 * off the plot, like Plotly's linePoints; null where that cut fails (see clipRun).
 */
function segments(t: Trace, xa: AxisLike, ya: AxisLike): (readonly Pt[])[] | null {
  const out: Pt[][] = [];
  let run: Pt[] | null = null;
  const n = Math.min(t.x.length, t.y.length);
  for (let i = 0; i < n; i++) {
    const x = t.x[i];
    const y = t.y[i];
    if (!finite(x) || !finite(y)) { run = null; continue; }
    if (run === null) { run = []; out.push(run); }
    run.push([xa.c2p(x), ya.c2p(y)]);
  }
  const clipped = out.map((r) => clipRun(r, xa._length, ya._length));
  return clipped.every((r) => r !== null) ? clipped as (readonly Pt[])[] : null;
}

const within = (v: number, r: readonly [number, number]) => v >= Math.min(r[0], r[1]) && v <= Math.max(r[0], r[1]);

/**
 * Copies of elements Plotly drew for a trace, kept to clone when a trace that now has
 * none (all gaps) gets points again: by chart, trace index, kind and the trace's style
 * (Plotly styles its elements inline from the trace's attributes, so a copy taken under
 * the same style looks as Plotly would draw it). Copies, not the live elements: Plotly
 * restyles its elements in place when the style changes (e.g. the colour scheme).
 */
const kept = new WeakMap<HTMLElement, Map<string, Element>>();

interface Templates {
  get(): Element | undefined;
  set(el: Element): void;
}

function templates(gd: HTMLElement, i: number, t: Trace, kind: "line" | "point"): Templates {
  let m = kept.get(gd);
  if (m === undefined) { m = new Map(); kept.set(gd, m); }
  const map = m;
  const key = `${i}|${kind}|${JSON.stringify([t.mode, t.line, t.marker, t.cliponaxis, t.yaxis])}`;
  return { get: () => map.get(key), set: (el) => { if (!map.has(key)) map.set(key, el.cloneNode(true) as Element); } };
}

/**
 * n elements like the ones in `have`: the existing ones first, then clones of the last
 * one (Plotly styles them inline, so a clone looks the same), or of the kept one when
 * none is drawn, appended to `parent`; surplus ones are removed when the writes run.
 * Null when there is nothing to clone.
 */
function resized<E extends Element>(have: NodeListOf<E>, n: number, writes: Write[], parent: Element | null, keep: Templates): E[] | null {
  const els = [...have];
  const last = els.at(-1);
  if (last !== undefined) keep.set(last);
  const model = (last ?? keep.get()) as E | undefined;
  if (n > els.length && (model === undefined || parent === null)) return null;
  for (let k = els.length; k < n; k++) {
    const c = model?.cloneNode(true) as E;
    els.push(c);
    writes.push(() => parent?.appendChild(c));
  }
  for (const extra of els.splice(n)) writes.push(() => extra.remove());
  return els;
}

/** The writes that redraw trace t in group g, or null where the DOM does not match t's shape. */
function traceWrites(t: Trace, g: TraceGroup, xa: AxisLike, ya: AxisLike, hide: boolean, keep: (kind: "line" | "point") => Templates): Write[] | null {
  if (t.line?.shape !== undefined && t.line.shape !== "linear") return null;
  const writes: Write[] = [];
  if (t.mode !== "markers") {
    const segs = segments(t, xa, ya);
    if (segs === null) return null;
    const have = g.querySelectorAll<SVGPathElement>(":scope > g.lines > path.js-line");
    const paths = resized(have, segs.length, writes, g.querySelector(":scope > g.lines"), keep("line"));
    if (paths === null) return null;
    segs.forEach((s, k) => { const p = paths[k]; const d = `M${s.join("L")}`; writes.push(() => p?.setAttribute("d", d)); });
  }
  if (t.mode !== "lines") {
    const data = t.x.flatMap((x, i) => { const y = t.y[i]; return finite(x) && finite(y) ? [[x, y] as const] : []; });
    const points = resized(g.querySelectorAll<SVGPathElement>(":scope > g.points > path.point"), data.length, writes, g.querySelector(":scope > g.points"), keep("point"));
    if (points === null) return null;
    data.forEach(([x, y], k) => {
      const p = points[k];
      const transform = `translate(${xa.c2p(x)},${ya.c2p(y)})`;
      const shown = !hide || (within(x, xa.range) && within(y, ya.range));
      writes.push(() => {
        p?.setAttribute("transform", transform);
        if (!hide) return;
        if (shown) p?.removeAttribute("display"); else p?.setAttribute("display", "none");
      });
    });
  }
  return writes;
}

/**
 * Redraws the traces of `next` that differ from `shown` (the figure on screen, with the
 * same layout) by writing their SVG; true when it did. Writes nothing and returns
 * false where it cannot (Plotly not drawn yet, an autoranged axis, a trace whose shape
 * changed).
 */
export function patchTraces(gd: HTMLElement, shown: Figure, next: Figure): boolean {
  const root = gd as PlotRoot;
  const xa = axisOf(root, "xaxis");
  if (xa === null || next.data.length !== shown.data.length) return false;
  const groups = traceGroups(gd);
  const writes: Write[] = [];
  for (const [i, t] of next.data.entries()) {
    const old = shown.data[i];
    if (old === t || (old?.x === t.x && old.y === t.y)) continue;
    const visible = root._fullData?.[i]?.visible;
    // A trace the user hid in the legend is not drawn: Plotly draws its new data when shown.
    if (visible === "legendonly") continue;
    // Plotly hides an empty trace with its legend entry (visible: false); an entry that
    // appears or goes changes the legend's rows and so moves the plot area.
    const empty = Math.min(t.x.length, t.y.length) === 0;
    if (visible === false && empty) continue;
    if (visible !== true || empty) return false;
    const g = groups.get(i);
    const ya = axisOf(root, t.yaxis === "y2" ? "yaxis2" : "yaxis");
    if (g === undefined || ya === null) return false;
    const w = traceWrites(t, g, xa, ya, hidesOutside(root, xa, ya), (kind) => templates(gd, i, t, kind));
    if (w === null) return false;
    writes.push(...w);
  }
  for (const w of writes) w();
  return true;
}
