/** The checks panel: every check of the result, errors before warnings. */
import type { ParamKey } from "../model/params.ts";
import type { Check } from "../model/types.ts";
import { el, replaceChildren, type Child } from "./dom.ts";
import { formatValue } from "./format.ts";

export interface ChecksView {
  readonly element: HTMLElement;
  render(checks: readonly Check[]): void;
}

const LEVEL_RANK = { error: 0, warning: 1 } as const;

/** Sets one input to a suggested value (form and store). */
export type ApplyFix = (key: ParamKey, value: number) => void;

function detail(term: string, value: Child, ...more: Child[]): HTMLElement[] {
  return [el("dt", {}, [term]), el("dd", {}, [value, ...more])];
}

function applyButton(c: Check, onApply: ApplyFix): Child[] {
  const to = c.apply;
  if (to === null) return [];
  const b = el("button", { type: "button", class: "apply-fix", "data-apply": to.key }, ["Apply"]);
  b.setAttribute("aria-label", `Apply: ${c.fix ?? ""}`);
  b.addEventListener("click", () => onApply(to.key, to.value));
  return [" ", b];
}

/** Tooth-count checks show whole numbers ("13", not "13.00"). */
const isTeeth = (c: Check): boolean => c.id.startsWith("fewTeeth");

function checkItem(c: Check, onApply: ApplyFix): HTMLElement {
  const badge = el("span", { class: `badge ${c.level}` }, [c.level === "error" ? "Error" : "Warning"]);
  const facts = el("dl", { class: "check-facts" }, [
    ...detail("Quantity", c.quantity),
    ...detail("Value", formatValue(c.value, isTeeth(c))),
    ...detail("Limit", formatValue(c.limit, isTeeth(c))),
    ...detail("Source", c.source),
    ...detail("Fix", c.fix ?? "no single change within the hard ranges clears it", ...applyButton(c, onApply)),
  ]);
  return el("li", { class: `check ${c.level}`, "data-check": c.id, "data-level": c.level },
    [el("p", { class: "check-message" }, [badge, " ", c.message]), facts]);
}

/** "2 errors, 3 warnings" or the all-clear. */
export function checksSummary(checks: readonly Check[]): string {
  const errors = checks.filter((c) => c.level === "error").length;
  const warnings = checks.length - errors;
  if (checks.length === 0) return "No problems found: every check passes.";
  const plural = (n: number, w: string): string => `${n} ${w}${n === 1 ? "" : "s"}`;
  return `${plural(errors, "error")}, ${plural(warnings, "warning")}`;
}

/** Everything a check item shows: equal keys, equal items. */
const itemKey = (c: Check): string =>
  [c.id, c.level, c.message, c.quantity, formatValue(c.value, isTeeth(c)), formatValue(c.limit, isTeeth(c)), c.source, c.fix, c.apply?.key, c.apply?.value].join("\u0000");

export function createChecks(onApply: ApplyFix): ChecksView {
  const summary = el("p", { class: "checks-summary", "aria-live": "polite" });
  const list = el("ul", { class: "checks-list" });
  const element = el("div", { class: "checks" }, [summary, list]);
  let shown: string | null = null;
  return {
    element,
    render(checks) {
      const sorted = [...checks].sort((a, b) => LEVEL_RANK[a.level] - LEVEL_RANK[b.level]);
      // Unchanged checks keep their DOM: no relayout per edit, no repeated live-region
      // announcement, and a focused Apply button stays focused.
      const key = sorted.map(itemKey).join("\n");
      if (key === shown) return;
      shown = key;
      summary.textContent = checksSummary(sorted);
      replaceChildren(list, sorted.map((c) => checkItem(c, onApply)));
    },
  };
}
