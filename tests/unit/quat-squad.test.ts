/**
 * Many keys: quat.log / exp, alignSigns, squadControl, squad, slerpPath and squadPath, against an independent
 * implementation written here (three.js quaternions and matrices, the sine formula of SLERP) and their singular cases.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { quat, type Quat, type Vec3 } from '../../src/math';
import { maxDiff, property, qAxisAngle, quatDiff, unitQuat, unitVec3 } from './helpers';

const three = (q: Quat) => new THREE.Quaternion(q[0], q[1], q[2], q[3]);
const back = (q: THREE.Quaternion): Quat => [q.x, q.y, q.z, q.w];
const times = (a: Quat, b: Quat) => back(three(a).multiply(three(b)));
const inverse = (q: Quat) => back(three(q).invert());
const dot4 = (a: Quat, b: Quat) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
const neg = (q: Quat): Quat => [-q[0], -q[1], -q[2], -q[3]];

/** log of a unit quaternion with w ≥ 0, from its rotation matrix: θ = acos((tr R − 1)/2), the axis from R − Rᵀ; (θ/2) n. */
function matrixLog(q: Quat): Vec3 {
  const e = new THREE.Matrix4().makeRotationFromQuaternion(three(q)).elements; // column-major
  const r = (row: number, col: number) => e[col * 4 + row]!;
  const theta = Math.acos(Math.min(1, Math.max(-1, (r(0, 0) + r(1, 1) + r(2, 2) - 1) / 2)));
  if (theta < 1e-12) return [0, 0, 0];
  const k = theta / 2 / (2 * Math.sin(theta));
  return [(r(2, 1) - r(1, 2)) * k, (r(0, 2) - r(2, 0)) * k, (r(1, 0) - r(0, 1)) * k];
}
/** exp of a pure quaternion through three.js' axis-angle: a turn by 2‖u‖ about û. */
function axisExp(u: Vec3): Quat {
  const a = Math.hypot(...u);
  if (a === 0) return [0, 0, 0, 1];
  return back(new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...u).divideScalar(a), 2 * a));
}
/** Plain SLERP, the sine formula with Ω = acos(a · b); a = b gives a. */
function sineSlerp(a: Quat, b: Quat, h: number): Quat {
  const omega = Math.acos(Math.min(1, Math.max(-1, dot4(a, b))));
  if (omega < 1e-12) return a;
  const wa = Math.sin((1 - h) * omega) / Math.sin(omega),
    wb = Math.sin(h * omega) / Math.sin(omega);
  return [0, 1, 2, 3].map((i) => wa * a[i]! + wb * b[i]!) as unknown as Quat;
}
/** The oracle's SQUAD path: its own alignment, control points and slerps. */
function oracleSquad(keys: readonly Quat[], t: number): Quat {
  const q: Quat[] = [];
  for (const k of keys) q.push(q.length > 0 && dot4(k, q[q.length - 1]!) < 0 ? neg(k) : k);
  const relLog = (a: Quat, b: Quat) => {
    const r = times(inverse(a), b);
    return matrixLog(r[3] < 0 ? neg(r) : r);
  };
  const s = q.map((qi, i) => {
    if (i === 0 || i === q.length - 1) return qi;
    const u = relLog(qi, q[i + 1]!).map((x, j) => -(x + relLog(qi, q[i - 1]!)[j]!) / 4) as unknown as Vec3;
    return times(qi, axisExp(u));
  });
  const i = Math.min(Math.floor(t), q.length - 2),
    h = t - i;
  return sineSlerp(sineSlerp(q[i]!, q[i + 1]!, h), sineSlerp(s[i]!, s[i + 1]!, h), 2 * h * (1 - h));
}

/** 3 to 6 keys, each at most 137° from the previous one (a random turn of up to 2.4 rad), each with a random sign. */
const keyList = fc
  .tuple(
    unitQuat,
    fc.array(fc.tuple(unitVec3, fc.double({ min: 1e-3, max: 1.2, noNaN: true }), fc.boolean()), {
      minLength: 2,
      maxLength: 5,
    }),
  )
  .map(([first, steps]) => {
    const keys: Quat[] = [first];
    let last = first;
    for (const [n, halfAngle, flip] of steps) {
      last = times(last, axisExp([n[0] * halfAngle, n[1] * halfAngle, n[2] * halfAngle]));
      keys.push(flip ? neg(last) : last);
    }
    return keys;
  });
const keyT = keyList.chain((keys) =>
  fc.tuple(fc.constant(keys), fc.double({ min: 0, max: keys.length - 1, noNaN: true })),
);

