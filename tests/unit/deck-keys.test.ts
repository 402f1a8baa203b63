/** Which key from which focused element goes to the deck (issue 23, item 1): the pure decision under forwardDeckKeys. */
import { describe, expect, it } from 'vitest';
import { deckMove, keyUser, type KeyPress, type KeyUser } from '../../src/ui/deck-keys';

const press = (key: string, mods: Partial<Omit<KeyPress, 'key'>> = {}): KeyPress => ({
  key,
  shiftKey: false,
  altKey: false,
  ctrlKey: false,
  metaKey: false,
  ...mods,
});
const USERS: readonly KeyUser[] = ['text', 'select', 'range', 'radio', 'view', 'button', 'none'];

describe('deckMove', () => {
  it('sends PageDown and PageUp (a presenter remote) to the deck whatever has the focus, even a control that took them', () => {
    for (const user of USERS)
      for (const handled of [false, true]) {
        expect(deckMove(press('PageDown'), user, handled)).toBe('next');
        expect(deckMove(press('PageUp'), user, handled)).toBe('prev');
      }
  });

  it('sends the arrows only from an element that does not use them', () => {
    const sent = (user: KeyUser) => [
      deckMove(press('ArrowRight'), user, false),
      deckMove(press('ArrowDown'), user, false),
      deckMove(press('ArrowLeft'), user, false),
      deckMove(press('ArrowUp'), user, false),
    ];
    for (const user of ['none', 'button'] as const) expect(sent(user)).toEqual(['next', 'next', 'prev', 'prev']);
    for (const user of ['text', 'select', 'range', 'radio', 'view'] as const)
      expect(sent(user)).toEqual([null, null, null, null]);
  });

  it('keeps a key a control of the page took (the ArcBall pad, the quaternion table, the 3D view orbiting)', () => {
    for (const key of ['ArrowRight', 'ArrowLeft', ' ', 'n', 'p'])
      expect(deckMove(press(key), 'button', true)).toBe(null);
  });

  it('sends Space (Shift+Space back) unless it is the control’s: a button’s or checkbox’s press, a radio’s pick, typing', () => {
    expect(deckMove(press(' '), 'none', false)).toBe('next');
    expect(deckMove(press(' ', { shiftKey: true }), 'none', false)).toBe('prev');
    expect(deckMove(press(' '), 'range', false)).toBe('next');
    expect(deckMove(press(' '), 'view', false)).toBe('next');
    for (const user of ['button', 'radio', 'select', 'text'] as const)
      expect(deckMove(press(' '), user, false)).toBe(null);
  });

  it('sends N and P, reveal.js’s next and previous, except into a text field or a select (whose letters pick)', () => {
    for (const user of ['none', 'button', 'range', 'radio', 'view'] as const) {
      expect(deckMove(press('n'), user, false)).toBe('next');
      expect(deckMove(press('N'), user, false)).toBe('next');
      expect(deckMove(press('p'), user, false)).toBe('prev');
    }
    for (const user of ['text', 'select'] as const) expect(deckMove(press('n'), user, false)).toBe(null);
  });

  it('leaves the browser’s and the system’s shortcuts alone, and every other key to the page', () => {
    for (const mods of [{ ctrlKey: true }, { altKey: true }, { metaKey: true }])
      for (const key of ['PageDown', 'ArrowRight', ' ', 'n'])
        expect(deckMove(press(key, mods), 'none', false)).toBe(null);
    expect(deckMove(press('ArrowRight', { shiftKey: true }), 'none', false)).toBe(null); // finer steps, a selection
    for (const key of ['Enter', 'Tab', 'Home', 'End', 'Escape', 'a', '+', 'b'])
      expect(deckMove(press(key), 'none', false)).toBe(null);
  });
});

describe('keyUser', () => {
  it('classifies what has the focus by its tag, type, role and editability', () => {
    expect(keyUser(null)).toBe('none');
    expect(keyUser({ tagName: 'INPUT', type: 'range' })).toBe('range');
    expect(keyUser({ tagName: 'INPUT', type: 'radio' })).toBe('radio');
    expect(keyUser({ tagName: 'INPUT', type: 'checkbox' })).toBe('button');
    for (const type of ['text', 'number', 'search', undefined])
      expect(keyUser({ tagName: 'INPUT', type })).toBe('text');
    expect(keyUser({ tagName: 'textarea' })).toBe('text');
    expect(keyUser({ tagName: 'SELECT' })).toBe('select');
    expect(keyUser({ tagName: 'CANVAS' })).toBe('view');
    expect(keyUser({ tagName: 'BUTTON' })).toBe('button');
    expect(keyUser({ tagName: 'SUMMARY' })).toBe('button');
    expect(keyUser({ tagName: 'A', href: true })).toBe('button');
    expect(keyUser({ tagName: 'A', href: false })).toBe('none');
    expect(keyUser({ tagName: 'MAIN' })).toBe('none');
    expect(keyUser({ tagName: 'DIV', editable: true })).toBe('text');
    expect(keyUser({ tagName: 'DIV', role: 'slider' })).toBe('range');
    expect(keyUser({ tagName: 'DIV', role: 'radiogroup' })).toBe('radio');
    expect(keyUser({ tagName: 'DIV', role: 'grid' })).toBe('radio');
    expect(keyUser({ tagName: 'DIV', role: 'textbox' })).toBe('text');
    expect(keyUser({ tagName: 'DIV', role: 'region' })).toBe('none');
  });
});
