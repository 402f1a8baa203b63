/** mat4.screwOf / screwAt / interpolateScrew against Chasles' closed form, written out here. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3, mat4, quat, type Mat3, type Mat4, type Quat, type Vec3 } from '../../src/math';
import { maxDiff, property, unit, unitInterval, unitQuat, vec3In } from './helpers';

const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
/** Rodrigues' rotation of v by φ about the unit n, written out. */
const rodrigues = (n: Vec3, phi: number, v: Vec3): Vec3 => {
  const c = Math.cos(phi),
    s = Math.sin(phi),
    k = dot(n, v) * (1 - c),
    x = cross(n, v);
  return [v[0] * c + x[0] * s + n[0] * k, v[1] * c + x[1] * s + n[1] * k, v[2] * c + x[2] * s + n[2] * k];
};
/** Chasles: x turned by φ about the line through c along n, then moved by s along n. */
const chasles = (n: Vec3, c: Vec3, phi: number, s: number, x: Vec3): Vec3 => {
  const r = rodrigues(n, phi, sub(x, c));
  return [r[0] + c[0] + s * n[0], r[1] + c[1] + s * n[1], r[2] + c[2] + s * n[2]];
};
const rigid = (q: Quat, p: Vec3): Mat4 => mat4.compose(p, mat3.fromQuat(q));
const origin: Vec3 = [0, 0, 0];
const at = (m: Mat4, x: Vec3 = origin) => mat4.transformPoint(m, x);
/** Distance of x from the line through c along the unit n. */
const toLine = (x: Vec3, c: Vec3, n: Vec3) => {
  const w = sub(x, c);
  return Math.hypot(...cross(w, n));
};
const det = (m: Mat4) => mat3.determinant(mat4.linearPart(m));
const orthogonality = (m: Mat4) => {
  const R = mat4.linearPart(m);
  return maxDiff(mat3.multiply(mat3.transpose(R), R), mat3.identity());
};
const keys = fc.tuple(unitQuat, vec3In(5), unitQuat, vec3In(5));

describe('the issue’s example: M₁ = I, M₂ = Rz(90°) moved by (2, 0, 1)', () => {
  const m2 = mat4.compose([2, 0, 1], mat3.rotationZ(Math.PI / 2));
  it('the screw: axis z through (1, 1, 0), θ = 90°, d = 1, pitch 2/π', () => {
    const s = mat4.screwOf(mat4.identity(), m2);
    expect(s.kind).toBe('screw');
    expect(maxDiff(s.direction, [0, 0, 1])).toBeLessThanOrEqual(1e-15);
    expect(maxDiff(s.point, [1, 1, 0])).toBeLessThanOrEqual(1e-15);
    expect(s.angleRad).toBeCloseTo(Math.PI / 2, 15);
    expect(s.d).toBeCloseTo(1, 15);
    expect(s.pitch).toBeCloseTo(2 / Math.PI, 15);
    expect([s.flipped, s.halfTurn]).toEqual([false, false]);
  });
  it('at t = ½ the origin is at (1, 1 − √2, ½) by the screw, (1, 0, ½) by rigid only', () => {
    const screw = at(mat4.interpolateScrew(mat4.identity(), m2, 0.5));
    expect(maxDiff(screw, [1, 1 - Math.SQRT2, 0.5])).toBeLessThanOrEqual(1e-15);
    expect(maxDiff(at(mat4.interpolateAffine(mat4.identity(), m2, 0.5)), [1, 0, 0.5])).toBeLessThanOrEqual(1e-15);
  });
});

