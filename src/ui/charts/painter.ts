import { computeDesign } from "../../model/compute.ts";
import type { Params } from "../../model/params.ts";
import type { DesignCore } from "../../model/types.ts";
import type { Figure, FigureKey } from "../../charts/types.ts";
import type { Store } from "../../state/store.ts";
import type { ChartCard } from "./card.ts";
import { patchTraces } from "./patch.ts";
import { plotConfig, type PlotlyApi } from "./plotly.ts";
import type { DrawResult, LoopSlot, Painter } from "./renderLoop.ts";
import { stableAxes, type Shown } from "./stableAxes.ts";
import type { Theme } from "./theme.ts";
import { themeFigure } from "./theme.ts";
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
  axes: Shown;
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
  /** Marks the user's zoom (uirevision keeps it; the panel's own ranges stand back). */
  setZoomed(id: FigureKey, zoomed: boolean): void;
}

/**
 * Draws the charts: a patch of the SVG where only trace data changed (patch.ts),
 * else (when allowed to be slow) Plotly.react; reconcile brings Plotly up to what a
 * patch put on screen.
 */
export function createPainter(env: PainterEnv): ChartPainter {
  const design = designCache();
  const state = new Map<FigureKey, ChartState>();
  const configs = new Map(env.cards.map((c) => [c.id, plotConfig(c.id)]));
  const cardOf = (id: FigureKey) => env.cards.find((c) => c.id === id);
  const build = (card: ChartCard): Figure => {
    const { params, ranges } = env.store.get();
    return card.spec.build(params, design(params), ranges);
  };
  const react = (plotly: PlotlyApi, card: ChartCard, from: ChartState | undefined, to: Figure): Figure => {
    const u = planUpdate(from?.plotted ?? null, to);
    window.__gpdBench?.update?.(card.id, u.kind);
    return applyUpdate(plotly, card.plot, from?.plotted ?? null, u, configs.get(card.id) ?? {});
  };
  return {
    build,
    setZoomed(id, zoomed) { const s = state.get(id); if (s !== undefined) s.axes.zoomed = zoomed; },
    draw(slot: LoopSlot, slow: boolean): DrawResult {
      const plotly = env.plotly();
      const card = cardOf(slot.id);
      if (plotly === null || card === undefined) return "skip";
      const before = state.get(card.id);
      const themed = themeFigure(build(card), env.theme(), env.width(card));
      const { figure, axes } = stableAxes(themed, before?.axes ?? null, env.settled());
      if (before !== undefined) {
        const u = planUpdate(before.shown, figure);
        if (u.kind === "none") { before.axes = axes; return "done"; }
        if (u.kind === "data" && patchTraces(card.plot, before.shown, u.figure)) {
          Object.assign(before, { shown: u.figure, axes });
          slot.stale = true;
          window.__gpdBench?.update?.(card.id, "patch");
          return "done";
        }
      }
      if (!slow) return "slow";
      const plotted = react(plotly, card, before, figure);
      state.set(card.id, { plotted, shown: plotted, axes });
      slot.stale = false;
      if (before === undefined) env.onFirstDraw(card);
      return "done";
    },
    reconcile(slot: LoopSlot): void {
      const plotly = env.plotly();
      const card = cardOf(slot.id);
      const s = state.get(slot.id);
      if (plotly === null || card === undefined || s === undefined || s.plotted === s.shown) return;
      const plotted = react(plotly, card, s, s.shown);
      Object.assign(s, { plotted, shown: plotted });
    },
  };
}
