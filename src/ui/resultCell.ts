/** One value cell of the results: formatted number, or "—" with the reason on hover/focus. */
import { el } from "./dom.ts";

export interface ResultCell {
  readonly td: HTMLTableCellElement;
  set(value: number | null | undefined, text: string, reason: () => string): void;
}

export function createResultCell(path: string): ResultCell {
  const whyId = `why-${path.replace(/\./g, "-")}`;
  const value = el("span", { class: "val", "data-result": path });
  const whyEl = el("span", { class: "why", id: whyId, role: "tooltip" });
  const td = el("td", { class: "num" }, [value, whyEl]);
  return {
    td,
    set(v, text, reason) {
      const missing = v === null || v === undefined || !Number.isFinite(v);
      // An unchanged cell is left alone: a text write dirties its layout even when equal.
      if (!missing && value.textContent === text && !value.hasAttribute("data-missing")) return;
      value.textContent = text;
      if (!missing) {
        value.removeAttribute("title");
        value.removeAttribute("tabindex");
        value.removeAttribute("aria-describedby");
        value.removeAttribute("data-missing");
        whyEl.textContent = "";
        return;
      }
      const why = reason();
      value.title = why;
      value.tabIndex = 0;
      value.setAttribute("aria-describedby", whyId);
      value.dataset.missing = "true";
      whyEl.textContent = why;
    },
  };
}
