/** Marks output sections stale while any form field holds an invalid entry. */
import type { ParamKey } from "../model/params.ts";
import { el } from "./dom.ts";

export interface StaleMarker {
  /** The visible note, placed above what it marks. */
  readonly note: HTMLElement;
  update(invalid: readonly ParamKey[]): void;
}

/** @param what names the marked output in the note ("these results", "these charts"). */
export function createStaleMarker(sections: readonly HTMLElement[], what = "these results"): StaleMarker {
  const note = el("p", { class: "stale-note", role: "status" });
  note.hidden = true;
  return {
    note,
    update(bad) {
      for (const s of sections) {
        if (bad.length > 0) s.dataset.stale = "true";
        else delete s.dataset.stale;
      }
      note.textContent = bad.length === 0 ? ""
        : `Stale: ${what} are of the last valid design. Fix the marked field${bad.length === 1 ? "" : "s"}: ${bad.join(", ")}.`;
      note.hidden = bad.length === 0;
    },
  };
}
