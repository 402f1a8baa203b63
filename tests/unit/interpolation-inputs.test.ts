/** slerp and nlerp at exactly opposite inputs, with non-unit inputs; quat.equals and quat.canonical. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { quat, type Quat } from '../../src/math';
import { maxDiff, property, unitInterval, unitQuat } from './helpers';

const ulpUp = (x: number) => {
  const f = new Float64Array([x]);
  const i = new BigInt64Array(f.buffer);
  i[0] = i[0]! + (x >= 0 ? 1n : -1n); // one ulp away from zero
  return f[0]!;
};
const OPPOSITE_CASES: readonly Quat[] = [
  [0, 0, 0, 1], // the identity
  [1, 0, 0, 0], // gl-matrix's spec case: a half turn about x
  [0, Math.SQRT1_2, 0, Math.SQRT1_2],
  quat.normalize([0.3, -0.5, 0.7, 0.4]),
];
const TS = [0, 0.1, 0.25, 0.5, 0.75, 0.9, 1];

describe('slerp and nlerp between a quaternion and its opposite (the same rotation)', () => {
  it('exactly opposite inputs: the shortest path does not move (slerp and nlerp give a at every t)', () => {
    for (const a of OPPOSITE_CASES) {
      for (const t of TS) {
        const s = quat.slerp(a, quat.negate(a), t);
        expect(maxDiff(s, a), `slerp ${a} at ${t}`).toBeLessThanOrEqual(2.3e-16);
        expect(Math.abs(quat.norm(s) - 1)).toBeLessThanOrEqual(4.5e-16);
        expect(maxDiff(quat.nlerp(a, quat.negate(a), t), a)).toBeLessThanOrEqual(2.3e-16);
      }
    }
  });

  it('gl-matrix’s own case: slerp([1,0,0,0], [−1,0,0,0], 0.5) is [1,0,0,0]', () => {
    expect(quat.slerp([1, 0, 0, 0], [-1, 0, 0, 0], 0.5)).toEqual([1, 0, 0, 0]);
  });

  it('opposite inputs one ulp apart: the same answer as exactly opposite, to the last digits', () => {
    for (const a of OPPOSITE_CASES) {
      for (let k = 0; k < 4; k++) {
        const b = quat.negate(a).map((x, i) => (i === k ? ulpUp(x) : x)) as unknown as Quat;
        for (const t of TS) expect(maxDiff(quat.slerp(a, b, t), a), `a=${a} k=${k} t=${t}`).toBeLessThanOrEqual(1e-15);
      }
    }
  });

  it('nearly opposite without shortestPath (q2 = −q1 to rounding, a typed 360°): a whole turn about the axis left, unit at every t', () => {
    const b: Quat = [Math.sin(Math.PI), 0, 0, Math.cos(Math.PI)]; // (1.2e-16, 0, 0, −1): 360° about x
    for (const t of TS) {
      const s = quat.slerp([0, 0, 0, 1], b, t, false);
      expect(Math.abs(quat.norm(s) - 1), `t=${t}`).toBeLessThanOrEqual(4.5e-16);
      expect(maxDiff(s, [Math.sin(Math.PI * t), 0, 0, Math.cos(Math.PI * t)]), `t=${t}`).toBeLessThanOrEqual(1e-15);
    }
    // and a long way of 350°: the same great circle as the lecture's weights give, to their rounding
    const c: Quat = [Math.sin((175 * Math.PI) / 180), 0, 0, Math.cos((175 * Math.PI) / 180)];
    expect(
      maxDiff(quat.slerp([0, 0, 0, 1], c, 0.3, false), [
        Math.sin((0.3 * 175 * Math.PI) / 180),
        0,
        0,
        Math.cos((0.3 * 175 * Math.PI) / 180),
      ]),
    ).toBeLessThanOrEqual(1e-15);
  });

  it('exactly opposite without shortestPath: the long way, a half turn, unit at every t', () => {
    const a: Quat = [0, 0, 0, 1];
    const half = quat.slerp(a, [0, 0, 0, -1], 0.5, false);
    expect(Math.abs(quat.dot(half, a))).toBeLessThanOrEqual(1e-16); // a quarter of the 4D circle: a half turn
    expect(quat.norm(half)).toBeCloseTo(1, 15);
    expect(() => quat.nlerp(a, [0, 0, 0, -1], 0.5, false)).toThrow(RangeError);
  });
});

describe('non-unit inputs are normalized first (the same rotations), zero and non-finite throw', () => {
  it('slerp(2a, 3b, t) = slerp(a, b, t) and nlerp alike, over random rotations', () => {
    property(
      fc.tuple(unitQuat, unitQuat, unitInterval, fc.double({ min: 1e-3, max: 1e3, noNaN: true })),
      ([a, b, t, k]) => {
        const scaledA = a.map((x) => x * k) as unknown as Quat;
        const scaledB = b.map((x) => x * (2 / k)) as unknown as Quat;
        expect(maxDiff(quat.slerp(scaledA, scaledB, t), quat.slerp(a, b, t))).toBeLessThanOrEqual(1e-14);
        expect(maxDiff(quat.nlerp(scaledA, scaledB, t), quat.nlerp(a, b, t))).toBeLessThanOrEqual(1e-14);
        expect(Math.abs(quat.norm(quat.slerp(scaledA, scaledB, t)) - 1)).toBeLessThanOrEqual(1e-15);
      },
    );
  });

  it('the issue’s example: a typed (0.707107, 0, 0, 0.707107) is interpolated as the unit quaternion it stands for', () => {
    const typed: Quat = [0.707107, 0, 0, 0.707107];
    const s = quat.slerp([0, 0, 0, 1], typed, 1);
    expect(quat.norm(s)).toBeCloseTo(1, 15);
    expect(maxDiff(s, [Math.SQRT1_2, 0, 0, Math.SQRT1_2])).toBeLessThanOrEqual(1e-15);
  });

  it('a zero or non-finite input is a RangeError that says why', () => {
    expect(() => quat.slerp([0, 0, 0, 0], [0, 0, 0, 1], 0.5)).toThrow(/cannot be normalized/);
    expect(() => quat.nlerp([0, 0, 0, 1], [NaN, 0, 0, 1], 0.5)).toThrow(RangeError);
    expect(() => quat.slerp([0, 0, 0, 1], [Infinity, 0, 0, 1], 0.5)).toThrow(RangeError);
  });
});

describe('quat.equals: the same rotation, q ≡ −q', () => {
  it('q equals −q and itself; a tolerance on the components', () => {
    property(unitQuat, (q) => {
      expect(quat.equals(q, q)).toBe(true);
      expect(quat.equals(q, quat.negate(q))).toBe(true);
    });
    expect(quat.equals([0, 0, 0, 1], [1e-5, 0, 0, 1], 1e-4)).toBe(true);
    expect(quat.equals([0, 0, 0, 1], [1e-3, 0, 0, 1], 1e-4)).toBe(false);
    expect(quat.equals([0, 0, 0, 1], [0, 0, Math.SQRT1_2, Math.SQRT1_2])).toBe(false);
    expect(quat.equals([0, 0, 0, 1], [NaN, 0, 0, 1])).toBe(false);
  });
});

describe('quat.canonical: scipy’s w ≥ 0 form', () => {
  it('w < 0 is negated, w > 0 kept; the same rotation either way', () => {
    expect(quat.canonical([0.1, -0.2, 0.3, -0.9])).toEqual([-0.1, 0.2, -0.3, 0.9]);
    expect(quat.canonical([0.1, -0.2, 0.3, 0.9])).toEqual([0.1, -0.2, 0.3, 0.9]);
    property(unitQuat, (q) => {
      const c = quat.canonical(q);
      expect(c[3]).toBeGreaterThanOrEqual(0);
      expect(quat.equals(c, q, 0)).toBe(true);
    });
  });
  it('at w = 0 (angle = π): the first non-zero of x, y, z is positive; −0 becomes 0', () => {
    expect(quat.canonical([-1, 0, 0, 0])).toEqual([1, 0, 0, 0]);
    expect(quat.canonical([0, -0.6, 0.8, -0])).toEqual([0, 0.6, -0.8, 0]);
    expect(Object.is(quat.canonical([0, -0.6, 0.8, -0])[0], 0)).toBe(true);
    expect(Object.is(quat.canonical([-0, 0, 0.6, 0.8])[0], 0)).toBe(true);
  });
});