/** The world angular velocity (rad per unit of t) over [t, t + dt]: the vector 2 log(q(t + dt) q(t)⁻¹) / dt. */
const velocity = (a: Quat, b: Quat, dt: number): Vec3 =>
  matrixLog(times(b, inverse(a))).map((x) => (2 * x) / dt) as unknown as Vec3;

describe('quat.log and quat.exp', () => {
  it('log is the half-angle vector (θ/2) n, exp its inverse, against the closed form', () => {
    property(unitVec3, fc.double({ min: 0, max: Math.PI * 1.999, noNaN: true }), (n, theta) => {
      const q = qAxisAngle(n, theta);
      expect(
        maxDiff(
          quat.log(q),
          n.map((x) => (x * theta) / 2),
        ),
      ).toBeLessThanOrEqual(1e-14);
      expect(quatDiff(quat.exp(quat.log(q)), q)).toBeLessThanOrEqual(1e-15);
    });
  });
  it('singular cases: log(1) = 0, log(−1) = (π, 0, 0), exp(0) = 1 exactly', () => {
    expect(quat.log([0, 0, 0, 1])).toEqual([0, 0, 0]);
    expect(quat.log([0, 0, 0, -1])).toEqual([Math.PI, 0, 0]);
    expect(quat.exp([0, 0, 0])).toEqual([0, 0, 0, 1]);
  });
});

describe('quat.alignSigns', () => {
  it('keeps every rotation and makes each dot with the previous key ≥ 0', () => {
    property(keyList, (keys) => {
      const aligned = quat.alignSigns(keys);
      aligned.forEach((q, i) => {
        expect(quatDiff(q, keys[i]!)).toBeLessThanOrEqual(1e-15);
        if (i > 0) expect(dot4(q, aligned[i - 1]!)).toBeGreaterThanOrEqual(0);
      });
    });
  });
});

describe('quat.squadControl', () => {
  it('matches the matrix-log oracle for random keys', () => {
    property(keyList, (keys) => {
      const [a, b, c] = quat.alignSigns(keys);
      const relLog = (x: Quat, y: Quat) => matrixLog(times(inverse(x), y));
      const u = relLog(b!, c!).map((x, j) => -(x + relLog(b!, a!)[j]!) / 4) as unknown as Vec3;
      expect(quatDiff(quat.squadControl(a!, b!, c!), times(b!, axisExp(u)))).toBeLessThanOrEqual(1e-9);
    });
  });
  it('singular case, repeated keys: equal neighbours give s = q exactly', () => {
    const q = qAxisAngle([0, 0.6, 0.8], 1.1);
    expect(quat.squadControl(q, q, q)).toEqual(q);
  });
  it('singular case, opposite neighbours: a neighbour at −q is the same rotation (log 0)', () => {
    const q = qAxisAngle([0, 0, 1], 0.7),
      next = qAxisAngle([1, 0, 0], 0.9);
    expect(quatDiff(quat.squadControl(neg(q), q, next), quat.squadControl(q, q, next))).toBeLessThanOrEqual(1e-15);
  });
  it('singular case, a neighbour a half turn away (w = 0) and near it (π ∓ 1e-9): the closed form, no NaN', () => {
    const prev = qAxisAngle([1, 0, 0], Math.PI / 3);
    // s = exp(−((θ/2) ẑ + (π/6) x̂)/4) about the identity, θ ≤ π the shortest turn to the next key
    const expected = (halfZ: number) => axisExp([-(Math.PI / 6) / 4, 0, -halfZ / 4]);
    expect(quatDiff(quat.squadControl(prev, [0, 0, 0, 1], [0, 0, 1, 0]), expected(Math.PI / 2))).toBeLessThanOrEqual(
      1e-15,
    );
    const under = qAxisAngle([0, 0, 1], Math.PI - 1e-9),
      over = qAxisAngle([0, 0, 1], Math.PI + 1e-9); // its shortest turn is −(π − 1e-9) about z
    expect(quatDiff(quat.squadControl(prev, [0, 0, 0, 1], under), expected((Math.PI - 1e-9) / 2))).toBeLessThanOrEqual(
      1e-15,
    );
    expect(quatDiff(quat.squadControl(prev, [0, 0, 0, 1], over), expected(-(Math.PI - 1e-9) / 2))).toBeLessThanOrEqual(
      1e-15,
    );
  });
});

