/**
 * Issue 24: the math's fast paths, at their boundaries. Each fast path hands the other cases to the exact one
 * at a threshold: both sides of it, and the edges (gimbal lock, angle π, the ends of the angle ranges, tiny and
 * huge scales), must give what the exact path gives. The expected values are closed forms written here.
 */
import { describe, expect, it } from 'vitest';
import { euler, mat3, quat, type Quat, type Vec3 } from '../../src/math';
import { expectSlerpOnArc, maxDiff, qAxisAngle, quatDiff, seeded, unit } from './helpers';

/** euler.ts's DIRECT_LIMIT: the middle angle's sine (Tait-Bryan) or cosine (proper Euler) up to which it is direct. */
const DIRECT_LIMIT = 0.99;
/** quat.ts's FAR_COS: over this cos Ω, slerp takes Ω from the half chords. */
const FAR_COS = 0.9;

const AXES: Vec3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

describe('euler.fromMat3: the direct path and the quaternion path agree at their threshold', () => {
  const outers = [
    [0.3, -1.1],
    [Math.PI, -Math.PI], // the ends of the range: −π comes back as π
    [-Math.PI, 0],
    [3.1, 2.9],
  ] as const;
  for (const convention of euler.CONVENTIONS) {
    const info = euler.conventionInfo(convention);
    it(`${convention}: just inside and just outside the direct path, rebuilt within 1e-14, angles in range`, () => {
      for (const limit of [DIRECT_LIMIT - 1e-12, DIRECT_LIMIT + 1e-12, 0.5, 0.999999]) {
        for (const side of [1, -1]) {
          const middle = info.properEuler ? Math.acos(side * limit) : Math.asin(side * limit);
          for (const [a0, a2] of outers) {
            const m = mat3.fromEuler([a0, middle, a2], convention);
            const angles = euler.fromMat3(m, convention);
            expect(maxDiff(mat3.fromEuler(angles, convention), m)).toBeLessThanOrEqual(1e-14);
            const [lo, hi] = euler.middleAngleRange(convention);
            expect(angles[1]).toBeGreaterThanOrEqual(lo);
            expect(angles[1]).toBeLessThanOrEqual(hi);
            for (const k of [0, 2]) {
              expect(angles[k]).toBeGreaterThan(-Math.PI);
              expect(angles[k]).toBeLessThanOrEqual(Math.PI);
            }
            // off the lock the decomposition is unique: the same angles as through the quaternion
            const viaQuat = euler.fromQuat(quat.fromMat3(m), convention);
            expect(maxDiff(angles.map(Math.cos), viaQuat.map(Math.cos))).toBeLessThanOrEqual(1e-12);
            expect(maxDiff(angles.map(Math.sin), viaQuat.map(Math.sin))).toBeLessThanOrEqual(1e-12);
          }
        }
      }
    });
  }
  it('random rotations in every convention: rebuilt within 7e-15 (the direct path loses at most a factor 7)', () => {
    const random = seeded(24);
    for (let n = 0; n < 1000; n++) {
      const m = mat3.fromQuat(quat.normalize([random() - 0.5, random() - 0.5, random() - 0.5, random() - 0.5]));
      for (const c of euler.CONVENTIONS) {
        expect(maxDiff(mat3.fromEuler(euler.fromMat3(m, c), c), m)).toBeLessThanOrEqual(7e-15);
      }
    }
  });
  it('a non-finite entry anywhere is refused, also one the direct formulas do not read', () => {
    for (let k = 0; k < 9; k++) {
      const rows = mat3.toRows(mat3.fromEuler([0.3, 0.2, 0.1], 'XYZ')).flat();
      rows[k] = Number.NaN;
      expect(() => euler.fromMat3(rows as never, 'XYZ')).toThrow(RangeError);
      rows[k] = Infinity;
      expect(() => euler.fromMat3(rows as never, 'ZXZ')).toThrow(RangeError);
    }
  });
});

