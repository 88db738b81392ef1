/**
 * Minimal, Plotly-shaped JSON figure types. charts/ never imports Plotly (it is
 * type-checked without DOM), so these describe only the attributes the figures use.
 */
import type { DesignCore } from "../model/types.ts";
import type { Params } from "../model/params.ts";
import type { FigureRanges } from "./ranges.ts";

/** Figures 3–12 mirror [P]; 13 (instantaneous flow) is beyond the paper. */
export type FigureKey = "3" | "4" | "5" | "6" | "7" | "8" | "9" | "10" | "11" | "12" | "13";

/** What a trace stands for; the ui layer themes by role. */
export type TraceRole = "N" | "V" | "series" | "limit" | "marker" | "gap" | "crossing";

export type Num = number | null;

export interface TraceLine {
  readonly color?: string;
  readonly dash?: "solid" | "dash" | "dot" | "dashdot";
  readonly width?: number;
  readonly shape?: "linear" | "hv";
  /** Plotly drops near-collinear points unless false (set by the ui layer). */
  readonly simplify?: boolean;
}

export interface TraceMarker {
  readonly color?: string;
  readonly size?: number;
  readonly symbol?: string;
  readonly line?: { readonly color?: string; readonly width?: number };
}

export interface Trace {
  readonly type: "scatter";
  readonly mode: "lines" | "markers" | "lines+markers";
  readonly name: string;
  readonly x: readonly number[];
  readonly y: readonly Num[];
  readonly connectgaps: false;
  readonly hovertemplate: string;
  readonly meta: { readonly role: TraceRole; readonly unitX: string; readonly unitY: string };
  readonly text?: readonly string[];
  readonly yaxis?: "y2";
  readonly line?: TraceLine;
  readonly marker?: TraceMarker;
  readonly showlegend?: boolean;
  readonly cliponaxis?: boolean;
}

export interface AxisTitle { readonly text: string }

export interface Axis {
  readonly title?: AxisTitle;
  readonly range?: readonly [number, number];
  readonly autorange?: boolean;
  readonly overlaying?: "y";
  readonly visible?: boolean;
  readonly fixedrange?: boolean;
  readonly rangemode?: "tozero" | "normal";
  readonly zeroline?: boolean;
  readonly dtick?: number;
  readonly tick0?: number;
}

export interface Annotation {
  readonly text: string;
  readonly xref: "paper";
  readonly yref: "paper";
  readonly x: number;
  readonly y: number;
  readonly xanchor: "left" | "right" | "center";
  readonly yanchor: "top" | "bottom";
  readonly showarrow: false;
  readonly align?: "left" | "right";
  readonly font?: { readonly size?: number };
}

export interface Layout {
  readonly title: { readonly text: string; readonly subtitle: { readonly text: string } };
  readonly xaxis: Axis;
  readonly yaxis: Axis;
  readonly yaxis2: Axis;
  readonly legend: { readonly orientation: "h"; readonly x: number; readonly y: number; readonly yanchor: "top" };
  readonly margin: { readonly l: number; readonly r: number; readonly t: number; readonly b: number };
  readonly hovermode: "closest";
  readonly uirevision: string;
  readonly annotations: readonly Annotation[];
}

export interface Figure {
  readonly data: readonly Trace[];
  readonly layout: Layout;
}

/** One figure: data, not code with side effects. build() returns fresh arrays each call. */
export interface FigureSpec {
  readonly id: FigureKey;
  /** The chart's title (figure number and what is plotted). */
  readonly title: string;
  /** The caption printed in [P], for the subtitle (beyond the paper for 13). */
  readonly caption: string;
  build(params: Params, result: DesignCore, ranges?: FigureRanges): Figure;
}
