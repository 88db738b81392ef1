import type { FigureKey, FigureSpec } from "../../charts/types.ts";
import { RANGES, type FigureId } from "../../charts/ranges.ts";
import type { Store } from "../../state/store.ts";
import { el } from "../dom.ts";
import { createRangeFields, type RangeFields } from "./rangeFields.ts";
import type { Caption } from "./theme.ts";

export interface ChartCard {
  readonly id: FigureKey;
  readonly spec: FigureSpec;
  readonly element: HTMLElement;
  /** The element Plotly draws into. */
  readonly plot: HTMLElement;
  readonly range: RangeFields | null;
  /** Shows the figure's title, subtitle and notes (writes only what changed). */
  setCaption(c: Caption): void;
}

/** A text setter that leaves the node alone when the text is the same (no relayout). */
function textOf(node: HTMLElement): (text: string) => void {
  return (text) => { if (node.textContent !== text) node.textContent = text; };
}

const isRangeFigure = (id: FigureKey): id is FigureId => RANGES.some((r) => r.figure === id);

/** One figure's container: data-figure="N", sweep-range fields, CSV button, plot area. */
export function createCard(spec: FigureSpec, store: Store, onCsv: (id: FigureKey) => void): ChartCard {
  const range = isRangeFigure(spec.id) ? createRangeFields(spec.id, store) : null;
  const csv = el("button", { type: "button", class: "csv-button", "aria-label": `Download the data of figure ${spec.id} as CSV` }, ["CSV"]);
  csv.addEventListener("click", () => onCsv(spec.id));
  const plot = el("div", { class: "chart-plot", role: "group", "aria-label": spec.title });
  const tools = el("div", { class: "chart-tools" }, [...(range === null ? [] : [range.element]), csv]);
  const title = el("span", { class: "chart-title" }, [spec.title]);
  const subtitle = el("span", { class: "chart-subtitle" });
  const notes = el("span", { class: "chart-notes" });
  // The caption names the figure (and so the group); it is HTML text, not drawn by Plotly.
  const caption = el("figcaption", { class: "chart-caption" }, [title, subtitle, notes]);
  const element = el("figure", { class: "chart-card", "data-figure": spec.id }, [caption, tools, plot]);
  const set = { title: textOf(title), subtitle: textOf(subtitle), notes: textOf(notes) };
  return {
    id: spec.id, spec, element, plot, range,
    setCaption(c) { set.title(c.title); set.subtitle(c.subtitle); set.notes(c.notes.join(" · ")); },
  };
}
