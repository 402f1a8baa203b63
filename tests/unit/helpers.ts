import fc from 'fast-check';
import { expect } from 'vitest';
import { mat3, quat, type Mat3, type Quat, type Vec3 } from '../../src/math';

export const RUNS = 1000;
// A fixed seed keeps CI deterministic; set FC_SEED to explore others (a failure prints its seed to replay).
fc.configureGlobal({ seed: Number(process.env.FC_SEED ?? 20261213) });

/** `fc.assert(fc.property(…))` with RUNS runs, typed like fc.property. */
export function property<Ts extends [unknown, ...unknown[]]>(
  ...args: [...arbitraries: { [K in keyof Ts]: fc.Arbitrary<Ts[K]> }, predicate: (...values: Ts) => boolean | void]
): void {
  fc.assert(fc.property(...args), { numRuns: RUNS });
}

/** The largest absolute difference between two nested arrays of numbers (Infinity if the shapes differ). */
export function maxDiff(a: unknown, b: unknown): number {
  if (typeof a === 'number' && typeof b === 'number') return a === b ? 0 : Math.abs(a - b);
  const isList = (x: unknown): x is ArrayLike<unknown> => Array.isArray(x) || ArrayBuffer.isView(x);
  if (!isList(a) || !isList(b) || a.length !== b.length) return Infinity;
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, maxDiff(a[i], b[i]));
  return d;
}

/** Difference of two rotations given as quaternions, up to q ≡ −q. */
/** The largest difference between two lists of angles, modulo 2π (−π and π are the same angle). */
export function angleDiff(a: readonly number[], b: readonly number[]): number {
  return Math.max(...a.map((x, i) => Math.abs(Math.atan2(Math.sin(x - b[i]!), Math.cos(x - b[i]!)))));
}

export function quatDiff(a: Quat, b: Quat): number {
  return Math.min(maxDiff(a, b), maxDiff(a, quat.negate(b)));
}

export const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
export const unitInterval = fc.double({ min: 0, max: 1, noNaN: true });

/** A unit quaternion, uniform on the 3-sphere from four Gaussians (Box-Muller). */
export const unitQuat: fc.Arbitrary<Quat> = fc
  .tuple(...Array.from({ length: 8 }, () => fc.double({ min: 1e-9, max: 1, noNaN: true })))
  .map((u) => {
    const g = [0, 1, 2, 3].map((i) => Math.sqrt(-2 * Math.log(u[2 * i]!)) * Math.cos(2 * Math.PI * u[2 * i + 1]!));
    return quat.normalize(g as unknown as Quat);
  });

export const unitVec3: fc.Arbitrary<Vec3> = unitQuat.map((q) => quat.rotate(q, [0, 0, 1]));
export const vec3In = (r: number): fc.Arbitrary<Vec3> =>
  fc.tuple(...[0, 1, 2].map(() => fc.double({ min: -r, max: r, noNaN: true }))) as unknown as fc.Arbitrary<Vec3>;
export const rotation: fc.Arbitrary<Mat3> = unitQuat.map(mat3.fromQuat);

/** A deterministic pseudo-random generator (mulberry32) for loops too long for fast-check. */
export function seeded(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** `v / ‖v‖`, written out (independent of `src/math`). */
export const unit = (v: Vec3): Vec3 => {
  const n = Math.hypot(...v);
  return [v[0] / n, v[1] / n, v[2] / n];
};
/** The closed form `(n sin(θ/2), cos(θ/2))` of θ about the unit axis n, written out. */
export const qAxisAngle = (n: Vec3, theta: number): Quat => {
  const s = Math.sin(theta / 2);
  return [n[0] * s, n[1] * s, n[2] * s, Math.cos(theta / 2)];
};
/**
 * SLERP between θ₀ and θ₀ + apart about n is the rotation θ₀ + t·apart about n: within 1e-15 of that closed form at
 * each t of `ts` inside (0, 1), and exactly a and b at t = 0 and 1.
 */
export function expectSlerpOnArc(n: Vec3, start: number, apart: number, ts: readonly number[]): void {
  const a = qAxisAngle(n, start),
    b = qAxisAngle(n, start + apart);
  for (const t of ts.filter((t) => t > 0 && t < 1))
    expect(maxDiff(quat.slerp(a, b, t), qAxisAngle(n, start + t * apart))).toBeLessThanOrEqual(1e-15);
  expect(quat.slerp(a, b, 0)).toEqual(a);
  expect(quat.slerp(a, b, 1)).toEqual(b);
}
