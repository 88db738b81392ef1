import type { FigureKey } from "../../charts/types.ts";

export interface LoopSlot {
  readonly id: FigureKey;
  readonly element: HTMLElement;
  visible: boolean;
  /** The chart does not show the current design yet. */
  dirty: boolean;
  /** The chart shows it, but Plotly's own state (hover, PNG) is behind: see patch.ts. */
  stale: boolean;
}

/**
 * Optional timing hook for scripts/bench-ui.mjs (set on window before load). Absent in
 * normal use, where the loop costs one property read per frame.
 */
export interface BenchHook {
  /** A chart was drawn at `at`; inFrame: in an animation frame (on screen after it), else before the next one. */
  drawn(id: FigureKey, at: number, inFrame: boolean): void;
  frameEnd(at: number): void;
  /** How a chart was updated (update.ts UpdateKind, or "patch"). */
  update?(id: FigureKey, kind: string): void;
  /** Plotly's state of the chart caught up with what it shows. */
  reconciled?(id: FigureKey, at: number): void;
}

declare global {
  interface Window { __gpdBench?: BenchHook }
}

/**
 * What a draw did: "done" (the chart shows the current design), "slow" (declined: the
 * update needs a full Plotly redraw and `slow` was false), "skip" (cannot draw yet).
 */
export type DrawResult = "done" | "slow" | "skip";

export interface Painter {
  /** Brings the chart up to date; with slow false only if that is cheap (a patch). */
  draw(slot: LoopSlot, slow: boolean): DrawResult;
  /** Brings Plotly's state up to date with a stale chart. */
  reconcile(slot: LoopSlot): void;
}

/** Time a frame may spend on full redraws after its first one, ms (the first is always drawn). */
const FRAME_BUDGET_MS = 8;
/** Idle time left below which an idle callback stops drawing, ms. */
const IDLE_MIN_MS = 6;
/** Time one idle slice may take where requestIdleCallback is missing (room for one chart), ms. */
const IDLE_FALLBACK_MS = 20;
const IDLE_TIMEOUT_MS = 400;
/** Stale charts are reconciled once no edit came for this long (not between the frames of a drag), ms. */
const RECONCILE_QUIET_MS = 150;
/** Charts this close to the viewport count as visible. */
const NEAR_VIEWPORT = "300px 0px";

const hasIdle = typeof requestIdleCallback === "function";

/** A deadline for browsers without requestIdleCallback (Safari): IDLE_FALLBACK_MS from now. */
function fallbackDeadline(): IdleDeadline {
  const t0 = performance.now();
  return { didTimeout: false, timeRemaining: () => Math.max(0, IDLE_FALLBACK_MS - (performance.now() - t0)) };
}

/** requestIdleCallback where the browser has it, else a timer with a fixed budget. */
function whenIdle(cb: (d: IdleDeadline) => void): number {
  return hasIdle ? requestIdleCallback(cb, { timeout: IDLE_TIMEOUT_MS }) : window.setTimeout(() => cb(fallbackDeadline()), 0);
}

function cancelIdle(id: number): void {
  if (hasIdle) cancelIdleCallback(id);
  else clearTimeout(id);
}

export interface RenderLoop {
  invalidate(): void;
  /** Reconciles the slot at once if it is stale (before the user hovers or exports it). */
  reconcileNow(slot: LoopSlot): void;
  dispose(): void;
}

/** Visible slots first, each group in page order. */
const byVisibility = (slots: readonly LoopSlot[]) => [...slots.filter((s) => s.visible), ...slots.filter((s) => !s.visible)];

/**
 * Coalesces changes into ≤ 1 render per animation frame. A frame first makes every
 * cheap update (patches, visible charts first), and paints them; charts that need a
 * full Plotly redraw follow, visible ones in the next frames (as many as fit the
 * budget), off-screen ones when they scroll in or in idle time. Stale charts are
 * reconciled in idle time once the edits pause.
 */
export function createRenderLoop(slots: readonly LoopSlot[], painter: Painter): RenderLoop {
  let frame = 0;
  let idle = 0;
  let lastEdit = 0;
  let quiet = 0;
  /** An edit's cheap updates were made in the input task, before this frame: see invalidate. */
  let early = false;
  let earlyThisFrame = false;
  let inFrame = false;
  const tryDraw = (s: LoopSlot, slow: boolean): boolean => {
    if (painter.draw(s, slow) !== "done") return false;
    s.dirty = false;
    window.__gpdBench?.drawn(s.id, performance.now(), inFrame);
    return true;
  };
  const reconcile = (s: LoopSlot): void => {
    painter.reconcile(s);
    s.stale = false;
    window.__gpdBench?.reconciled?.(s.id, performance.now());
  };
  /** Cheap updates (patches) of the visible dirty charts; true if it drew any. */
  const cheapPass = (): boolean => {
    let drew = false;
    for (const s of slots) if (s.visible && s.dirty && tryDraw(s, false)) drew = true;
    return drew;
  };
  const onFrame = (): void => {
    frame = 0;
    inFrame = true;
    const cheap = cheapPass() || early;
    early = false;
    if (!cheap) {
      const t0 = performance.now();
      for (const s of slots) {
        if (!s.visible || !s.dirty) continue;
        if (performance.now() - t0 > FRAME_BUDGET_MS) break;
        tryDraw(s, true);
      }
    }
    inFrame = false;
    window.__gpdBench?.frameEnd(performance.now());
    schedule();
  };
  const onIdle = (deadline: IdleDeadline): void => {
    idle = 0;
    const calm = performance.now() - lastEdit >= RECONCILE_QUIET_MS;
    for (const s of byVisibility(slots)) {
      if (frame !== 0 || deadline.timeRemaining() < IDLE_MIN_MS) break;
      if (s.dirty && !s.visible) tryDraw(s, true);
      else if (s.stale && !s.dirty && calm) reconcile(s);
    }
    schedule();
  };
  function schedule(): void {
    if (slots.some((s) => s.dirty && s.visible)) {
      if (frame === 0) frame = requestAnimationFrame(onFrame);
      return;
    }
    if (idle !== 0) return;
    if (slots.some((s) => s.dirty)) { idle = whenIdle(onIdle); return; }
    if (!slots.some((s) => s.stale)) return;
    const wait = RECONCILE_QUIET_MS - (performance.now() - lastEdit);
    if (wait <= 0) idle = whenIdle(onIdle);
    else if (quiet === 0) quiet = window.setTimeout(() => { quiet = 0; schedule(); }, wait);
  }
  const byElement = new Map(slots.map((s) => [s.element, s]));
  const io = new IntersectionObserver((entries) => {
    for (const e of entries) { const s = byElement.get(e.target as HTMLElement); if (s !== undefined) s.visible = e.isIntersecting; }
    schedule();
  }, { rootMargin: NEAR_VIEWPORT });
  for (const s of slots) io.observe(s.element);
  return {
    invalidate() {
      lastEdit = performance.now();
      for (const s of slots) s.dirty = true;
      // The first edit within a frame patches the visible charts at once, while the
      // browser waits for the next frame (up to 16.7 ms at 60 Hz), so that frame only
      // paints; later edits before it are left to it (one update a frame).
      if (!earlyThisFrame) {
        earlyThisFrame = true;
        requestAnimationFrame(() => { earlyThisFrame = false; });
        if (cheapPass()) early = true;
      }
      schedule();
    },
    reconcileNow(s) { if (s.stale && !s.dirty) reconcile(s); },
    dispose() { io.disconnect(); cancelAnimationFrame(frame); if (idle !== 0) cancelIdle(idle); clearTimeout(quiet); },
  };
}
