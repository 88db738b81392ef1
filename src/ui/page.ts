/** The page skeleton and its wiring: form → store → results, checks, stale marking. */
import { evaluateDesign } from "../model/evaluate.ts";
import type { Params } from "../model/params.ts";
import type { Store } from "../state/store.ts";
import type { UrlIssue } from "../state/url.ts";
import { createChecks, type ChecksView } from "./checks.ts";
import { el } from "./dom.ts";
import { createForm } from "./form.ts";
import { createMethod } from "./method.ts";
import { createNotice } from "./notice.ts";
import { perFrame } from "./perFrame.ts";
import { createPresetBar } from "./presets.ts";
import { createResults, type ResultsView } from "./results.ts";
import { createStaleMarker } from "./stale.ts";
import { createCopyLink } from "./urlSync.ts";

export interface Page {
  /** The empty `<section id="charts">` for the chart panel. */
  readonly charts: HTMLElement;
}

function section(id: string, title: string, children: readonly Node[]): HTMLElement {
  return el("section", { id, "aria-labelledby": `${id}-title` }, [el("h2", { id: `${id}-title` }, [title]), ...children]);
}

const SECTIONS = [
  { id: "inputs", text: "Design" }, { id: "results", text: "Results" }, { id: "checks", text: "Checks" },
  { id: "charts", text: "Charts" }, { id: "method", text: "Method" },
] as const;

function header(store: Store): HTMLElement {
  return el("header", { class: "top" }, [
    el("h1", {}, ["Gear Pump Designer"]),
    el("p", { class: "lede" }, ["Spur gears of an external gear pump: involute geometry, contact ratio, undercut, sliding, flow and pulsation, after Husár (2016)."]),
    el("nav", { class: "jump", "aria-label": "Sections" },
      SECTIONS.map(({ id, text }) => el("a", { href: `#${id}` }, [text]))),
    createCopyLink(store),
  ]);
}

/** Re-renders results and checks from the store: at once, and at most once per animation frame (perFrame). */
function renderOnChange(store: Store, results: ResultsView, checks: ChecksView, inputError: HTMLElement): void {
  const render = (): void => {
    const r = evaluateDesign(store.get().params);
    inputError.hidden = r.ok;
    if (!r.ok) { inputError.textContent = r.inputErrors.map((i) => i.message).join("; "); return; }
    results.render(r);
    checks.render(r.checks);
  };
  const request = perFrame(render);
  let shown = store.get().params;
  store.subscribe(({ params }) => {
    if (params === shown) return; // e.g. a chart's sweep range changed: nothing here depends on it
    shown = params;
    request();
  });
  render();
}

export function mountPage(root: HTMLElement, store: Store, urlIssues: readonly UrlIssue[]): Page {
  const results = createResults();
  // A check's "Apply" sets its input like a preset does: form field and store together.
  const checks = createChecks((key, value) => {
    apply({ ...store.get().params, [key]: value });
    // The pressed button goes with its check; keyboard focus moves to the field it changed.
    form.element.querySelector<HTMLInputElement>(`input[name="${key}"]`)?.focus();
  });
  const inputError = el("p", { class: "input-error", role: "alert" });
  const resultsSection = section("results", "Results", [inputError, results.element]);
  const checksSection = section("checks", "Checks", [checks.element]);
  const stale = createStaleMarker([resultsSection, checksSection]);
  resultsSection.insertBefore(stale.note, inputError);
  const charts = el("section", { id: "charts", "aria-label": "Charts" });
  // The chart panel replaces its section's content when it mounts: its note stands above it.
  const staleCharts = createStaleMarker([charts], "these charts");
  const markStale = (): void => { const bad = form.invalidKeys(); stale.update(bad); staleCharts.update(bad); };
  const form = createForm(store.get().params, (key, value) => {
    if (value !== null) store.set({ ...store.get(), params: { ...store.get().params, [key]: value } });
    markStale();
  });
  function apply(p: Params): void {
    form.setValues(p);
    store.set({ ...store.get(), params: p });
    markStale();
  }
  const inputs = section("inputs", "Design", [createPresetBar(apply), form.element]);
  const outputs = el("div", { class: "outputs" }, [resultsSection, checksSection, staleCharts.note, charts, section("method", "Method", [createMethod()])]);
  root.replaceChildren(header(store), createNotice(urlIssues), el("div", { class: "layout" }, [inputs, outputs]));
  renderOnChange(store, results, checks, inputError);
  return { charts };
}
