import type { EulerConvention, IntrinsicConvention } from './types';
import { fail } from './fail';

/** The 12 axis sequences: 6 Tait-Bryan (three different axes), 6 proper Euler (first = last). */
export const TAIT_BRYAN = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const;
export const PROPER_EULER = ['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'] as const;
export const INTRINSIC_CONVENTIONS: readonly IntrinsicConvention[] = [...TAIT_BRYAN, ...PROPER_EULER];
/** All 24 conventions: intrinsic (upper case) then extrinsic (lower case). */
export const CONVENTIONS: readonly EulerConvention[] = [
  ...INTRINSIC_CONVENTIONS,
  ...INTRINSIC_CONVENTIONS.map((c) => c.toLowerCase() as EulerConvention),
];

/** What a convention means, decoded once. `axes[i]` is the axis index (0 = x) of `angles[i]`. */
export interface ConventionInfo {
  readonly convention: EulerConvention;
  readonly axes: readonly [number, number, number];
  readonly intrinsic: boolean;
  readonly properEuler: boolean;
  /**
   * For euler.fromQuat (Bernardes & Viollet), written for extrinsic sequences: the axes i, j, k of
   * the extrinsic twin (for proper Euler, k is the third axis, not i again) and the parity of (i, j, k).
   */
  readonly extrinsicAxes: readonly [number, number, number];
  readonly parity: 1 | -1;
  /**
   * For the closed forms (quat.fromEuler, mat3.fromEuler, euler.fromMat3), which read the rotation as the
   * intrinsic product `R(p0, α) R(p1, β) R(p2, γ)` (an extrinsic convention is its intrinsic twin reversed,
   * `α = angles[2]`, `γ = angles[0]`): `[p0, p1, p2]`, except that for proper Euler (p2 = p0) the third is the
   * axis that does not appear.
   */
  readonly productAxes: readonly [number, number, number];
  /** +1 when `e(p0) × e(p1) = e(third of productAxes)`, else −1. */
  readonly productParity: 1 | -1;
}

/** +1 for an even permutation (i, j, k) of (0, 1, 2), −1 for an odd one. */
function parityOf(i: number, j: number, k: number): 1 | -1 {
  return ((i - j) * (j - k) * (k - i)) / 2 === 1 ? 1 : -1;
}

const INFO: Readonly<Record<string, ConventionInfo | undefined>> = Object.fromEntries(
  CONVENTIONS.map((convention) => {
    const upper = convention.toUpperCase();
    const axes = [...upper].map((letter) => 'XYZ'.indexOf(letter)) as [number, number, number];
    const intrinsic = convention === upper,
      properEuler = axes[0] === axes[2];
    const i = axes[intrinsic ? 2 : 0],
      j = axes[1];
    const k = properEuler ? 3 - i - j : axes[intrinsic ? 0 : 2];
    const p0 = axes[intrinsic ? 0 : 2],
      p1 = axes[1];
    const p2 = properEuler ? 3 - p0 - p1 : axes[intrinsic ? 2 : 0];
    const info: ConventionInfo = {
      convention,
      axes,
      intrinsic,
      properEuler,
      extrinsicAxes: [i, j, k],
      parity: parityOf(i, j, k),
      productAxes: [p0, p1, p2],
      productParity: parityOf(p0, p1, p2),
    };
    return [convention, info];
  }),
);

/** The table entry of s, if s is a convention ('constructor' and other inherited names are not). */
function lookup(s: string): ConventionInfo | undefined {
  const info = INFO[s];
  return info !== undefined && info.convention === s ? info : undefined;
}

/**
 * Checks that `s` is one of the 24 conventions and returns it typed.
 * @throws RangeError listing the valid conventions.
 */
export function parseConvention(s: string): EulerConvention {
  if (typeof s === 'string' && lookup(s) !== undefined) return s as EulerConvention;
  const shown = typeof s === 'string' ? `'${s.slice(0, 20)}'` : String(s);
  return fail(
    `Unknown Euler convention ${shown}. Expected three axis letters, all upper case (intrinsic, ` +
      `rotating axes) or all lower case (extrinsic, fixed axes), no letter twice in a row: ` +
      `${CONVENTIONS.join(', ')}.`,
  );
}

/**
 * The decoded convention (axes, intrinsic or not, proper Euler or not).
 * @throws RangeError for anything else than the 24 conventions.
 */
export function conventionInfo(convention: string): ConventionInfo {
  return lookup(convention) ?? lookup(parseConvention(convention))!;
}
