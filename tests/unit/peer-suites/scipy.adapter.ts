/**
 * scipy.spatial.transform.Rotation → our math. scipy's quaternions are scalar-last `[x, y, z, w]` (as ours)
 * and `from_quat` normalizes them; its matrices are row-major (as ours); its sequences are 1 to 3 axis
 * letters, lower case extrinsic, upper case intrinsic (as ours); its tests give angles in degrees.
 */
import { euler, quat, type EulerConvention, type Quat, type Vec3 } from '../../../src/math';

export const radians = (deg: number): number => (deg * Math.PI) / 180;

/** `Rotation.from_quat(q)`: any non-zero quaternion, normalized. */
export const fromQuat = (q: readonly number[]): Quat => quat.normalize(q as unknown as Quat);

/**
 * A scipy sequence of 1 to 3 axes as one of our 24 conventions: the missing rotations are zero angles
 * ('z' → 'zxz' with [a, 0, 0], 'zx' → 'zxz' with [a, b, 0]), which are the identity.
 */
export function sequence(seq: string, anglesDeg: readonly number[]): { convention: EulerConvention; angles: Vec3 } {
  const next = (axis: string) => ({ x: 'y', y: 'z', z: 'x', X: 'Y', Y: 'Z', Z: 'X' })[axis as 'x']!;
  const full = seq.length === 1 ? seq + next(seq) + seq : seq.length === 2 ? seq + seq[0] : seq;
  const angles = [0, 1, 2].map((i) => radians(anglesDeg[i] ?? 0)) as unknown as Vec3;
  return { convention: euler.parseConvention(full), angles };
}

/**
 * scipy's `xp_assert_close(actual, desired, rtol, atol)`: `|a − d| ≤ atol + rtol |d|` entry by entry.
 * Returns the worst excess (≤ 0 when close); rtol defaults, as in scipy, to 4 √ε for float64.
 */
export function closeExcess(
  actual: readonly number[],
  desired: readonly number[],
  rtol = 4 * Math.sqrt(2 ** -52),
  atol = 0,
): number {
  if (actual.length !== desired.length) return Infinity;
  return Math.max(...desired.map((d, i) => Math.abs(actual[i]! - d) - atol - rtol * Math.abs(d)));
}
