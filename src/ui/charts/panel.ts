import "./charts.css";
import { figureCsv } from "../../charts/csv.ts";
import { FIGURES } from "../../charts/registry.ts";
import type { FigureKey } from "../../charts/types.ts";
import type { Store } from "../../state/store.ts";
import { el } from "../dom.ts";
import { createCard, type ChartCard } from "./card.ts";
import { downloadText } from "./download.ts";
import { createPainter } from "./painter.ts";
import { loadPlotly, viewOf, type PlotlyApi } from "./plotly.ts";
import { createRenderLoop, type LoopSlot } from "./renderLoop.ts";
import type { View } from "./stableAxes.ts";
import { readTheme } from "./theme.ts";

type PlotEvents = HTMLElement & { on?: (e: string, cb: (ev: Record<string, unknown>) => void) => void };

/**
 * Listens to the chart gd: view(ranges) when the user zooms, pans or resets the axes
 * (a Plotly relayout of an axis range; the painter tells a zoom from a reset to the
 * figure's own ranges), view("auto") on autorange (a double click on reset axes), so
 * that the panel's own stable ranges take over again; redrawn() after any Plotly redraw
 * (e.g. on a window resize or a legend click, drawn from the data Plotly holds).
 */
function listen(gd: PlotEvents, view: (v: View | "auto") => void, redrawn: () => void): void {
  gd.on?.call(gd, "plotly_relayout", (ev) => {
    const keys = Object.keys(ev);
    if (keys.some((k) => /^[xy]axis\.autorange/.test(k) && ev[k] === true)) view("auto");
    else if (keys.some((k) => /^[xy]axis\.range/.test(k))) view(viewOf(gd));
  });
  gd.on?.call(gd, "plotly_afterplot", redrawn);
}

/** No edit for this long ends a burst of edits: the axes then refit to the data, ms. */
const SETTLE_MS = 700;

/** Tracks bursts of edits: settled() is false from an edit until SETTLE_MS without one, then onSettle runs. */
function settleTimer(onSettle: () => void): { settled(): boolean; edited(): void } {
  let timer = 0;
  let settled = true;
  return {
    settled: () => settled,
    edited() {
      settled = false;
      clearTimeout(timer);
      timer = window.setTimeout(() => { settled = true; onSettle(); }, SETTLE_MS);
    },
  };
}

/** Wide screens show the charts beside or just below the results: load Plotly at once. */
const EAGER_QUERY = "(min-width: 1000px)";
/** On narrow screens, load Plotly when the chart panel comes this close to the viewport. */
const APPROACH_MARGIN = "150% 0px";

/**
 * Runs `load` once the charts are wanted: right after the first paint on a wide screen;
 * on a phone only when the panel approaches the viewport, so a reader of the results
 * never pays Plotly's ≈ 270 ms (unthrottled) evaluation on a slow CPU.
 */
function whenChartsWanted(container: HTMLElement, load: () => void): void {
  if (matchMedia(EAGER_QUERY).matches) {
    requestAnimationFrame(() => setTimeout(load, 0));
    return;
  }
  const io = new IntersectionObserver((entries) => {
    if (entries.some((e) => e.isIntersecting)) { io.disconnect(); load(); }
  }, { rootMargin: APPROACH_MARGIN });
  io.observe(container);
}

/** Plot widths from a ResizeObserver: reading clientWidth between two charts' DOM writes forces a layout. */
function plotWidths(cards: readonly ChartCard[]): (card: ChartCard) => number {
  const widths = new Map<Element, number>();
  const ro = new ResizeObserver((entries) => { for (const e of entries) widths.set(e.target, e.contentRect.width); });
  for (const c of cards) ro.observe(c.plot);
  return (card) => widths.get(card.plot) ?? card.plot.clientWidth;
}

/** Loads Plotly when the charts are wanted, with the panel's status; ready(plotly) once loaded. */
function loadCharts(container: HTMLElement, status: HTMLElement, ready: (p: PlotlyApi) => void): void {
  container.dataset.charts = "loading";
  whenChartsWanted(container, () => {
    loadPlotly().then((p) => {
      status.textContent = "";
      status.hidden = true;
      container.dataset.charts = "ready";
      ready(p);
    }, (err: unknown) => {
      status.textContent = `The charts could not be loaded: ${String(err)}`;
      container.dataset.charts = "error";
    });
  });
}

/**
 * Mounts the chart panel (Figures 3–13) into `container` and keeps it in sync with
 * the store. Plotly is imported after first paint; until then the cards hold their size.
 */
export function mountChartPanel(container: HTMLElement, store: Store): void {
  const onCsv = (id: FigureKey): void => {
    const card = cards.find((c) => c.id === id);
    if (card !== undefined) downloadText(`gear-pump-fig${id.padStart(2, "0")}.csv`, figureCsv(painter.build(card)));
  };
  const cards = FIGURES.map((f) => createCard(f, store, onCsv));
  const status = el("p", { class: "chart-status", role: "status" }, ["Loading charts…"]);
  container.replaceChildren(el("h2", {}, ["Charts"]), status, el("div", { class: "chart-grid" }, cards.map((c) => c.element)));
  let plotly: PlotlyApi | null = null;
  let theme = readTheme();
  const settle = settleTimer(() => loop.invalidate());
  const slots: LoopSlot[] = cards.map((c) => ({ id: c.id, element: c.element, visible: false, dirty: true, stale: false, slow: false, blocked: false }));
  // A redraw by Plotly itself (resize, legend click) shows the data it holds: over a patch,
  // old data. Checked after the call that drew, so our own redraws (nothing stale) pass.
  const redrawnByPlotly = (i: number) => () => setTimeout(() => {
    const slot = slots[i];
    if (slot !== undefined && painter.plottedOnScreen(slot.id)) loop.redraw(slot);
  }, 0);
  const painter = createPainter({
    store, cards, plotly: () => plotly, theme: () => theme, settled: settle.settled, width: plotWidths(cards),
    onFirstDraw: (card) => listen(card.plot, (v) => {
      // A zoom that ends (reset, autorange) gives the axes back: refit them to the design now.
      const slot = slots[cards.indexOf(card)];
      if (painter.setView(card.id, v) && slot !== undefined) loop.redraw(slot);
    }, redrawnByPlotly(cards.indexOf(card))),
  });
  const loop = createRenderLoop(slots, painter);
  // Hover and the PNG button read Plotly's state: bring a patched chart up to date first.
  for (const [i, c] of cards.entries()) c.plot.addEventListener("pointerenter", () => { const s = slots[i]; if (s !== undefined) loop.reconcileNow(s); });
  store.subscribe(() => { for (const c of cards) c.range?.sync(); settle.edited(); loop.invalidate(); });
  matchMedia("(prefers-color-scheme: dark)").addEventListener("change", () => { theme = readTheme(); loop.invalidate(); });
  loadCharts(container, status, (p) => { plotly = p; loop.invalidate(); });
}
