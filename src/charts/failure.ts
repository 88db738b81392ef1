import { EPS_ALPHA_MIN } from "../model/limits.ts";
import { fmt } from "../model/format.ts";
import type { DesignCore, GearResult } from "../model/types.ts";

/** Reasons a swept point is drawn as a gap (SPEC "Figures"): the geometry fails there. */
function gearFailure(g: GearResult, k: 1 | 2): string | null {
  const sub = k === 1 ? "₁" : "₂";
  if (g.df <= 0) return `root diameter df${sub} = ${fmt(g.df)} mm ≤ 0: gear ${k} cannot exist`;
  if (g.rhoA === null) return `tip circle of gear ${k} inside its base circle: no involute`;
  if (g.sa !== null && g.sa <= 0) return `pointed tip: sa${sub} = ${fmt(g.sa)} mm ≤ 0`;
  return null;
}

/**
 * Why the geometry of a swept point fails, or null when it is buildable.
 * @param allowLowContact when true, 0 < εα < 1 is not a failure (Figure 7 plots εα
 *   itself against the line εα = 1, so a value below 1 is the information, not a gap);
 *   εα ≤ 0 always is: the tip circles then do not reach each other on the line of
 *   action, and there is no contact at all.
 */
export function geometryFailure(core: DesignCore, allowLowContact = false): string | null {
  if (core.alphaW === null) return `αw not solvable: inv αw = ${fmt(core.invAlphaW)} ≤ 0`;
  const g = gearFailure(core.gear1, 1) ?? gearFailure(core.gear2, 2);
  if (g !== null) return g;
  if (core.epsAlpha === null) return "εα not computable";
  if (core.epsAlpha <= 0) {
    return `εα = ${fmt(core.epsAlpha)} ≤ 0: the tip circles do not overlap on the line of action (no contact)`;
  }
  if (!allowLowContact && core.epsAlpha < EPS_ALPHA_MIN) {
    return `εα = ${fmt(core.epsAlpha)} < 1: meshing not continuous`;
  }
  return null;
}

/** Why the specific sliding at A (gear 1 root) or B (gear 2 root) is undefined. */
export function slidingFailure(core: DesignCore, at: "A" | "B"): string {
  const s = core.sliding;
  const rho1 = at === "A" ? s.rho1A : s.rho1B;
  const rho2 = at === "A" ? s.rho2A : s.rho2B;
  if (rho1 === null || rho2 === null) return "contact path not computable";
  const [k, rho] = rho1 <= 0 ? [1, rho1] : [2, rho2];
  const sub = k === 1 ? "₁" : "₂";
  return `ρ${sub} at ${at} = ${fmt(rho)} mm ≤ 0: contact beyond the tangent point N${sub} (interference)`;
}

/** Why the flow is undefined at a buildable point. */
export const NO_DELIVERY = "no delivery: the tips do not reach beyond the pitch circles";
