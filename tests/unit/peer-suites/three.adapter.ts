/**
 * three.js → our math. `Matrix4.elements` are column-major, `Matrix4.set(n11, n12, …)` takes its
 * arguments row by row; `Euler(x, y, z, order)` gives the angle about each axis whatever the order, and its
 * orders are intrinsic ('XYZ' = Rx·Ry·Rz, our 'XYZ'); `Quaternion(x, y, z, w)` is our `[x, y, z, w]`.
 */
import { euler, mat4, type EulerConvention, type Mat4, type Vec3 } from '../../../src/math';

export type ThreeOrder = 'XYZ' | 'YXZ' | 'ZXY' | 'ZYX' | 'YZX' | 'XZY';
export const ORDERS: readonly ThreeOrder[] = ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'];

/** `new Euler(x, y, z, order)` → our angles in the order of the convention's letters. */
export function fromEuler(
  x: number,
  y: number,
  z: number,
  order: ThreeOrder,
): { angles: Vec3; convention: EulerConvention } {
  const perAxis = { X: x, Y: y, Z: z };
  return {
    angles: order.split('').map((axis) => perAxis[axis as 'X']) as unknown as Vec3,
    convention: euler.parseConvention(order),
  };
}

/** Our angles in convention `order` → three.js's per-axis `[x, y, z]`. */
export function toPerAxis(angles: Vec3, order: ThreeOrder): Vec3 {
  const out = [0, 0, 0];
  order.split('').forEach((axis, i) => {
    out['XYZ'.indexOf(axis)] = angles[i]!;
  });
  return out as unknown as Vec3;
}

/** `new Matrix4().set(n11, n12, …, n44)`: the arguments row by row. */
export const fromSet = (...n: readonly number[]): Mat4 =>
  mat4.fromRows([0, 1, 2, 3].map((r) => n.slice(4 * r, 4 * r + 4)));

/** `Matrix4.elements` (column-major) of our matrix. */
export const elements = (m: Mat4): number[] => Array.from(mat4.toColumnMajor(m));
