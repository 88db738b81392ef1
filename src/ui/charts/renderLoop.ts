import type { FigureKey } from "../../charts/types.ts";
import { oncePerFrame } from "../perFrame.ts";

export interface LoopSlot {
  readonly id: FigureKey;
  readonly element: HTMLElement;
  visible: boolean;
  /** The chart does not show the current design yet. */
  dirty: boolean;
  /** The chart shows it, but Plotly's own state (hover) is behind: see patch.ts. */
  stale: boolean;
  /** This edit needs a full Plotly redraw (a cheap pass declined it): cheap passes skip it. */
  slow: boolean;
  /** The painter cannot draw yet (Plotly not loaded): nothing is scheduled for it until invalidate. */
  blocked: boolean;
}

/**
 * Optional timing hook for scripts/bench-ui.mjs (set on window before load). Absent in
 * normal use, where the loop costs one property read per frame.
 */
export interface BenchHook {
  /** A chart was drawn at `at`; inFrame: in an animation frame (on screen after it), else before the next one. */
  drawn(id: FigureKey, at: number, inFrame: boolean): void;
  frameEnd(at: number): void;
  /** How a chart was updated: update.ts UpdateKind, "patch", or "reconcile" (Plotly catching up). */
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
  /** The slot's chart no longer shows the current design (something else redrew it). */
  redraw(slot: LoopSlot): void;
  /** Reconciles the slot at once if it is stale (before the user hovers or exports it). */
  reconcileNow(slot: LoopSlot): void;
  dispose(): void;
}

/** Visible slots first, each group in page order. */
const byVisibility = (slots: readonly LoopSlot[]) => [...slots.filter((s) => s.visible), ...slots.filter((s) => !s.visible)];

const wanted = (s: LoopSlot): boolean => s.dirty && !s.blocked;

/**
 * Coalesces changes into ≤ 1 render per animation frame. The first edit within a frame
 * makes the cheap updates (patches) of the visible charts in the input task, while the
 * browser waits for the frame, which then only paints; later edits are left to the frame.
 * Visible charts that need a full Plotly redraw come in the frame after the patches (as
 * many as fit the budget; never skipped twice in a row), off-screen ones when they scroll
 * in or in idle time. Stale charts are reconciled in idle time once the edits pause.
 */
class Loop implements RenderLoop {
  private frame = 0;
  private idle = 0;
  private quiet = 0;
  private lastEdit = 0;
  /** Patches were made in the input task since the last frame. */
  private early = false;
  /** The last frame left its slow draws for this one. */
  private slowSkipped = false;
  private inFrame = false;
  private readonly firstInFrame = oncePerFrame();
  private readonly io: IntersectionObserver;

  constructor(private readonly slots: readonly LoopSlot[], private readonly painter: Painter) {
    const byElement = new Map(slots.map((s) => [s.element, s]));
    this.io = new IntersectionObserver((entries) => {
      for (const e of entries) { const s = byElement.get(e.target as HTMLElement); if (s !== undefined) s.visible = e.isIntersecting; }
      this.schedule();
    }, { rootMargin: NEAR_VIEWPORT });
    for (const s of slots) this.io.observe(s.element);
  }

  invalidate(): void {
    this.lastEdit = performance.now();
    for (const s of this.slots) Object.assign(s, { dirty: true, slow: false, blocked: false });
    if (this.firstInFrame() && this.cheapPass()) this.early = true;
    this.schedule();
  }

  reconcileNow(s: LoopSlot): void { if (s.stale && !s.dirty) this.reconcile(s); }

  redraw(s: LoopSlot): void {
    Object.assign(s, { dirty: true, stale: false, slow: false, blocked: false });
    this.schedule();
  }

  dispose(): void {
    this.io.disconnect();
    cancelAnimationFrame(this.frame);
    if (this.idle !== 0) cancelIdle(this.idle);
    clearTimeout(this.quiet);
  }

  private tryDraw(s: LoopSlot, slow: boolean): boolean {
    const r = this.painter.draw(s, slow);
    if (r === "slow") s.slow = true;
    if (r === "skip") s.blocked = true;
    if (r !== "done") return false;
    s.dirty = false;
    window.__gpdBench?.drawn(s.id, performance.now(), this.inFrame);
    return true;
  }

  private reconcile(s: LoopSlot): void {
    this.painter.reconcile(s);
    s.stale = false;
    window.__gpdBench?.reconciled?.(s.id, performance.now());
  }

  /** Cheap updates (patches) of the visible dirty charts; true if it drew any. */
  private cheapPass(): boolean {
    let drew = false;
    for (const s of this.slots) if (s.visible && wanted(s) && !s.slow && this.tryDraw(s, false)) drew = true;
    return drew;
  }

  /** Full redraws of visible charts, the first always, more while within the budget. */
  private slowPass(): void {
    const t0 = performance.now();
    for (const s of this.slots) {
      if (!s.visible || !wanted(s)) continue;
      if (performance.now() - t0 > FRAME_BUDGET_MS) break;
      this.tryDraw(s, true);
    }
  }

  private readonly onFrame = (): void => {
    this.frame = 0;
    this.inFrame = true;
    const patched = this.cheapPass() || this.early;
    this.early = false;
    // Patches paint first; a full redraw waits one frame, but never two (a key held down).
    if (!patched || this.slowSkipped) { this.slowPass(); this.slowSkipped = false; } else this.slowSkipped = this.slots.some((s) => s.visible && wanted(s));
    this.inFrame = false;
    window.__gpdBench?.frameEnd(performance.now());
    this.schedule();
  };

  private readonly onIdle = (deadline: IdleDeadline): void => {
    this.idle = 0;
    const calm = performance.now() - this.lastEdit >= RECONCILE_QUIET_MS;
    for (const s of byVisibility(this.slots)) {
      if (this.frame !== 0 || deadline.timeRemaining() < IDLE_MIN_MS) break;
      if (wanted(s) && !s.visible) this.tryDraw(s, true);
      else if (s.stale && !s.dirty && calm) this.reconcile(s);
    }
    this.schedule();
  };

  private schedule(): void {
    if (this.slots.some((s) => wanted(s) && s.visible)) {
      if (this.frame === 0) this.frame = requestAnimationFrame(this.onFrame);
      return;
    }
    if (this.idle !== 0) return;
    if (this.slots.some(wanted)) { this.idle = whenIdle(this.onIdle); return; }
    if (!this.slots.some((s) => s.stale)) return;
    const wait = RECONCILE_QUIET_MS - (performance.now() - this.lastEdit);
    if (wait <= 0) this.idle = whenIdle(this.onIdle);
    else if (this.quiet === 0) this.quiet = window.setTimeout(() => { this.quiet = 0; this.schedule(); }, wait);
  }
}

export function createRenderLoop(slots: readonly LoopSlot[], painter: Painter): RenderLoop {
  return new Loop(slots, painter);
}
