import type { Figure, Layout, Trace } from "../../charts/types.ts";

/** The page's colour variables (styles.css), read at mount and on a scheme change. */
export interface Theme {
  readonly bg: string;
  readonly fg: string;
  readonly muted: string;
  readonly accent: string;
  readonly grid: string;
  readonly border: string;
  readonly error: string;
  readonly warning: string;
}

const NAMES = ["bg", "fg", "muted", "accent", "grid", "border", "error", "warning"] as const;

export function readTheme(from: Element = document.documentElement): Theme {
  const css = getComputedStyle(from);
  const pick = (n: string, fallback: string) => css.getPropertyValue(`--${n}`).trim() || fallback;
  return Object.fromEntries(NAMES.map((n) => [n, pick(n, n === "bg" ? "#fff" : "#000")])) as unknown as Theme;
}

/** Average glyph width of the title font, in font sizes (for wrapping). */
const GLYPH_EM = 0.55;
const TITLE_PX = 14;
const SUBTITLE_PX = 11;
const NOTE_PX = 11;
const LINE_PX = 18;
const LEGEND_SYMBOL_PX = 44;
const LEGEND_GLYPH_PX = 6.4;
/** Space under the plot for tick labels and the axis title, px. */
const X_AXIS_PX = 58;
/** Height of the plot area itself; the chart grows with its title and legend. */
const PLOT_AREA_PX = 250;

/** Inserts <br> so a Plotly title or note (which never wrap) fits widthPx; keeps given breaks. */
export function wrapText(text: string, widthPx: number, fontPx: number): string {
  const max = Math.max(16, Math.floor(widthPx / (fontPx * GLYPH_EM)));
  return text.split("<br>").map((t) => wrapLine(t, max)).join("<br>");
}

function wrapLine(text: string, max: number): string {
  const lines: string[] = [];
  let line = "";
  for (const word of text.split(" ")) {
    if (line !== "" && line.length + 1 + word.length > max) { lines.push(line); line = word; } else line = line === "" ? word : `${line} ${word}`;
  }
  lines.push(line);
  return lines.join("<br>");
}

/**
 * Lines drawn through every point (Plotly's simplify drops near-collinear ones), so a
 * patched chart (patch.ts) is exactly what Plotly draws; the curves have ≤ a few hundred points.
 */
function themeTrace(t: Trace, th: Theme): Trace {
  const c = colourTrace(t, th);
  return c.mode === "markers" ? c : { ...c, line: { ...c.line, simplify: false } };
}

function colourTrace(t: Trace, th: Theme): Trace {
  switch (t.meta.role) {
    case "gap": return { ...t, marker: { ...t.marker, color: th.error, line: { color: th.error, width: 1.5 } } };
    case "limit": return { ...t, line: { ...t.line, color: th.muted } };
    case "marker": return { ...t, marker: { ...t.marker, line: { color: th.bg, width: 1.5 } } };
    case "crossing": return { ...t, marker: { ...t.marker, color: th.fg, line: { color: th.fg, width: 2 } } };
    case "N": case "V": case "series": return t;
  }
}

/** Rows a horizontal legend needs at widthPx (Plotly's item: symbol 40 px + text). */
function legendRows(fig: Figure, widthPx: number): number {
  let rows = 1;
  let x = 0;
  for (const t of fig.data) {
    if (t.showlegend === false) continue;
    const w = LEGEND_SYMBOL_PX + t.name.length * LEGEND_GLYPH_PX;
    if (x > 0 && x + w > widthPx) { rows++; x = 0; }
    x += w;
  }
  return rows;
}

function axis(a: Layout["xaxis"], th: Theme) {
  // Labels never overflow the chart; "allow" spares Plotly a bounding-box read per tick label.
  // type and (on the layout) autosize are what Plotly would write into its input; given, the input stays ours.
  return { ...a, type: "linear", gridcolor: th.grid, linecolor: th.border, zerolinecolor: th.border, automargin: true, ticklabeloverflow: "allow" };
}

/** What the card shows above a chart, as text: title, subtitle (the paper's caption) and notes. */
export interface Caption {
  readonly title: string;
  readonly subtitle: string;
  readonly notes: readonly string[];
}

export function captionOf(fig: Figure): Caption {
  return {
    title: fig.layout.title.text,
    subtitle: fig.layout.title.subtitle.text,
    notes: fig.layout.annotations.flatMap((a) => a.text.split("<br>")),
  };
}

/** Room above the plot area for Plotly's modebar, px (the titles are HTML above the chart). */
const MODEBAR_PX = 30;

/**
 * Applies the page colours for a chart widthPx wide. On the page (titles false) the
 * title, subtitle and notes are left to the card's HTML caption: they wrap like text,
 * and an edit that changes them (they quote the design's values) stays a data-only
 * update of the chart. For a PNG download (titles true) Plotly draws them, wrapped.
 */
export function themeFigure(fig: Figure, th: Theme, widthPx: number, titles = false): Figure {
  const title = titles ? wrapText(fig.layout.title.text, widthPx - 40, TITLE_PX) : "";
  const subtitle = titles ? wrapText(fig.layout.title.subtitle.text, widthPx - 40, SUBTITLE_PX) : "";
  const lines = title.split("<br>").length + subtitle.split("<br>").length;
  const rows = legendRows(fig, widthPx - 20);
  const margin = { ...fig.layout.margin, t: titles ? 44 + lines * LINE_PX : MODEBAR_PX, b: X_AXIS_PX + rows * LINE_PX };
  const layout = {
    ...fig.layout,
    height: PLOT_AREA_PX + margin.t + margin.b, margin,
    legend: { ...fig.layout.legend, yref: "container", y: 0, yanchor: "bottom", font: { size: 11 } },
    annotations: titles ? fig.layout.annotations.map((a) => ({ ...a, text: wrapText(a.text, widthPx * 0.8, NOTE_PX) })) : [],
    title: { text: title, subtitle: { text: subtitle, font: { color: th.muted, size: SUBTITLE_PX } }, font: { size: TITLE_PX }, x: 0.01, xanchor: "left", yref: "container", y: 1, yanchor: "top", pad: { t: 18, l: 4 } },
    paper_bgcolor: th.bg, plot_bgcolor: th.bg, font: { color: th.fg, size: 12 },
    xaxis: axis(fig.layout.xaxis, th), yaxis: axis(fig.layout.yaxis, th), yaxis2: { ...fig.layout.yaxis2, type: "linear" }, autosize: true,
    hoverlabel: { bgcolor: th.bg, bordercolor: th.border, font: { color: th.fg } },
  };
  return { data: fig.data.map((t) => themeTrace(t, th)), layout: layout as unknown as Layout };
}
