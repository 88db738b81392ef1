/**
 * Plotly's clipping of a scatter line far off its plot, so that a patched path is the
 * one Plotly draws. Plotly cuts every line at a box MAX_SCREENS_AWAY plot sizes around
 * the plot area and runs it along that box's edges while it is outside (the part in view
 * is the same line either way). This is its algorithm for linear lines drawn without
 * simplification (line.simplify: false, connectgaps: false), step for step: plotly.js
 * src/traces/scatter/line_points.js (MIT licence, © Plotly, Inc.), functions addPt,
 * getLinearEdgeIntersections, updateEdge, updateEdgesForReentry and getClosestCorner,
 * and Lib.segmentsIntersect. A browser test compares patched paths with Plotly's own.
 */

export type Pt = [number, number];

/** Plotly's scatter constant maxScreensAway. */
export const MAX_SCREENS_AWAY = 20;

/** Lib.segmentsIntersect: where segments 1–2 and 3–4 cross, or null. */
function segmentsIntersect(x1: number, y1: number, x2: number, y2: number, x3: number, y3: number, x4: number, y4: number): Pt | null {
  const a = x2 - x1;
  const b = x3 - x1;
  const c = x4 - x3;
  const d = y2 - y1;
  const e = y3 - y1;
  const f = y4 - y3;
  const det = a * f - c * d;
  if (det === 0) return null;
  const t = (b * f - c * e) / det;
  const u = (b * d - a * e) / det;
  if (u < 0 || u > 1 || t < 0 || t > 1) return null;
  return [x1 + a * t, y1 + d * t];
}

const dist = (p: Pt, q: Pt) => Math.sqrt((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2);

/**
 * One run of pixel points (no gaps) as Plotly draws it, for a plot area xLen × yLen px;
 * the run itself when every point is inside the box. Null where Plotly's own steps
 * would fail (no crossing found), so that the caller declines.
 */
export function clipRun(run: readonly Pt[], xLen: number, yLen: number): readonly Pt[] | null {
  const xEdge0 = -xLen * MAX_SCREENS_AWAY;
  const xEdge1 = xLen * (1 + MAX_SCREENS_AWAY);
  const yEdge0 = -yLen * MAX_SCREENS_AWAY;
  const yEdge1 = yLen * (1 + MAX_SCREENS_AWAY);
  const inside = (p: Pt) => p[0] >= xEdge0 && p[0] <= xEdge1 && p[1] >= yEdge0 && p[1] <= yEdge1;
  if (run.every(inside)) return run;
  if (!(xLen > 0 && yLen > 0)) return null;
  const edges = [
    [xEdge0, yEdge0, xEdge1, yEdge0], [xEdge1, yEdge0, xEdge1, yEdge1],
    [xEdge1, yEdge1, xEdge0, yEdge1], [xEdge0, yEdge1, xEdge0, yEdge0],
  ] as const;
  const pts: Pt[] = [];
  let pti = 0;
  let lastFarPt: Pt | null = null;
  let lastXEdge = 0;
  let lastYEdge = 0;
  const at = (k: number): Pt => pts[k] as Pt;

  const intersections = (p1: Pt, p2: Pt): Pt[] => {
    const out: Pt[] = [];
    for (const [ex0, ey0, ex1, ey1] of edges) {
      const hit = segmentsIntersect(p1[0], p1[1], p2[0], p2[1], ex0, ey0, ex1, ey1);
      const first = out[0];
      if (hit === null || (first !== undefined && Math.abs(hit[0] - first[0]) <= 1 && Math.abs(hit[1] - first[1]) <= 1)) continue;
      if (first !== undefined && dist(hit, p1) < dist(first, p1)) out.unshift(hit); else out.push(hit);
    }
    return out;
  };
  const updateEdge = (pt: Pt): void => {
    const [x, y] = pt;
    const xSame = x === at(pti - 1)[0];
    const ySame = y === at(pti - 1)[1];
    if (xSame && ySame) return;
    if (pti > 1) {
      const xSame2 = x === at(pti - 2)[0];
      const ySame2 = y === at(pti - 2)[1];
      if (xSame && (x === xEdge0 || x === xEdge1) && xSame2) {
        if (ySame2) pti--; else pts[pti - 1] = pt;
      } else if (ySame && (y === yEdge0 || y === yEdge1) && ySame2) {
        if (xSame2) pti--; else pts[pti - 1] = pt;
      } else pts[pti++] = pt;
    } else pts[pti++] = pt;
  };
  const reenter = (pt: Pt): void => {
    if (at(pti - 1)[0] !== pt[0] && at(pti - 1)[1] !== pt[1]) updateEdge([lastXEdge, lastYEdge]);
    updateEdge(pt);
    lastFarPt = null;
    lastXEdge = lastYEdge = 0;
  };
  const closestCorner = (p1: Pt, p2: Pt): Pt => {
    const dx = p2[0] - p1[0];
    const m = (p2[1] - p1[1]) / dx;
    const b = (p1[1] * p2[0] - p2[1] * p1[0]) / dx;
    return b > 0 ? [m > 0 ? xEdge0 : xEdge1, yEdge1] : [m > 0 ? xEdge1 : xEdge0, yEdge0];
  };
  /** addPt; false where a crossing Plotly expects is not found. */
  const addPt = (pt: Pt): boolean => {
    const xEdge = pt[0] < xEdge0 ? xEdge0 : pt[0] > xEdge1 ? xEdge1 : 0;
    const yEdge = pt[1] < yEdge0 ? yEdge0 : pt[1] > yEdge1 ? yEdge1 : 0;
    if (xEdge === 0 && yEdge === 0) {
      if (lastFarPt !== null) {
        const back = intersections(lastFarPt, pt)[0];
        if (back === undefined) return false;
        reenter(back);
      }
      pts[pti++] = pt;
      return true;
    }
    if (pti === 0) pts[pti++] = [xEdge || pt[0], yEdge || pt[1]];
    else if (lastFarPt !== null) {
      const both = intersections(lastFarPt, pt);
      if (both.length > 1) { reenter(both[0] as Pt); pts[pti++] = both[1] as Pt; }
    } else {
      const out = intersections(at(pti - 1), pt)[0];
      if (out === undefined) return false;
      pts[pti++] = out;
    }
    const lastPt = at(pti - 1);
    if (xEdge !== 0 && yEdge !== 0 && (lastPt[0] !== xEdge || lastPt[1] !== yEdge)) {
      if (lastFarPt !== null) {
        if (lastXEdge !== xEdge && lastYEdge !== yEdge) {
          if (lastXEdge !== 0 && lastYEdge !== 0) updateEdge(closestCorner(lastFarPt, pt));
          else updateEdge([lastXEdge || xEdge, lastYEdge || yEdge]);
        } else if (lastXEdge !== 0 && lastYEdge !== 0) updateEdge([lastXEdge, lastYEdge]);
      }
      updateEdge([xEdge, yEdge]);
    } else if (lastXEdge - xEdge !== 0 && lastYEdge - yEdge !== 0) {
      updateEdge([xEdge || lastXEdge, yEdge || lastYEdge]);
    }
    lastFarPt = pt;
    lastXEdge = xEdge;
    lastYEdge = yEdge;
    return true;
  };

  for (const p of run) if (!addPt(p)) return null;
  const far: Pt | null = lastFarPt;
  if (far !== null) updateEdge([lastXEdge || far[0], lastYEdge || far[1]]);
  return pts.slice(0, pti);
}
