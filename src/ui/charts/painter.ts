import { computeDesign } from "../../model/compute.ts";
import type { Params } from "../../model/params.ts";
import type { DesignCore } from "../../model/types.ts";
import type { Figure, FigureKey } from "../../charts/types.ts";
import type { Store } from "../../state/store.ts";
import type { ChartCard } from "./card.ts";
import { patchTraces } from "./patch.ts";
import { plotConfig, toPlotly, viewOf, type PlotlyApi } from "./plotly.ts";
import type { DrawResult, LoopSlot, Painter } from "./renderLoop.ts";
import { isZoom, stableAxes, type AxesState, type View } from "./stableAxes.ts";
import { captionOf, themeFigure, type Theme } from "./theme.ts";
import { applyUpdate, planUpdate } from "./update.ts";

/** The design of the current params, computed once per params object. */
export function designCache(): (p: Params) => DesignCore {
  let last: Params | null = null;
  let core: DesignCore | null = null;
  return (p) => {
    if (p !== last || core === null) { last = p; core = computeDesign(p); }
    return core;
  };
}

/** One chart's state: the figure Plotly holds, the one on screen (ahead of it after a patch), its ranges. */
interface ChartState {
  plotted: Figure;
  shown: Figure;
  axes: AxesState;
}

export interface PainterEnv {
  readonly store: Store;
  readonly cards: readonly ChartCard[];
  plotly(): PlotlyApi | null;
  theme(): Theme;
  /** Width of a card's plot area, px. */
  width(card: ChartCard): number;
  /** False during a burst of edits: axis ranges then only grow (stableAxes.ts). */
  settled(): boolean;
  /** Called once per chart, after its first draw. */
  onFirstDraw(card: ChartCard): void;
}

export interface ChartPainter extends Painter {
  build(card: ChartCard): Figure;
  /**
   * The user's view after a zoom, pan or reset ("auto": autorange). A zoom is kept
   * (uirevision keeps it; the panel's own ranges stand back); a reset to the figure's
   * own ranges or an autorange lets them refit again. True when this ended a zoom: the
   * figure's ranges are then those from before it, and the chart should be redrawn.
   */
  setView(id: FigureKey, view: View | "auto"): boolean;
  /** Plotly redrew the chart from the figure it holds; true if that was behind the screen (now the screen is behind). */
  plottedOnScreen(id: FigureKey): boolean;
}

/** The PNG of a chart as shown (the user's zoom included), with its title and notes drawn by Plotly. */
function downloadPng(plotly: PlotlyApi, card: ChartCard, built: Figure, theme: Theme, width: number): void {
  const fig = themeFigure(built, theme, width, true);
  const seen = viewOf(card.plot);
  const range = (key: "xaxis" | "yaxis", r: View["x"]) => (r === null ? fig.layout[key] : { ...fig.layout[key], range: r });
  const shown = toPlotly({ data: fig.data, layout: { ...fig.layout, xaxis: range("xaxis", seen.x), yaxis: range("yaxis", seen.y) } });
  const height = Number((fig.layout as { height?: number }).height ?? 450);
  void plotly.downloadImage(shown, { format: "png", filename: `gear-pump-fig${card.id.padStart(2, "0")}`, width, height, scale: 2 });
}

/**
 * Draws the charts: a patch of the SVG where only trace data changed (patch.ts),
 * else (when allowed to be slow) Plotly.react; reconcile brings Plotly up to what a
 * patch put on screen.
 */
class ChartPainterImpl implements ChartPainter {
  private readonly design = designCache();
  private readonly state = new Map<FigureKey, ChartState>();

  constructor(private readonly env: PainterEnv) {}

  build(card: ChartCard): Figure {
    const { params, ranges } = this.env.store.get();
    return card.spec.build(params, this.design(params), ranges);
  }

  setView(id: FigureKey, view: View | "auto"): boolean {
    const s = this.state.get(id);
    if (s === undefined) return false;
    const was = s.axes.zoomed;
    s.axes.zoomed = view !== "auto" && isZoom(view, s.plotted);
    return was && !s.axes.zoomed;
  }

  plottedOnScreen(id: FigureKey): boolean {
    const s = this.state.get(id);
    if (s === undefined || s.shown === s.plotted) return false;
    s.shown = s.plotted;
    return true;
  }

  draw(slot: LoopSlot, slow: boolean): DrawResult {
    const plotly = this.env.plotly();
    const card = this.cardOf(slot.id);
    if (plotly === null || card === undefined) return "skip";
    const before = this.state.get(card.id);
    const built = this.build(card);
    const themed = themeFigure(built, this.env.theme(), this.env.width(card));
    const { figure, axes } = stableAxes(themed, before?.axes ?? null, this.env.settled());
    const done = before !== undefined && this.cheap(slot, card, before, figure, axes);
    if (!done && !slow) return "slow";
    if (!done) {
      const plotted = this.react(plotly, card, before, figure, "draw");
      this.state.set(card.id, { plotted, shown: plotted, axes });
      slot.stale = false;
      if (before === undefined) this.env.onFirstDraw(card);
    }
    card.setCaption(captionOf(built));
    return "done";
  }

  reconcile(slot: LoopSlot): void {
    const plotly = this.env.plotly();
    const card = this.cardOf(slot.id);
    const s = this.state.get(slot.id);
    if (plotly === null || card === undefined || s === undefined || s.plotted === s.shown) return;
    const plotted = this.react(plotly, card, s, s.shown, "reconcile");
    Object.assign(s, { plotted, shown: plotted });
  }

  private cardOf(id: FigureKey): ChartCard | undefined {
    return this.env.cards.find((c) => c.id === id);
  }

  /** The cheap ways (nothing to do, a patch); false where a Plotly redraw is needed. */
  private cheap(slot: LoopSlot, card: ChartCard, before: ChartState, figure: Figure, axes: AxesState): boolean {
    const u = planUpdate(before.shown, figure);
    if (u.kind === "none") { before.axes = axes; return true; }
    if (u.kind !== "data" || !patchTraces(card.plot, before.shown, u.figure)) return false;
    Object.assign(before, { shown: u.figure, axes });
    slot.stale = true;
    window.__gpdBench?.update?.(card.id, "patch");
    return true;
  }

  private react(plotly: PlotlyApi, card: ChartCard, from: ChartState | undefined, to: Figure, why: "draw" | "reconcile"): Figure {
    const u = planUpdate(from?.plotted ?? null, to);
    window.__gpdBench?.update?.(card.id, why === "draw" ? u.kind : why);
    // The config is read at the first draw only (applyUpdate), so one closure a chart.
    const png = () => downloadPng(plotly, card, this.build(card), this.env.theme(), this.env.width(card));
    return applyUpdate(plotly, card.plot, from?.plotted ?? null, u, from === undefined ? plotConfig(plotly, png) : {});
  }
}

export function createPainter(env: PainterEnv): ChartPainter {
  return new ChartPainterImpl(env);
}