describe('quat.fromEuler: the closed form is the product of the three elementary quaternions', () => {
  const special = [0, Math.PI, -Math.PI, Math.PI / 2, -Math.PI / 2, 1e-300, 2e6, -7.5];
  for (const convention of euler.CONVENTIONS) {
    it(`${convention}: at 0, ±π, ±π/2 (the locks), tiny and huge angles, within 4e-16`, () => {
      const info = euler.conventionInfo(convention);
      for (const a of special)
        for (const b of special)
          for (const c of [0.4, ...special]) {
            const angles: Vec3 = [a, b, c];
            const q = angles.map((x, i) => qAxisAngle(AXES[info.axes[i]!]!, x));
            const expected = info.intrinsic
              ? quat.multiply(quat.multiply(q[0]!, q[1]!), q[2]!)
              : quat.multiply(quat.multiply(q[2]!, q[1]!), q[0]!);
            expect(quatDiff(quat.fromEuler(angles, convention), expected)).toBeLessThanOrEqual(4e-16);
          }
    });
  }
  it('refuses what is not three finite numbers', () => {
    for (const bad of [[1, 2], [1, 2, 3, 4], [1, Number.NaN, 3], [1, 2, Infinity], '1,2', null, undefined, [1, 2, '3']])
      expect(() => quat.fromEuler(bad as never, 'XYZ')).toThrow(RangeError);
    expect(quat.fromEuler(new Float64Array([0.1, 0.2, 0.3]) as never, 'XYZ')).toEqual(
      quat.fromEuler([0.1, 0.2, 0.3], 'XYZ'),
    );
  });
});

describe('quat.slerp: acos far apart, the half chords near, the exact path at the ends and off the unit sphere', () => {
  const n = unit([1, 2, 3]);
  const start = 0.7;
  const ts = [1e-3, 0.1, 1 / 3, 0.5, 0.77, 0.999];
  // "x rad apart": the rotation angle between the orientations, twice the 4D angle Ω (cos Ω = a · b)
  const cases = [
    ['just under FAR_COS (acos)', 2 * Math.acos(FAR_COS) + 1e-9],
    ['just over FAR_COS (half chords)', 2 * Math.acos(FAR_COS) - 1e-9],
    ['half a turn (cos Ω = 0)', Math.PI],
    ['just under half a turn', Math.PI - 1e-7],
    ['2 rad', 2],
  ] as const;
  for (const [label, apart] of cases) {
    it(`${label}: error ≤ 1e-15 against the closed form, at t in (0, 1) and exact at 0 and 1`, () => {
      expectSlerpOnArc(n, start, apart, ts);
    });
  }
  it('past half a turn the shortest path goes through −b, the long way without shortestPath', () => {
    const a = qAxisAngle(n, start),
      b = qAxisAngle(n, start + 4);
    for (const t of ts) {
      expect(quatDiff(quat.slerp(a, b, t), qAxisAngle(n, start + t * (4 - 2 * Math.PI)))).toBeLessThanOrEqual(1e-15);
      expect(maxDiff(quat.slerp(a, b, t, false), qAxisAngle(n, start + t * 4))).toBeLessThanOrEqual(1e-15);
    }
  });
  it('tiny, huge and nearly unit inputs (just outside the unit tolerance) give the unit inputs’ result', () => {
    const a = qAxisAngle(n, start),
      b = qAxisAngle(n, start + 1.3);
    const scaled = (q: Quat, k: number): Quat => [q[0] * k, q[1] * k, q[2] * k, q[3] * k];
    for (const [ka, kb] of [
      [1e-200, 1e200],
      [1e150, 3],
      [1 + 1e-14, 1 - 1e-14],
      [1 + 1e-15, 1],
    ] as const)
      for (const t of ts)
        expect(
          maxDiff(quat.slerp(scaled(a, ka), scaled(b, kb), t), qAxisAngle(n, start + t * 1.3)),
        ).toBeLessThanOrEqual(1e-15);
  });
  it('t outside [0, 1] extrapolates along the same great circle', () => {
    const a = qAxisAngle(n, start),
      b = qAxisAngle(n, start + 0.8);
    for (const t of [-0.5, 1.5, 2])
      expect(maxDiff(quat.slerp(a, b, t), qAxisAngle(n, start + t * 0.8))).toBeLessThanOrEqual(1e-15);
  });
});
