/**
 * `?focus=<card id>`: the card a link is about (a slide's subject). runPage marks it (`aria-current`, an outline in
 * styles.css), keeps it in a compact embed even if it is secondary, and scrolls it into the window once the page is
 * laid out. A focus naming no card is reported with the ids the page has.
 */
import { formulasSettled, SETTLE_MS } from './formula';
import type { Ignored } from './page';

/** The ids of the cards laid out in the demo (layOut marks each, a group's parts too), in the document's order. */
const cardIds = (demo: HTMLElement): string[] =>
  [...demo.querySelectorAll<HTMLElement>('[data-card]')].map((el) => el.dataset.card!);

/** What stays over the top of the window as the page scrolls (the 3D view on a phone): the card goes below it. */
function coveredAtTop(card: HTMLElement): number {
  const sticky = [...document.querySelectorAll<HTMLElement>('.demo .viewport')].filter(
    (el) => getComputedStyle(el).position === 'sticky' && !el.contains(card) && !card.contains(el),
  );
  return Math.max(0, ...sticky.map((el) => el.getBoundingClientRect().height));
}

/**
 * Scrolls the window (never a host's: scrollIntoView would scroll the deck around an embed) to the card, once the
 * formulas above it have their height (KaTeX typesets after the first frame); at once in reduced motion.
 */
function scrollToCard(card: HTMLElement): void {
  const scroll = () => {
    const margin = parseFloat(getComputedStyle(card).scrollMarginTop) || 0;
    const top = card.getBoundingClientRect().top + window.scrollY - coveredAtTop(card) - margin;
    const reduced = window.matchMedia('(prefers-reduced-motion: reduce)').matches;
    window.scrollTo({ top: Math.max(0, top), behavior: reduced ? 'instant' : 'smooth' });
  };
  // the formulas' renders were asked for before this (the cards' first update); those out of sight are typeset in
  // idle time, so the window goes there once none is pending (within SETTLE_MS: a slow machine still gets there)
  void formulasSettled(SETTLE_MS).then(() => requestAnimationFrame(scroll));
}

/**
 * Marks and shows the focused card; null when it is there, else why the parameter is ignored (the page's ids, so that
 * a lecturer sees which one was meant).
 */
export function focusCard(demo: HTMLElement, id: string, compact: boolean): Ignored | null {
  const card = [...demo.querySelectorAll<HTMLElement>('[data-card]')].find((el) => el.dataset.card === id);
  if (!card) {
    const ids = cardIds(demo).join(', '); // ids as typed in a URL, in either language
    return { name: 'focus', reason: { key: 'reason.noCard', vars: { id: id.slice(0, 40), ids } } };
  }
  card.setAttribute('aria-current', 'true');
  // a compact embed hides what is secondary: not the card the slide is about, nor what holds it
  if (compact)
    for (let el: HTMLElement | null = card; el && el !== demo; el = el.parentElement) el.classList.remove('secondary');
  scrollToCard(card);
  return null;
}