describe('screw motion of random rigid keys', () => {
  it('the screw’s parameters are Chasles’: Δ = M₂ M₁⁻¹ turns by θ about the line, slides d along it', () => {
    property(keys, vec3In(3), ([q1, p1, q2, p2], x) => {
      const m1 = rigid(q1, p1),
        m2 = rigid(q2, p2);
      const s = mat4.screwOf(m1, m2);
      if (s.kind !== 'screw') return;
      const n = s.direction!,
        c = s.point!;
      expect(Math.abs(Math.hypot(...n) - 1)).toBeLessThanOrEqual(1e-14);
      expect(Math.abs(dot(c, n))).toBeLessThanOrEqual(1e-9 * (1 + Math.hypot(...c))); // c: the nearest to the origin
      expect(s.angleRad).toBeGreaterThanOrEqual(0);
      expect(s.angleRad).toBeLessThanOrEqual(Math.PI);
      const y = at(m1, x);
      const scale = 1 + Math.hypot(...c) + Math.hypot(...y);
      expect(maxDiff(chasles(n, c, s.angleRad, s.d, y), at(m2, x))).toBeLessThanOrEqual(1e-11 * scale);
    });
  });
  it('M(t) is Chasles’ motion by θt and d t applied to M₁, rigid (RᵀR = I, det 1), exact at the ends', () => {
    property(keys, unitInterval, vec3In(3), ([q1, p1, q2, p2], t, x) => {
      const m1 = rigid(q1, p1),
        m2 = rigid(q2, p2);
      const M = mat4.interpolateScrew(m1, m2, t);
      expect(orthogonality(M)).toBeLessThanOrEqual(1e-14);
      expect(Math.abs(det(M) - 1)).toBeLessThanOrEqual(1e-14);
      expect(maxDiff(mat4.interpolateScrew(m1, m2, 0), m1)).toBeLessThanOrEqual(1e-14);
      expect(maxDiff(mat4.interpolateScrew(m1, m2, 1), m2)).toBeLessThanOrEqual(1e-13);
      const s = mat4.screwOf(m1, m2);
      if (s.kind !== 'screw' || s.angleRad < 1e-3) return; // the axis point is far away: checked by continuity below
      const y = at(m1, x);
      const scale = 1 + Math.hypot(...s.point!) + Math.hypot(...y);
      const closed = chasles(s.direction!, s.point!, s.angleRad * t, s.d * t, y);
      expect(maxDiff(at(M, x), closed)).toBeLessThanOrEqual(1e-12 * scale);
    });
  });
  it('the rotation at t is rigid only’s (SLERP of the polar rotations, shortest path)', () => {
    property(keys, unitInterval, ([q1, p1, q2, p2], t) => {
      const M = mat4.interpolateScrew(rigid(q1, p1), rigid(q2, p2), t);
      const slerped: Mat3 = mat3.fromQuat(
        quat.slerp(quat.fromMat3(mat3.fromQuat(q1)), quat.fromMat3(mat3.fromQuat(q2)), t),
      );
      expect(maxDiff(mat4.linearPart(M), slerped)).toBeLessThanOrEqual(1e-12);
    });
  });
  it('a one-parameter group: Δ(s) Δ(t) = Δ(s + t), Δ(t) = M(t) M₁⁻¹', () => {
    property(keys, unitInterval, unitInterval, ([q1, p1, q2, p2], a, b) => {
      const m1 = rigid(q1, p1),
        m2 = rigid(q2, p2);
      const [s, t] = [a / 2, b / 2];
      const delta = (u: number) => mat4.multiply(mat4.interpolateScrew(m1, m2, u), mat4.invert(m1));
      const scale = 1 + Math.hypot(...p1) + Math.hypot(...p2);
      expect(maxDiff(mat4.multiply(delta(s), delta(t)), delta(s + t))).toBeLessThanOrEqual(1e-12 * scale);
    });
  });
  it('a point’s path is a helix: its distance to the axis is constant, its advance along it linear in t', () => {
    property(keys, unitInterval, vec3In(3), ([q1, p1, q2, p2], t, x) => {
      const m1 = rigid(q1, p1),
        m2 = rigid(q2, p2);
      const s = mat4.screwOf(m1, m2);
      if (s.kind !== 'screw' || s.angleRad < 1e-3) return;
      const n = s.direction!,
        c = s.point!;
      const y0 = at(m1, x),
        y = at(mat4.screwAt(s, t), x);
      const scale = 1 + Math.hypot(...c) + Math.hypot(...y0);
      expect(Math.abs(toLine(y, c, n) - toLine(y0, c, n))).toBeLessThanOrEqual(1e-11 * scale);
      expect(Math.abs(dot(sub(y, y0), n) - s.d * t)).toBeLessThanOrEqual(1e-11 * scale);
    });
  });
  it('agrees with rigid only when the rotations are equal, or when M₁’s origin is on the axis', () => {
    property(unitQuat, vec3In(5), vec3In(5), unitInterval, (q, p1, p2, t) => {
      const m1 = rigid(q, p1),
        m2 = rigid(q, p2);
      expect(maxDiff(mat4.interpolateScrew(m1, m2, t), mat4.interpolateAffine(m1, m2, t))).toBeLessThanOrEqual(1e-12);
    });
    property(
      unitQuat,
      fc.double({ min: 0.01, max: 3.1, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
      unitInterval,
      (axis, theta, d, t) => {
        const n = unit(quat.rotate(axis, [0, 0, 1]));
        // from I, a turn about a line through the origin and a slide along it
        const m2 = mat4.compose([n[0] * d, n[1] * d, n[2] * d], mat3.fromAxisAngle(n, theta));
        const m1 = mat4.identity();
        expect(maxDiff(mat4.interpolateScrew(m1, m2, t), mat4.interpolateAffine(m1, m2, t))).toBeLessThanOrEqual(1e-12);
      },
    );
  });
  it('drops scale and shear: a key’s D changes nothing', () => {
    const K = mat3.fromRows([
      [1.5, 0.3, 0],
      [0, 0.8, 0.2],
      [0, 0, 0.7],
    ]);
    property(keys, unitInterval, ([q1, p1, q2, p2], t) => {
      const R2 = mat3.fromQuat(q2);
      const scaled = mat4.compose(p2, mat3.multiply(R2, K));
      const rigid2 = mat4.compose(p2, mat3.polar(mat3.multiply(R2, K)).R);
      expect(
        maxDiff(mat4.interpolateScrew(rigid(q1, p1), scaled, t), mat4.interpolateScrew(rigid(q1, p1), rigid2, t)),
      ).toBeLessThanOrEqual(1e-14);
    });
  });
});

describe('the singular cases', () => {
  it('identity: equal keys, no motion (no axis, d = pitch = 0), M(t) = M₁', () => {
    const m = mat4.compose([1, 2, 3], mat3.rotationX(0.7));
    const s = mat4.screwOf(m, m);
    expect([s.kind, s.direction, s.point, s.d, s.pitch]).toEqual(['identity', null, null, 0, 0]);
    expect(maxDiff(mat4.screwAt(s, 0.3), m)).toBeLessThanOrEqual(1e-15);
  });
  it('pure translation: angle 0, direction along the slide, no point, pitch Infinity; M(t) lerps p', () => {
    const R = mat3.rotationY(0.4);
    const m1 = mat4.compose([1, 0, 0], R),
      m2 = mat4.compose([1, 3, 4], R);
    const s = mat4.screwOf(m1, m2);
    expect([s.kind, s.point, s.angleRad, s.d, s.pitch]).toEqual(['translation', null, 0, 5, Infinity]);
    expect(maxDiff(s.direction, [0, 0.6, 0.8])).toBeLessThanOrEqual(1e-15);
    expect(maxDiff(mat4.screwAt(s, 0.5), mat4.compose([1, 1.5, 2], R))).toBeLessThanOrEqual(1e-15);
  });
  it('near angle 0 the motion is continuous: θ = 10⁻⁹ with a slide across is within 10⁻⁸ of the translation', () => {
    const m2 = mat4.compose([3, 0, 0], mat3.rotationZ(1e-9));
    const s = mat4.screwOf(mat4.identity(), m2);
    expect(s.kind).toBe('screw');
    expect(Math.hypot(...s.point!)).toBeGreaterThan(1e8); // the axis is far away, its point never used by screwAt
    for (const t of [0.25, 0.5, 0.75]) expect(maxDiff(at(mat4.screwAt(s, t)), [3 * t, 0, 0])).toBeLessThanOrEqual(1e-8);
  });
  it('angle = π: half a turn about z (the direction q₂ q₁⁻¹ gives), as SLERP turns', () => {
    const m2 = mat4.compose([0, 0, 2], mat3.rotationZ(Math.PI));
    const s = mat4.screwOf(mat4.identity(), m2);
    expect([s.kind, s.halfTurn]).toEqual(['screw', true]);
    expect(s.angleRad).toBeCloseTo(Math.PI, 15);
    expect(Math.abs(s.direction![2])).toBeCloseTo(1, 15);
    const M = mat4.screwAt(s, 0.5);
    const slerped = mat3.fromQuat(quat.slerp(quat.identity(), quat.fromMat3(mat3.rotationZ(Math.PI)), 0.5));
    expect(maxDiff(mat4.linearPart(M), slerped)).toBeLessThanOrEqual(1e-15);
    expect(maxDiff(at(M), [0, 0, 1])).toBeLessThanOrEqual(1e-15);
  });
  it('opposite quaternions: from 170° to −170° about z is 20° the short way, through 180° (q₂ negated)', () => {
    const m1 = mat4.compose([1, 0, 0], mat3.rotationZ((170 * Math.PI) / 180)),
      m2 = mat4.compose([1, 0, 0], mat3.rotationZ((-170 * Math.PI) / 180));
    const s = mat4.screwOf(m1, m2);
    expect(
      quat.dot(
        quat.fromMat3(mat3.rotationZ((170 * Math.PI) / 180)),
        quat.fromMat3(mat3.rotationZ((-170 * Math.PI) / 180)),
      ),
    ).toBeLessThan(0);
    expect(s.flipped).toBe(true);
    expect(s.angleRad).toBeCloseTo((20 * Math.PI) / 180, 14);
    expect(maxDiff(mat4.linearPart(mat4.screwAt(s, 0.5)), mat3.rotationZ(Math.PI))).toBeLessThanOrEqual(1e-15);
  });
});
