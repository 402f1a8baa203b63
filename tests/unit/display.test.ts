/** Which display a page shows (src/ui/display.ts): the URL's, else the remembered one outside an embed, else normal. */
import { describe, expect, it } from 'vitest';
import { DISPLAY_KEY, rememberDisplay, rememberedDisplay, shownDisplay, type DisplayStore } from '../../src/ui/display';
import { stateUrl, type Presentation } from '../../src/ui/page';

/** A store in memory; `blocked` throws on every call, as a sandboxed frame's storage does. */
function memoryStore(blocked = false): DisplayStore & { items: Map<string, string> } {
  const items = new Map<string, string>();
  const guard = () => {
    if (blocked) throw new DOMException('blocked', 'SecurityError');
  };
  return {
    items,
    getItem: (key) => (guard(), items.get(key) ?? null),
    setItem: (key, value) => void (guard(), items.set(key, value)),
  };
}

describe('shownDisplay: the URL wins, a page of its own follows the remembered choice, an embed its URL only', () => {
  it.each([
    // asked, remembered, embed → shown
    [null, null, false, 'normal'],
    [null, 'projector', false, 'projector'],
    [null, 'normal', false, 'normal'],
    ['normal', 'projector', false, 'normal'],
    ['projector', 'normal', false, 'projector'],
    ['projector', null, false, 'projector'],
    [null, 'projector', true, 'normal'],
    ['projector', null, true, 'projector'],
    ['normal', 'projector', true, 'normal'],
    // a typo in the URL counts as not said (the page names it in a notice), a foreign stored value as none
    ['Projector', 'projector', false, 'projector'],
    ['big', null, false, 'normal'],
    [null, 'huge', false, 'normal'],
    ['', 'projector', true, 'normal'],
  ] as const)('asked %j, remembered %j, embed %j: %s', (asked, remembered, embed, shown) => {
    expect(shownDisplay(asked, remembered, embed)).toBe(shown);
  });
});

describe('the remembered choice: kept under one key, never throwing', () => {
  it('reads back what the switch stored', () => {
    const store = memoryStore();
    expect(rememberedDisplay(store)).toBeNull();
    rememberDisplay('projector', store);
    expect(store.items.get(DISPLAY_KEY)).toBe('projector');
    expect(rememberedDisplay(store)).toBe('projector');
    rememberDisplay('normal', store);
    expect(rememberedDisplay(store)).toBe('normal');
  });
  it('a blocked or missing storage remembers nothing and says nothing', () => {
    expect(() => rememberDisplay('projector', memoryStore(true))).not.toThrow();
    expect(rememberedDisplay(memoryStore(true))).toBeNull();
    expect(rememberedDisplay(null)).toBeNull();
  });
});

describe('stateUrl keeps a display the URL named, even normal, so that a reload shows it over a remembered one', () => {
  const shown: Presentation = {
    lang: 'en',
    embed: false,
    angleUnit: 'deg',
    compact: false,
    display: 'normal',
    focus: null,
  };
  const params = new URLSearchParams('t=0.5');
  it.each([
    [{}, 'https://x/p/?t=0.5&lang=en'],
    [{ displayAsked: true }, 'https://x/p/?t=0.5&lang=en&display=normal'],
    [{ display: 'projector' }, 'https://x/p/?t=0.5&lang=en&display=projector'],
    [{ display: 'projector', displayAsked: true }, 'https://x/p/?t=0.5&lang=en&display=projector'],
  ] as const)('%j', (change, url) => {
    expect(stateUrl('https://x/p/', params, { ...shown, ...change })).toBe(url);
  });
});
