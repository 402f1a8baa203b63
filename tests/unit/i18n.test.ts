import { describe, expect, it } from 'vitest';
import { en } from '../../src/i18n/en';
import { fr } from '../../src/i18n/fr';
import { detectLang, formatNumber, translator } from '../../src/i18n';

describe('i18n', () => {
  it('fr and en have the same keys, none empty, the same placeholders', () => {
    expect(Object.keys(fr).sort()).toEqual(Object.keys(en).sort());
    const holes = (s: string) => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
    for (const key of Object.keys(en) as (keyof typeof en)[]) {
      expect(fr[key].trim(), key).not.toBe('');
      expect(holes(fr[key]), key).toEqual(holes(en[key]));
    }
  });
  it('uses the lecture’s French terms', () => {
    const all = Object.values(fr).join(' ');
    for (const term of ['angles d’Euler', 'blocage de cardan', 'axe-angle', 'quaternion unitaire', 'matrice de rotation', 'intrinsèque', 'extrinsèque']) {
      expect(all.toLowerCase()).toContain(term.toLowerCase());
    }
  });
  it('?lang= wins, then the browser languages, then English', () => {
    expect(detectLang('fr', ['en-US'])).toBe('fr');
    expect(detectLang(null, ['fr-CA', 'en'])).toBe('fr');
    expect(detectLang('de', ['de-DE'])).toBe('en');
    expect(detectLang('<script>', [])).toBe('en');
  });
  it('fills placeholders as text and formats numbers per language', () => {
    expect(translator('en')('input.outOfRange', { value: '<b>', min: 0, max: 1 })).toBe('Out of range: <b>. Expected between 0 and 1.');
    expect(formatNumber(-0.5, 'fr', 2)).toBe('−0,50');
    expect(formatNumber(-0.00001, 'en', 2)).toBe('0.00');
  });
});
