/**
 * Numbers and matrices written as TeX for the formulas (pure: no DOM, unit-tested). In TeX math, `-` is set as a minus
 * sign.
 */
import { DECIMALS } from '../i18n/precision';

/**
 * A number for TeX: fixed decimals, a decimal comma `{,}` in French; with `small: 'scientific'`, a tiny non-zero value
 * as m × 10ⁿ, not 0.
 */
export function texNumber(
  x: number,
  lang: 'fr' | 'en',
  digits: number = DECIMALS.entry,
  small: 'zero' | 'scientific' = 'zero',
): string {
  if (small === 'scientific' && x !== 0 && Math.abs(x) < 0.5 * 10 ** -digits) {
    const [mantissa, exponent] = x.toExponential(2).split('e') as [string, string]; // as formatScientific: 9.999e−7 is 1.00 × 10⁻⁶
    return `${texNumber(Number(mantissa), lang, 2)}\\times 10^{${Number(exponent)}}`;
  }
  const r = Math.abs(x) < 0.5 * 10 ** -digits ? 0 : x;
  const s = r.toFixed(digits);
  return lang === 'fr' ? s.replace('.', '{,}') : s;
}

export function texMatrix(
  rows: readonly (readonly number[])[],
  lang: 'fr' | 'en',
  digits: number = DECIMALS.entry,
): string {
  return `\\begin{pmatrix}${rows.map((r) => r.map((x) => texNumber(x, lang, digits)).join(' & ')).join(' \\\\ ')}\\end{pmatrix}`;
}

/** A column vector (a point, a translation) as TeX. */
export function texColumn(values: readonly number[], lang: 'fr' | 'en', digits: number = DECIMALS.entry): string {
  return texMatrix(
    values.map((x) => [x]),
    lang,
    digits,
  );
}
