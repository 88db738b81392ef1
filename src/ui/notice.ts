/** The notice naming what a link asked for but could not be used as given, and what is used instead (text only). */
import type { UrlIssue } from "../state/url.ts";
import { el } from "./dom.ts";

export function createNotice(issues: readonly UrlIssue[]): HTMLElement {
  const box = el("div", { class: "notice", role: "status", id: "url-notice" });
  if (issues.length === 0) {
    box.hidden = true;
    return box;
  }
  const close = el("button", { type: "button", class: "dismiss" }, ["Dismiss"]);
  close.addEventListener("click", () => { box.hidden = true; });
  box.append(
    el("p", {}, [`Some parameters of the link could not be used as given (${[...new Set(issues.map((i) => i.key))].join(", ")}):`]),
    el("ul", {}, issues.map((i) => el("li", { "data-key": i.key }, [i.message]))),
    close,
  );
  return box;
}
