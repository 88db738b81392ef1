import type { Curve } from "./traces.ts";
import type { Axis, Num } from "./types.ts";

/**
 * Specific sliding grows without bound as a contact end nears a tangent point
 * (ρ → 0). The axis is cut at this magnitude so the rest of the curves stay readable;
 * the hover still gives the true values.
 */
export const SLIDE_AXIS_LIMIT = 10;
/**
 * Points that must be on the chart (the design, the crossing of Fig. 10) widen the cut
 * up to this magnitude: a design near interference (paper N: ϑ = −45 at z₁ = 13) is
 * then still drawn where it is, with the curves around it.
 */
export const SLIDE_AXIS_KEEP = 100;
const PAD = 0.05;

/**
 * A fixed y range when some value exceeds SLIDE_AXIS_LIMIT, else autorange; the range
 * also takes in the `shown` values up to SLIDE_AXIS_KEEP.
 */
export function slideAxis(curves: readonly Curve[], shown: readonly Num[] = []): Axis {
  let lo = 0;
  let hi = 0;
  for (const c of curves) {
    for (const s of c.samples) {
      if (s.y === null) continue;
      lo = Math.min(lo, s.y);
      hi = Math.max(hi, s.y);
    }
  }
  if (lo >= -SLIDE_AXIS_LIMIT && hi <= SLIDE_AXIS_LIMIT) return {};
  let a = Math.max(lo, -SLIDE_AXIS_LIMIT);
  let b = Math.min(hi, SLIDE_AXIS_LIMIT);
  for (const v of shown) {
    if (v === null || !Number.isFinite(v) || Math.abs(v) > SLIDE_AXIS_KEEP) continue;
    a = Math.min(a, v);
    b = Math.max(b, v);
  }
  const pad = (b - a) * PAD;
  return { range: [a - pad, b + pad], autorange: false };
}
