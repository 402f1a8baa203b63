/**
 * Issue 24, item 2: the first frame is the picture and the cards on screen. A card away from the screen follows the
 * state in idle time (one pass per burst of changes, within IDLE_TIMEOUT_MS), or at once when it comes near the screen;
 * print and a card a link is about (`focus=`) never wait. Each card is given the state it last showed as `previous`,
 * so that what a card compares (a readout's change, a diff) stays right across the changes it skipped.
 */
import type { Card } from './card';
import { afterViewDrag } from './view-drag';

/** What the scheduler needs from the browser; `browserHooks` is the page's, a unit test passes its own. */
export interface ScheduleHooks {
  /** True when the card is on screen or near it (a hidden card is not). */
  near(el: HTMLElement): boolean;
  /** Calls `pass` once the page is idle (within a bound); returns nothing to cancel: a pass finds its own work. */
  idle(pass: () => void): void;
  /** Calls `seen(el)` whenever a watched card comes near the screen. */
  watch(els: readonly HTMLElement[], seen: (el: HTMLElement) => void): void;
  /** Calls `all()` before the page is printed (everything current on paper). */
  beforePrint(all: () => void): void;
}

/** A card's own: the state it last showed (undefined: never shown), and whether it is behind the page's state. */
interface Tracked<S, D> {
  readonly card: Card<S, D>;
  shown: { readonly state: S } | undefined;
  stale: boolean;
}

export interface CardSchedule<S, D> {
  /** A new state: the cards near the screen (and `eager` ones) updated now, the others in the next idle pass. */
  show(state: S, derived: D): void;
}

/**
 * The cards' updates, scheduled. `firstUpdate` runs a card's first update (runPage measures it); `eager`: a card
 * updated at once even when off screen (the one a link focuses).
 */
export function scheduleCards<S, D>(
  cards: readonly Card<S, D>[],
  hooks: ScheduleHooks,
  o: { eager?: (card: Card<S, D>) => boolean; firstUpdate?: (card: Card<S, D>, run: () => void) => void } = {},
): CardSchedule<S, D> {
  const tracked: Tracked<S, D>[] = cards.map((card) => ({ card, shown: undefined, stale: false }));
  let latest: { state: S; derived: D } | undefined;
  let passPending = false;
  const bring = (t: Tracked<S, D>) => {
    if (!latest || !t.stale) return;
    const { state, derived } = latest;
    const previous = t.shown?.state;
    const run = () => t.card.update?.(state, derived, previous);
    if (t.shown === undefined && o.firstUpdate) o.firstUpdate(t.card, run);
    else run();
    t.shown = { state };
    t.stale = false;
  };
  const pass = () => {
    passPending = false;
    for (const t of tracked) bring(t);
  };
  hooks.watch(
    cards.map((card) => card.el),
    (el) => {
      const t = tracked.find((x) => x.card.el === el);
      if (t) bring(t);
    },
  );
  hooks.beforePrint(pass);
  return {
    show(state, derived) {
      latest = { state, derived };
      // every card's nearness read before any is updated: one layout, not one per card
      const now = tracked.map((t) => o.eager?.(t.card) === true || hooks.near(t.card.el));
      let deferred = false;
      tracked.forEach((t, i) => {
        t.stale = true;
        if (now[i]) bring(t);
        else deferred = true;
      });
      if (deferred && !passPending) {
        passPending = true;
        hooks.idle(pass);
      }
    },
  };
}

/** Within this, a card off screen shows the current state (a screen reader, Ctrl+F, a test reading its text). */
const IDLE_TIMEOUT_MS = 250;
/** Near the screen: within one window's height above or below it, a card is updated with the ones on screen. */
const NEAR_MARGIN = '100% 0px';

/** Runs `work` once the page is idle, within `timeoutMs` (soon, where the browser has no idle callbacks). */
export function whenIdle(work: () => void, timeoutMs = IDLE_TIMEOUT_MS): void {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(work, { timeout: timeoutMs });
  else setTimeout(work, timeoutMs / 5);
}

/** Resolves once the frame being prepared has been painted: a rAF runs before the paint, its timeout after it. */
export const afterNextPaint = (): Promise<void> =>
  new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve)));

/**
 * The browser's: nearness read from an IntersectionObserver once it has reported, before that from the card's box
 * (the first show, before the first frame); idle time from requestIdleCallback (a timeout where there is none).
 */
export function browserHooks(): ScheduleHooks {
  const reported = new Map<Element, boolean>();
  return {
    near(el) {
      const known = reported.get(el);
      if (known !== undefined) return known;
      // the window itself: those just below it are reported near as soon as the first frame is drawn
      const box = el.getBoundingClientRect();
      return el.getClientRects().length > 0 && box.bottom >= 0 && box.top <= window.innerHeight;
    },
    idle: (pass) => whenIdle(() => afterViewDrag(pass)), // a drag in a 3D view is one burst: its end (view-drag.ts)
    watch(els, seen) {
      if (typeof IntersectionObserver === 'undefined') return; // near() then reads the boxes every time
      const observer = new IntersectionObserver(
        (entries) => {
          for (const entry of entries) {
            reported.set(entry.target, entry.isIntersecting);
            if (entry.isIntersecting) seen(entry.target as HTMLElement);
          }
        },
        { rootMargin: NEAR_MARGIN },
      );
      for (const el of els) observer.observe(el);
    },
    beforePrint(all) {
      window.addEventListener('beforeprint', all);
    },
  };
}
