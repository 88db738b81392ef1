import type * as PlotlyTypes from "plotly.js";
import type { Figure } from "../../charts/types.ts";
import type { View } from "./stableAxes.ts";

export type PlotlyApi = typeof PlotlyTypes;

let loading: Promise<PlotlyApi> | null = null;

/**
 * Plotly (basic bundle) by dynamic import, once: its ≈ 380 kB gzip load after the
 * form and results are painted, never before first paint.
 */
export function loadPlotly(): Promise<PlotlyApi> {
  loading ??= import("plotly.js-basic-dist-min").then((m) => m.default);
  return loading;
}

/**
 * Our JSON figure types are a structural subset of Plotly's, but readonly and
 * narrower; this is the one place they are handed over.
 */
export function toPlotly(fig: Figure): { data: PlotlyTypes.Data[]; layout: Partial<PlotlyTypes.Layout> } {
  return {
    data: fig.data as unknown as PlotlyTypes.Data[],
    layout: fig.layout as unknown as Partial<PlotlyTypes.Layout>,
  };
}

/**
 * Plotly config of every chart: modebar without the logo, resizes with its box. The
 * PNG button is our own (`png`): the page shows titles and notes as HTML above the
 * chart, so the picture is drawn from a figure that has them (see theme.ts).
 */
export function plotConfig(plotly: PlotlyApi, png: () => void): Partial<PlotlyTypes.Config> {
  return {
    displaylogo: false,
    responsive: true,
    modeBarButtonsToRemove: ["select2d", "lasso2d", "autoScale2d", "toImage"],
    modeBarButtonsToAdd: [{ name: "png", title: "Download plot as a PNG (with its title)", icon: plotly.Icons.camera, click: png }],
  };
}

const rangeOf = (r: unknown): View["x"] =>
  Array.isArray(r) && r.length === 2 && r.every((v) => typeof v === "number") ? [r[0] as number, r[1] as number] : null;

/** The axis ranges a chart shows: Plotly writes the user's zoom into the layout it holds (a copy of ours). */
export function viewOf(gd: HTMLElement): View {
  const layout = (gd as HTMLElement & { layout?: { xaxis?: { range?: unknown }; yaxis?: { range?: unknown } } }).layout;
  return { x: rangeOf(layout?.xaxis?.range), y: rangeOf(layout?.yaxis?.range) };
}
