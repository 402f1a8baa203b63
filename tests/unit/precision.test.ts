/** One table of digits by role: the page context's formats follow it, in text and in TeX. */
import { describe, expect, it } from 'vitest';
import { DECIMALS, SIGNIFICANT, formatNumber, formatTuple } from '../../src/i18n';
import { formats } from '../../src/ui/format';
import { texNumber } from '../../src/ui/tex';

describe('precision by role', () => {
  it('formatNumber and texNumber default to the table (a tuple’s entries in full, a formula’s entries)', () => {
    expect(formatNumber(1 / 3, 'en')).toBe((1 / 3).toFixed(DECIMALS.entryFull));
    expect(formatTuple([1 / 3], 'en')).toBe(`(${(1 / 3).toFixed(DECIMALS.entryFull)})`);
    expect(texNumber(1 / 3, 'fr')).toBe((1 / 3).toFixed(DECIMALS.entry).replace('.', '{,}'));
  });

  it('every format of a role has that role’s decimals: text, tuple, angle (radians two more), TeX', () => {
    const f = formats('en', 'deg');
    expect(f.number(Math.PI, 't')).toBe(Math.PI.toFixed(DECIMALS.t));
    expect(f.tuple([1, 2], 'entry')).toBe(`(${(1).toFixed(DECIMALS.entry)}, ${(2).toFixed(DECIMALS.entry)})`);
    expect(f.angle(30)).toBe(`${(30).toFixed(DECIMALS.angle)}°`);
    expect(formats('en', 'rad').angle(180)).toBe(`${Math.PI.toFixed(DECIMALS.angle + 2)} rad`);
    expect(f.texMatrix([[1]], 'entry')).toBe(`\\begin{pmatrix}${(1).toFixed(DECIMALS.entry)}\\end{pmatrix}`);
    expect(f.magnitude(1.23456e-9, 'error')).toBe(`1.${'2345'.slice(0, SIGNIFICANT.error - 1)} × 10⁻⁹`);
  });

  it('changing one role’s decimals changes every number of that role, and no other', () => {
    const changed = formats('fr', 'deg', { ...DECIMALS, entry: 5 });
    const base = formats('fr', 'deg');
    expect(changed.number(0.5, 'entry')).toBe('0,50000');
    expect(changed.tex(0.5, 'entry')).toBe('0{,}50000');
    expect(changed.texColumn([0.5], 'entry')).toContain('0{,}50000');
    expect(changed.tuple([0.5, -0.25], 'entry')).toBe('(0,50000\u202f; −0,25000)');
    expect(changed.decimals('entry')).toBe(5);
    for (const role of Object.keys(DECIMALS) as (keyof typeof DECIMALS)[]) {
      if (role !== 'entry') expect(changed.number(0.123456789, role)).toBe(base.number(0.123456789, role));
    }
  });
});
