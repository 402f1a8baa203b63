/**
 * What the scenes draw differently on a projector (`?display=projector`: the body's class `projector`, set by
 * src/ui/page.ts before any card builds its scene): arrows and rods thicker, the world axes less pale, the plots'
 * lines heavier (src/ui/plot.ts). Read once, when an object is built: the display never changes under a page.
 */
const PROJECTOR_STROKE = 1.6;

export function projectorShown(): boolean {
  return typeof document !== 'undefined' && document.body?.classList.contains('projector') === true;
}

/** How much thicker than normal a line or an arrow is drawn: 1, or 1.6 on a projector. */
export function strokeScale(): number {
  return projectorShown() ? PROJECTOR_STROKE : 1;
}
