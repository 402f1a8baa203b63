/**
 * The normals page's numbers as its cards write them: digits by role (src/i18n/precision.ts), '—' for an
 * angle that does not exist (a vanished vector), an angle said to be below 90° with the decimals derive
 * chose to keep it so, and the page's own TeX tuple.
 */
import type { Formats, Small } from '../../ui/format';
import { mat3, type Mat3 } from '../../math';
import { ANGLE_DIGITS, type Derived } from './state';

export interface Readings {
  readonly format: Formats;
  /** An angle between two directions (degrees), with its role's decimals or more; '—' when one vanished. */
  angle(deg: number, decimals?: number): string;
  /** n′ · t′ and the products that should be 0: below ZERO_COS shown as 0 (and called 0). */
  cosine(x: number): string;
  /** An angle said to be below 90°, with the decimals derive chose to keep it so (null: “< 90.00°”). */
  below90(deg: number, decimals: number | null): string;
  /** The largest error between the two normals, as below90 writes it; '—' when there is none. */
  maxError(d: Derived): string;
  det(d: Derived): string;
  /** s of M = s Q when M is similar; '' otherwise. */
  uniformScale(d: Derived): string;
  /** A 3×3 as TeX, entries to their role. */
  texMatrix(m: Mat3): string;
  /** A vector as a TeX tuple `(a,\ b,\ c)` (`;\ ` in French). */
  texTuple(v: readonly number[], small?: Small): string;
}

export function readings(format: Formats): Readings {
  const angle = (deg: number, decimals: number = ANGLE_DIGITS) =>
    Number.isNaN(deg) ? '—' : format.withDecimals('angleFine', decimals).angle(deg, 'angleFine');
  const below90 = (deg: number, decimals: number | null) =>
    decimals === null ? `< ${angle(90)}` : angle(deg, decimals);
  return {
    format,
    angle,
    cosine: (x) => format.number(x, 'dot'),
    below90,
    maxError: (d) => (d.maxError ? below90(d.maxError.deg, d.claims.maxErrorDigits) : '—'),
    det: (d) => format.number(d.det, 'detFull', 'scientific'),
    uniformScale: (d) => (d.uniformScale === null ? '' : format.magnitude(d.uniformScale, 'scaleFactor')),
    texMatrix: (m) => format.texMatrix(mat3.toRows(m), 'entry'),
    texTuple: (v, small = 'zero') =>
      `(${v.map((x) => format.tex(x, 'entry', small)).join(format.lang === 'fr' ? ';\\ ' : ',\\ ')})`,
  };
}
