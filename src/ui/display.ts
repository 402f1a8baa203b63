/**
 * `?display=`: how a page is shown — `normal`, or `projector` for a washed-out lecture-hall projector
 * (larger type, heavier lines and labels, high contrast, the 3D view across the window; styles.css's
 * `.projector` block, src/render/display.ts for the strokes). The header's switch remembers the
 * reader's choice in the browser; a URL that names a display wins over it. An embed shows what its
 * URL says and nothing else: the slide's author chose it for every screen the slide is shown on, and
 * a student's or a colleague's own choice (the site's storage, shared by every page that embeds it)
 * must not resize the slide under its author's feet.
 */

export const DISPLAYS = ['normal', 'projector'] as const;
export type Display = (typeof DISPLAYS)[number];

/** Where the header's switch keeps the reader's choice. */
export const DISPLAY_KEY = 'rotations:display';

const isDisplay = (value: string | null): value is Display => DISPLAYS.includes(value as Display);

/**
 * The display a page shows: the URL's (`asked`, when it is one), else in a page of its own the one remembered,
 * else normal. Anything else (a typo, a foreign stored value) counts as not said.
 */
export function shownDisplay(asked: string | null, remembered: string | null, embed: boolean): Display {
  if (isDisplay(asked)) return asked;
  if (!embed && isDisplay(remembered)) return remembered;
  return 'normal';
}

/** What a store needs of localStorage (tests pass their own). */
export type DisplayStore = Pick<Storage, 'getItem' | 'setItem'>;

function browserStore(): DisplayStore | null {
  try {
    return window.localStorage; // reading the property itself throws where storage is blocked
  } catch {
    return null;
  }
}

/** The reader's remembered choice, as stored (null: none, or no storage). Never throws. */
export function rememberedDisplay(store: DisplayStore | null = browserStore()): string | null {
  try {
    return store?.getItem(DISPLAY_KEY) ?? null;
  } catch {
    return null;
  }
}

/** Remembers the reader's choice (the header's switch); a blocked or full storage forgets it quietly. */
export function rememberDisplay(display: Display, store: DisplayStore | null = browserStore()): void {
  try {
    store?.setItem(DISPLAY_KEY, display);
  } catch {
    // a private window or a sandboxed frame: the URL's display= still shows it on this page
  }
}
