/**
 * gl-matrix → our math. Its mat3 and mat4 are column-major arrays; its quaternions are `[x, y, z, w]`
 * (ours); `quat.fromEuler(out, x, y, z, order = 'zyx')` takes degrees per axis and an intrinsic order
 * ('xyz' = qx·qy·qz, our 'XYZ'); its specs compare with `toBeEqualish`, |Δ| < 1e-5 per entry.
 */
import { euler, mat3, mat4, type EulerConvention, type Mat3, type Mat4, type Vec3 } from '../../../src/math';

export const EQUALISH = 1e-5;

export const mat3FromGl = (a: readonly number[]): Mat3 =>
  mat3.fromRows([0, 1, 2].map((r) => [a[r]!, a[3 + r]!, a[6 + r]!]));
export const mat3ToGl = (m: Mat3): number[] => {
  const rows = mat3.toRows(m);
  return [0, 1, 2].flatMap((c) => rows.map((row) => row[c]!));
};
export const mat4FromGl = (a: readonly number[]): Mat4 => mat4.fromColumnMajor(a);
export const mat4ToGl = (m: Mat4): number[] => Array.from(mat4.toColumnMajor(m));

/** `quat.fromEuler(out, xDeg, yDeg, zDeg, order)` → our angles (radians, in the order's letters) and convention. */
export function fromEulerDeg(
  xDeg: number,
  yDeg: number,
  zDeg: number,
  order = 'zyx',
): { angles: Vec3; convention: EulerConvention } {
  const perAxis = { x: xDeg, y: yDeg, z: zDeg };
  const angles = order.split('').map((axis) => (perAxis[axis as 'x'] * Math.PI) / 180) as unknown as Vec3;
  return { angles, convention: euler.parseConvention(order.toUpperCase()) };
}