describe('quat.squadPath and quat.slerpPath', () => {
  it('SQUAD matches the oracle and has unit norm; both interpolate the keys exactly', () => {
    property(keyT, ([keys, t]) => {
      const q = quat.squadPath(keys, t);
      expect(quatDiff(q, oracleSquad(keys, t))).toBeLessThanOrEqual(1e-9);
      expect(Math.abs(quat.norm(q) - 1)).toBeLessThanOrEqual(1e-15);
      const aligned = quat.alignSigns(keys);
      aligned.forEach((k, i) => {
        expect(maxDiff(quat.squadPath(keys, i), k)).toBe(0); // −0 and 0 alike
        expect(maxDiff(quat.slerpPath(keys, i), k)).toBe(0);
      });
    });
  });
  it('piecewise SLERP matches the sine formula between sign-aligned keys', () => {
    property(keyT, ([keys, t]) => {
      const a = quat.alignSigns(keys);
      const i = Math.min(Math.floor(t), keys.length - 2);
      expect(quatDiff(quat.slerpPath(keys, t), sineSlerp(a[i]!, a[i + 1]!, t - i))).toBeLessThanOrEqual(1e-9);
    });
  });
  it('SQUAD is C¹: left and right angular velocities agree at every interior key (SLERP’s differ)', () => {
    const dt = 1e-5;
    property(keyList, (keys) => {
      for (let i = 1; i < keys.length - 1; i++) {
        const at = quat.squadPath(keys, i);
        const left = velocity(quat.squadPath(keys, i - dt), at, dt),
          right = velocity(at, quat.squadPath(keys, i + dt), dt);
        expect(maxDiff(left, right)).toBeLessThanOrEqual(1e-3);
      }
    });
    // and SLERP jumps: from 90° per unit about z to 60° per unit about x at key 1
    const keys = [
      qAxisAngle([0, 0, 1], 0),
      qAxisAngle([0, 0, 1], Math.PI / 2),
      times(qAxisAngle([0, 0, 1], Math.PI / 2), qAxisAngle([1, 0, 0], Math.PI / 3)),
    ];
    const at = quat.slerpPath(keys, 1);
    const left = velocity(quat.slerpPath(keys, 1 - dt), at, dt),
      right = velocity(at, quat.slerpPath(keys, 1 + dt), dt);
    expect(Math.hypot(...left)).toBeCloseTo(Math.PI / 2, 6);
    expect(Math.hypot(...right)).toBeCloseTo(Math.PI / 3, 6);
  });
  it('two keys: SQUAD is SLERP', () => {
    property(unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
      expect(quatDiff(quat.squadPath([a, b], t), quat.slerp(a, b, t))).toBeLessThanOrEqual(1e-15);
    });
  });
  it('singular case, repeated keys: all keys equal is constant (no NaN); a repeated pair is passed exactly', () => {
    const q = qAxisAngle([0.6, 0, 0.8], 2);
    for (const t of [0, 0.3, 1, 1.5, 2]) expect(quat.squadPath([q, q, q], t)).toEqual(q);
    const keys = [qAxisAngle([1, 0, 0], 0), q, q, qAxisAngle([0, 1, 0], 1)];
    for (let t = 0; t <= 3; t += 0.125)
      expect(Math.abs(quat.norm(quat.squadPath(keys, t)) - 1)).toBeLessThanOrEqual(1e-15);
    expect(quat.squadPath(keys, 1)).toEqual(q);
    expect(quat.squadPath(keys, 2)).toEqual(q);
    expect(quatDiff(quat.squadPath(keys, 1.5), oracleSquad(keys, 1.5))).toBeLessThanOrEqual(1e-9);
  });
  it('singular case, opposite neighbours: a key at −(previous) is aligned to a repeated key; a half turn apart stays finite', () => {
    const a = qAxisAngle([0, 0, 1], 0.4),
      c = qAxisAngle([1, 0, 0], 1.2);
    expect(quatDiff(quat.squadPath([a, neg(a), c], 0.5), quat.squadPath([a, a, c], 0.5))).toBe(0);
    const halfTurn = [[0, 0, 0, 1], [0, 0, 1, 0], c] as Quat[];
    for (let t = 0; t <= 2; t += 0.25) {
      const q = quat.squadPath(halfTurn, t);
      expect(Math.abs(quat.norm(q) - 1)).toBeLessThanOrEqual(1e-15);
    }
    expect(quat.squadPath(halfTurn, 1)).toEqual([0, 0, 1, 0]);
  });
  it('refuses fewer than 2 keys and t outside [0, n − 1] (no extrapolation)', () => {
    const a = qAxisAngle([0, 0, 1], 0.4);
    expect(() => quat.squadPath([a], 0)).toThrow(RangeError);
    expect(() => quat.slerpPath([a, a], -0.01)).toThrow(RangeError);
    expect(() => quat.squadPath([a, a, a], 2.01)).toThrow(RangeError);
    expect(() => quat.squadPath([a, a], Number.NaN)).toThrow(RangeError);
  });
});
