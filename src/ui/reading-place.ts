/**
 * A reload or Back comes back to the card the reader was reading, at the same height in the window. The browser
 * restores the scroll offset before the formulas are typeset and the cards below the first screen updated (issue 24:
 * both come after the first frame), so the offset alone lands 100–400 px off: the page saves the card nearest the
 * top of the window when it is left, and once the formulas have their height puts that card back where it was,
 * unless the reader has moved meanwhile.
 */
import { formulasSettled, SETTLE_MS } from './formula';

interface Place {
  readonly card: string;
  /** The card's top, in px from the window's top. */
  readonly topPx: number;
}

const storageKey = () => `rotations:place:${location.pathname}${location.search}`;

/** A card's box on screen (a card laid out with `display: contents` has no box of its own: its first child's). */
function boxOf(el: HTMLElement): DOMRect | null {
  const box = getComputedStyle(el).display === 'contents' ? el.firstElementChild : el;
  return box ? box.getBoundingClientRect() : null;
}

/** The first card whose bottom is in the window, but not one that sticks there (the 3D view's stage). */
function placeNow(demo: HTMLElement): Place | null {
  if (window.scrollY < 1) return null;
  for (const el of demo.querySelectorAll<HTMLElement>('[data-card]')) {
    if (el.contains(document.querySelector('.viewport')) && getComputedStyle(el).position === 'sticky') continue;
    const box = boxOf(el);
    if (box && box.bottom > 0) return { card: el.dataset.card!, topPx: box.top };
  }
  return null;
}

function savedPlace(): Place | null {
  try {
    const value: unknown = JSON.parse(sessionStorage.getItem(storageKey()) ?? 'null');
    if (typeof value !== 'object' || value === null) return null;
    const { card, topPx } = value as Record<string, unknown>;
    return typeof card === 'string' && typeof topPx === 'number' && Number.isFinite(topPx) ? { card, topPx } : null;
  } catch {
    return null; // no storage (a private window, a sandboxed frame), or not ours
  }
}

export function keepReadingPlace(demo: HTMLElement): void {
  window.addEventListener('pagehide', () => {
    try {
      const place = placeNow(demo);
      if (place) sessionStorage.setItem(storageKey(), JSON.stringify(place));
      else sessionStorage.removeItem(storageKey());
    } catch {
      // no storage: the browser's own restoring is all there is
    }
  });
  const navigation = performance.getEntriesByType?.('navigation')[0] as PerformanceNavigationTiming | undefined;
  if (navigation?.type !== 'reload' && navigation?.type !== 'back_forward') return;
  const place = savedPlace();
  if (place === null) return;
  let moved = false;
  for (const type of ['wheel', 'touchstart', 'keydown', 'pointerdown'])
    window.addEventListener(type, () => (moved = true), { once: true, passive: true });
  void formulasSettled(SETTLE_MS).then(() =>
    requestAnimationFrame(() => {
      const card = [...demo.querySelectorAll<HTMLElement>('[data-card]')].find((el) => el.dataset.card === place.card);
      const box = card && boxOf(card);
      if (!moved && box) window.scrollBy({ top: box.top - place.topPx, behavior: 'instant' });
    }),
  );
}
