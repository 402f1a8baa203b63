/**
 * The numbers of a statement or a solution in TeX, as a student copies them: at most 4 decimals
 * (within the 10⁻³ tolerance once propagated), trailing zeros dropped (3, −0.5, 0.6667), a decimal
 * comma in French. Shared by every exercise's text.
 */
import type { Lang } from '../../../i18n';
import { formats } from '../../../ui/format';

/** A number: `tn(2/3)` is 0.6667, `tn(3)` is 3. */
export function tn(x: number, lang: Lang): string {
  const s = formats(lang, 'deg').tex(x, 'entryFull');
  return s.includes('.') || s.includes('{,}') ? s.replace(/(\.|\{,\})?0+$/, '') : s;
}

/** A matrix from its rows. */
export function tm(rows: readonly (readonly number[])[], lang: Lang): string {
  return `\\begin{pmatrix}${rows.map((r) => r.map((x) => tn(x, lang)).join(' & ')).join(' \\\\ ')}\\end{pmatrix}`;
}

/** A row-major matrix of 9 or 16 numbers. */
export function tmFlat(values: readonly number[], lang: Lang): string {
  const n = Math.round(Math.sqrt(values.length));
  return tm(
    Array.from({ length: n }, (_, i) => values.slice(i * n, i * n + n)),
    lang,
  );
}

/** A column vector (a point, a translation). */
export function tc(values: readonly number[], lang: Lang): string {
  return tm(
    values.map((x) => [x]),
    lang,
  );
}

/**
 * A tuple, as a quaternion (x, y, z, w) or a point is written inline: (0.5, −0.5, 0, 0.7071) / (0,5 ; −0,5 ; 0 ;
 * 0,7071).
 */
export function tt(values: readonly number[], lang: Lang): string {
  return `(${values.map((x) => tn(x, lang)).join(lang === 'fr' ? ' ;\\ ' : ',\\ ')})`;
}

/** An angle in degrees: 30°. */
export function tdeg(deg: number, lang: Lang): string {
  return `${tn(deg, lang)}^\\circ`;
}
