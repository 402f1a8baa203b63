/**
 * A page is a list of cards. A card owns its elements (its inputs and its readouts together) and
 * follows the state through its own update; `runPage` lays the cards out and calls their updates
 * in order. No card reaches into another's elements: what one card's input changes, it changes in
 * the state, and every card reads the state.
 */
import { h, type Child } from '../dom';

export interface Card<S, D> {
  /**
   * Kebab-case, unique in its page, stable across versions: a link's `focus=` target and the element's
   * `data-card` attribute.
   */
  readonly id: string;
  readonly el: HTMLElement;
  /** Called after every state change (`previous` undefined the first time); a static card has none. */
  readonly update?: (state: S, derived: D, previous: S | undefined) => void;
  /** The cards it is made of (cardGroup): marked and reachable by `focus=` too, updated by it. */
  readonly parts?: readonly Card<S, D>[];
}

/**
 * How `runPage` lays a page out: the stage (its 3D view with the readouts under it), then the panels in
 * order, in a `.panels` column. A page without a stage (the exercises, the lecturer's kit) has its
 * cards straight in the demo.
 */
export interface PageCards<S, D> {
  /** Its id is `stage` on every page (a link's `focus=stage` is the 3D view wherever it is). */
  readonly stage?: Card<S, D>;
  readonly panels: readonly Card<S, D>[];
}

/**
 * One card made of several: they update together, in order (the stage's view and its readouts). Each part keeps its
 * own id, unique in the page: a link may focus a part (the stage's readout) as well as the whole.
 */
export function cardGroup<S, D>(id: string, el: HTMLElement, parts: readonly Card<S, D>[]): Card<S, D> {
  return {
    id,
    el,
    parts,
    update: (state, derived, previous) => {
      for (const part of parts) part.update?.(state, derived, previous);
    },
  };
}

/** A card's `<section>`, named by its `<h2>` heading for assistive technology (aria-labelledby), then its content. */
export function cardSection(className: string, headingId: string, heading: string, ...content: Child[]): HTMLElement {
  return h(
    'section',
    { class: className, 'aria-labelledby': headingId },
    h('h2', { id: headingId, text: heading }),
    ...content,
  );
}
