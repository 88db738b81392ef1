import type { Figure, Trace } from "./types.ts";

/** The line break of Plotly hover text. */
const HOVER_BREAK = "<br>";

/** RFC 4180 field: quoted when it holds a comma, quote or line break. */
function field(v: string): string {
  return /[",\n\r]/.test(v) ? `"${v.replace(/"/g, '""')}"` : v;
}

function num(v: number | null | undefined): string {
  return v === null || v === undefined ? "" : String(v);
}

/** Rows of one trace: curve, x, y, note (gap reason or empty). */
function rows(t: Trace): string[][] {
  const gap = t.meta.role === "gap";
  // Gap reasons are joined with Plotly's hover line break; a CSV note reads "; " instead.
  const note = (i: number): string => (t.text?.[i] ?? "").split(HOVER_BREAK).join("; ");
  const out: string[][] = [];
  t.x.forEach((x, i) => {
    // The undrawn point of a gap or crossing trace without any (it keeps the legend entry) is no data.
    if ((gap || t.meta.role === "crossing") && t.y[i] === null) return;
    out.push([t.name, num(x), gap ? "" : num(t.y[i]), gap ? note(i) : t.y[i] === null ? "gap" : ""]);
  });
  return out;
}

/**
 * The plotted numbers of a figure as CSV (long format: one row per point of
 * every trace, full precision; a gap has an empty y and its reason). A first line
 * "# title — caption" says what was plotted for which design (the caption quotes the
 * design's values, e.g. V's shifts); read it with e.g. pandas' comment="#".
 */
export function figureCsv(fig: Figure): string {
  const xTitle = fig.layout.xaxis.title?.text ?? "x";
  const yTitle = fig.layout.yaxis.title?.text ?? "y";
  const header = ["curve", xTitle, yTitle, "note"];
  const lines = [header, ...fig.data.flatMap(rows)];
  const about = `# ${fig.layout.title.text} — ${fig.layout.title.subtitle.text}`.replace(/[\r\n]+/g, " ");
  return `${about}\r\n${lines.map((r) => r.map(field).join(",")).join("\r\n")}\r\n`;
}
