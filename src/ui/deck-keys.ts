/**
 * In a deck the presenter's keys are the deck's (issue 23, item 1): an embedded page (`embed=1` in an iframe) holds
 * the keyboard once it is clicked into, so it hands its parent the keys its focused control does not use. reveal.js
 * reads them through its own postMessage API (its `postMessage: true`, the default: a JSON *string*
 * `'{"method":"next"}'`, parsed and called as `Reveal.next()`); any other host gets
 * `{ type: 'rotations:key', page, key }`.
 */

export type DeckMove = 'next' | 'prev';

/** What the focused element does with the keys a deck moves by. */
export type KeyUser =
  /** a text field, a textarea, contenteditable: arrows, Space and letters are typing */
  | 'text'
  /** a select: arrows, Space and letters pick an option */
  | 'select'
  /** a range: arrows move it */
  | 'range'
  /** a radio group, a listbox, a grid: arrows move within it, Space picks */
  | 'radio'
  /** the 3D view's canvas: arrows orbit it (Escape gives them back) */
  | 'view'
  /** a button, a checkbox, a link, a summary: Space is theirs, the arrows are not */
  | 'button'
  /** the page itself, a card, a heading: nothing */
  | 'none';

/** Which keys each kind of focused element uses. */
const OWNS: Readonly<Record<KeyUser, { arrows: boolean; space: boolean; letters: boolean }>> = {
  text: { arrows: true, space: true, letters: true },
  select: { arrows: true, space: true, letters: true },
  range: { arrows: true, space: false, letters: false },
  radio: { arrows: true, space: true, letters: false },
  view: { arrows: true, space: false, letters: false },
  button: { arrows: false, space: true, letters: false },
  none: { arrows: false, space: false, letters: false },
};

/** The keys that move a deck, as reveal.js moves on them (N and P are its next and previous). */
const MOVES: Readonly<Record<string, DeckMove>> = {
  PageDown: 'next',
  PageUp: 'prev',
  ArrowRight: 'next',
  ArrowDown: 'next',
  ArrowLeft: 'prev',
  ArrowUp: 'prev',
  ' ': 'next',
  n: 'next',
  N: 'next',
  p: 'prev',
  P: 'prev',
};

/** What a presenter's remote sends: always the deck's, whatever has the focus. */
export const REMOTE_KEYS: ReadonlySet<string> = new Set(['PageDown', 'PageUp']);

export interface KeyPress {
  readonly key: string;
  readonly shiftKey: boolean;
  readonly altKey: boolean;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
}

/**
 * Where a key goes: the deck's move, or null (the page's, or nobody's). `handled`: a control of the page took it
 * already (called preventDefault: the 3D view's orbit, the ArcBall keyboard pad, the quaternion table's cells).
 */
export function deckMove(press: KeyPress, user: KeyUser, handled: boolean): DeckMove | null {
  const { key } = press;
  const move = MOVES[key];
  if (move === undefined || press.altKey || press.ctrlKey || press.metaKey) return null;
  if (REMOTE_KEYS.has(key)) return move;
  if (handled) return null;
  const owns = OWNS[user];
  if (key === ' ') return owns.space ? null : press.shiftKey ? 'prev' : 'next';
  if (key.startsWith('Arrow')) return owns.arrows || press.shiftKey ? null : move; // Shift+arrow: finer, or a selection
  return owns.letters ? null : move;
}

/** What an element is, as far as keys go: enough to classify it without a DOM (the unit tests build these). */
export interface FocusedElement {
  readonly tagName: string;
  /** an input's type */
  readonly type?: string;
  readonly role?: string | null;
  readonly editable?: boolean;
  /** a link with an href */
  readonly href?: boolean;
}

const BUTTON_INPUTS = new Set(['button', 'submit', 'reset', 'image', 'checkbox', 'color', 'file']);
const ROLES: Readonly<Record<string, KeyUser>> = {
  textbox: 'text',
  searchbox: 'text',
  combobox: 'select',
  slider: 'range',
  spinbutton: 'range',
  radio: 'radio',
  radiogroup: 'radio',
  listbox: 'radio',
  grid: 'radio',
  tablist: 'radio',
  tab: 'radio',
  menu: 'radio',
  tree: 'radio',
};

export function keyUser(el: FocusedElement | null): KeyUser {
  if (el === null) return 'none';
  if (el.editable) return 'text';
  const byRole = el.role ? ROLES[el.role] : undefined;
  if (byRole) return byRole;
  switch (el.tagName.toUpperCase()) {
    case 'INPUT': {
      const type = (el.type ?? 'text').toLowerCase();
      if (type === 'range') return 'range';
      if (type === 'radio') return 'radio';
      return BUTTON_INPUTS.has(type) ? 'button' : 'text';
    }
    case 'TEXTAREA':
      return 'text';
    case 'SELECT':
      return 'select';
    case 'CANVAS':
      return 'view';
    case 'BUTTON':
    case 'SUMMARY':
      return 'button';
    case 'A':
      return el.href ? 'button' : 'none';
    default:
      return 'none';
  }
}

const focusedElement = (el: Element | null): FocusedElement | null =>
  el === null
    ? null
    : {
        tagName: el.tagName,
        type: el instanceof HTMLInputElement ? el.type : undefined,
        role: el.getAttribute('role'),
        editable: el instanceof HTMLElement && el.isContentEditable,
        href: el.hasAttribute('href'),
      };

/**
 * Sends the presenter's keys to the parent (runPage calls it for `embed=1` in an iframe). PageUp and PageDown are
 * taken before any control sees them (a slider would jump, the angle field step by 100); the other keys once the
 * page's own handlers have had them. Escape on a control that keeps the arrows (the 3D view, a slider, the ArcBall
 * pad) gives the focus back to the demo, so the arrows go to the deck again; so does every key sent to the deck.
 */
export function forwardDeckKeys(demo: HTMLElement, pageId: string): void {
  const post = (e: KeyboardEvent, move: DeckMove) => {
    e.preventDefault();
    window.parent.postMessage(JSON.stringify({ method: move }), '*');
    window.parent.postMessage({ type: 'rotations:key', page: pageId, key: e.key }, '*');
    // the deck leaves this slide: a control keeping the focus would take the next arrows, unseen, off the deck
    if (document.activeElement !== demo) demo.focus({ preventScroll: true });
  };
  const focused = () =>
    keyUser(focusedElement(document.activeElement === document.body ? null : document.activeElement));
  window.addEventListener(
    'keydown',
    (e) => {
      if (!REMOTE_KEYS.has(e.key)) return;
      const move = deckMove(e, 'none', false);
      if (move === null) return;
      e.stopPropagation();
      post(e, move);
    },
    true,
  );
  window.addEventListener('keydown', (e) => {
    if (REMOTE_KEYS.has(e.key)) return;
    const user = focused();
    if (e.key === 'Escape' && user !== 'text' && user !== 'select' && document.activeElement !== demo) {
      demo.focus({ preventScroll: true });
      return;
    }
    const move = deckMove(e, user, e.defaultPrevented);
    if (move !== null) post(e, move);
  });
}
