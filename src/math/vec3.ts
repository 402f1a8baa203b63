/**
 * 3D vectors `[x, y, z]` (column vectors, right-handed axes).
 * @module
 */
import type { Vec3 } from './types';
import { fail, isFiniteTuple, show } from './fail';
import { TINY_LENGTH, UPSCALE } from './subnormal-scaling';

/** `a + b`, component by component. */
export function add(a: Vec3, b: Vec3): Vec3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

/** `a − b`, component by component. */
export function sub(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

/** `s v`, each component times s. */
export function scale(v: Vec3, s: number): Vec3 {
  return [v[0] * s, v[1] * s, v[2] * s];
}

/** `a · b = ax bx + ay by + az bz` (`‖a‖ ‖b‖ cos` of their angle). */
export function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** `a × b = (ay bz − az by, az bx − ax bz, ax by − ay bx)` (right-handed: x × y = z). */
export function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** `‖v‖ = √(x² + y² + z²)`, without overflow or underflow for very large or small components. */
export function length(v: Vec3): number {
  const n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (n2 > 1e-290 && n2 < 1e290) return Math.sqrt(n2);
  return Math.hypot(v[0], v[1], v[2]);
}

/**
 * `v / ‖v‖`.
 * @throws RangeError for a zero or non-finite vector, which has no direction.
 */
export function normalize(v: Vec3, what = 'vector'): Vec3 {
  const n = isFiniteTuple(v, 3) ? length(v) : Number.NaN;
  if (!(n > 0) || !Number.isFinite(n)) {
    return fail(`The ${what} ${show(v)} has no direction: expected a finite, non-zero vector.`);
  }
  if (n < TINY_LENGTH) return normalize(scale(v, UPSCALE), what);
  return [v[0] / n, v[1] / n, v[2] / n];
}

/** `(1 − t) a + t b`, exact at t = 0 and t = 1. */
export function lerp(a: Vec3, b: Vec3, t: number): Vec3 {
  const s = 1 - t;
  return [s * a[0] + t * b[0], s * a[1] + t * b[1], s * a[2] + t * b[2]];
}

/** Any unit vector perpendicular to the unit vector a: a × (the basis axis least aligned with a). */
export function anyPerpendicular(a: Vec3): Vec3 {
  const ax = Math.abs(a[0]),
    ay = Math.abs(a[1]),
    az = Math.abs(a[2]);
  const e: Vec3 = ax <= ay && ax <= az ? [1, 0, 0] : ay <= az ? [0, 1, 0] : [0, 0, 1];
  return normalize(cross(a, e));
}
