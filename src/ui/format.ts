/**
 * A page's numbers as its reader reads them: the language's decimal mark, the reader's angle unit, and
 * the digits of each number's role (`src/i18n/precision.ts`). Every readout and formula formats through
 * the page context's `format`, never with a digit count of its own.
 */
import {
  DECIMALS,
  formatAngle,
  formatMagnitude,
  formatNumber,
  listSeparator,
  SIGNIFICANT,
  type AngleUnit,
  type DecimalsRole,
  type Lang,
  type SignificantRole,
} from '../i18n';
import { texColumn, texMatrix, texNumber } from './tex';
import { DEG } from '../math';

/** 'scientific': a tiny non-zero value as m × 10ⁿ rather than 0 (a norm of 10⁻²⁰⁰ is not 0). */
export type Small = 'zero' | 'scientific';

export interface Formats {
  readonly lang: Lang;
  readonly angleUnit: AngleUnit;
  /** The decimals of a role (a field or a slider that shows that role's numbers). */
  decimals(role: DecimalsRole): number;
  number(x: number, role: DecimalsRole, small?: Small): string;
  /** Significant figures: `1.2 × 10⁻⁸`, `0.0317`, `12.3`. */
  magnitude(x: number, role: SignificantRole): string;
  /** An angle given in degrees, in the reader's unit: `61.0°` or `1.065 rad`. */
  angle(deg: number, role?: DecimalsRole, small?: Small): string;
  /** An angle's number in the reader's unit, without its mark (a column or an axis says the unit): `61.0`, `1.065`. */
  angleNumber(deg: number, role?: DecimalsRole): string;
  /** `(0.8757, −0.4819, 0.0000)`; in French `(0,8757 ; −0,4819 ; 0,0000)`. */
  tuple(values: readonly number[], role: DecimalsRole, small?: Small): string;
  /** Angles in degrees as a tuple in the reader's unit: `(30.0°, 60.0°, 20.0°)`. */
  angles(deg: readonly number[], role?: DecimalsRole): string;
  tex(x: number, role: DecimalsRole, small?: Small): string;
  /** An angle given in degrees, in TeX in the reader's unit: `61.0^\\circ` or `1.065\\,\\mathrm{rad}`. */
  texAngle(deg: number, role?: DecimalsRole): string;
  texMatrix(rows: readonly (readonly number[])[], role: DecimalsRole): string;
  /**
   * The same formats with one role's decimals chosen by the state: where the numbers decide how many
   * digits keep a sentence true (the fewest at which t and R t read apart, d against 1/√2).
   */
  withDecimals(role: DecimalsRole, count: number): Formats;
  texColumn(values: readonly number[], role: DecimalsRole): string;
}

/** The formats of a language and an angle unit; the tables are arguments so that a test can change one role. */
export function formats(
  lang: Lang,
  angleUnit: AngleUnit,
  decimals: Readonly<Record<DecimalsRole, number>> = DECIMALS,
  significant: Readonly<Record<SignificantRole, number>> = SIGNIFICANT,
): Formats {
  const angle = (deg: number, role: DecimalsRole = 'angle', small?: Small) =>
    formatAngle(deg, lang, angleUnit, decimals[role], small);
  return {
    lang,
    angleUnit,
    decimals: (role) => decimals[role],
    number: (x, role, small) => formatNumber(x, lang, decimals[role], small),
    magnitude: (x, role) => formatMagnitude(x, lang, significant[role]),
    angle,
    angleNumber: (deg, role = 'angle') =>
      angleUnit === 'deg' ? formatNumber(deg, lang, decimals[role]) : formatNumber(deg * DEG, lang, decimals[role] + 2),
    tuple: (values, role, small) =>
      `(${values.map((x) => formatNumber(x, lang, decimals[role], small)).join(listSeparator(lang))})`,
    angles: (deg, role) => `(${deg.map((x) => angle(x, role)).join(listSeparator(lang))})`,
    tex: (x, role, small) => texNumber(x, lang, decimals[role], small),
    texAngle: (deg, role = 'angle') =>
      angleUnit === 'deg'
        ? `${texNumber(deg, lang, decimals[role])}^\\circ`
        : `${texNumber(deg * DEG, lang, decimals[role] + 2)}\\,\\mathrm{rad}`,
    texMatrix: (rows, role) => texMatrix(rows, lang, decimals[role]),
    withDecimals: (role, count) => formats(lang, angleUnit, { ...decimals, [role]: count }, significant),
    texColumn: (values, role) => texColumn(values, lang, decimals[role]),
  };
}
