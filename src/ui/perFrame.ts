/**
 * A gate that is open once per animation frame: the first call after a frame began
 * returns true (and closes it until the next frame), later calls return false.
 */
export function oncePerFrame(): () => boolean {
  let closed = false;
  return () => {
    if (closed) return false;
    closed = true;
    requestAnimationFrame(() => { closed = false; });
    return true;
  };
}

/**
 * Wraps f so that asking for it runs it at once the first time within an animation
 * frame (an input's work is then done while the browser waits for the next frame, not
 * after it), and later asks within the same frame run it once, in the next frame.
 * So an edit costs no frame of delay, and a burst of edits at most one run a frame.
 */
export function perFrame(f: () => void): () => void {
  const first = oncePerFrame();
  let deferred = 0;
  return () => {
    if (first()) { f(); return; }
    // In that frame the gate has reopened (its reset was requested first): close it, run.
    if (deferred === 0) deferred = requestAnimationFrame(() => { deferred = 0; first(); f(); });
  };
}
