/**
 * Wraps f so that asking for it runs it at once the first time within an animation
 * frame (an input's work is then done while the browser waits for the next frame, not
 * after it), and later asks within the same frame run it once, in the next frame.
 * So an edit costs no frame of delay, and a burst of edits at most one run a frame.
 */
export function perFrame(f: () => void): () => void {
  let ran = false;
  let deferred = 0;
  const ranNow = (): void => { ran = true; requestAnimationFrame(() => { ran = false; }); };
  return () => {
    if (!ran) { ranNow(); f(); return; }
    if (deferred === 0) deferred = requestAnimationFrame(() => { deferred = 0; ranNow(); f(); });
  };
}
