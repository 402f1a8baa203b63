/**
 * Issue 24 (drags): while the reader drags in a 3D view (a pointer pressed on it, until it is released), the work that
 * can wait waits for the drag's end: the URL's write (and the host's message), the cards and the formulas out of
 * sight. Done every 150–250 ms of a drag, each took more than a frame from the moves on the 2-core machine
 * (history.replaceState alone 1–40 ms; the camera's matrices typeset again out of sight).
 */

export interface ViewDrags {
  /** Runs `work` now, or once the drag under way ends (work asked for twice meanwhile runs once). */
  after(work: () => void): void;
}

/** Whether a press lands in a 3D view. */
const inView = (target: EventTarget | null) => target instanceof Element && target.closest('.viewport') !== null;

/**
 * The drags seen by `target` (the window): a press that `isView` says is on a 3D view starts one, its release (or
 * the window losing the focus) ends it.
 */
export function viewDrags(target: EventTarget, isView: (target: EventTarget | null) => boolean = inView): ViewDrags {
  const held = new Set<number>();
  const waiting = new Set<() => void>();
  const flush = () => {
    const work = [...waiting];
    waiting.clear();
    for (const run of work) run();
  };
  target.addEventListener('pointerdown', (e) => isView(e.target) && held.add((e as PointerEvent).pointerId), true);
  const release = (e: Event) => {
    // in a task after the release's own handlers: a page's last change of the drag is written with the rest
    if (held.delete((e as PointerEvent).pointerId) && held.size === 0) setTimeout(flush);
  };
  target.addEventListener('pointerup', release, true);
  target.addEventListener('pointercancel', release, true);
  target.addEventListener('blur', () => {
    held.clear();
    flush();
  });
  return { after: (work) => (held.size === 0 ? work() : waiting.add(work)) };
}

const windowDrags = typeof window === 'undefined' ? null : viewDrags(window);

/** Runs `work` now, or once the reader's drag in a 3D view ends. */
export function afterViewDrag(work: () => void): void {
  if (windowDrags) windowDrags.after(work);
  else work();
}
