/**
 * src/math/s3.ts: the stereographic projection from −1, against closed forms written here, three.js's quaternions,
 * and the geometry of circles (a circumcircle through three projected points, computed here).
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { quat, s3, type Quat, type Vec3 } from '../../src/math';
import { maxDiff, unitInterval, unitQuat, unitVec3 } from './helpers';

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot3 = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const len = (a: Vec3) => Math.sqrt(dot3(a, a));

/**
 * How far p is from the circle (or line) through a, b, c, relative to their size: the circumcentre from the textbook
 * formula, then the distance off the plane and off the radius.
 */
function offCircle(a: Vec3, b: Vec3, c: Vec3, p: Vec3): number {
  const u = sub(b, a),
    v = sub(c, a),
    n = cross(u, v);
  const scale = Math.max(len(u), len(v), len(sub(p, a)));
  const nn = dot3(n, n);
  if (nn < 1e-18 * scale ** 4) return len(cross(u, sub(p, a))) / (len(u) * scale); // a line
  const toCentre = cross(n, u).map((x) => x * dot3(v, v)) as unknown as Vec3;
  const other = cross(v, n).map((x) => x * dot3(u, u)) as unknown as Vec3;
  const centre: Vec3 = [0, 1, 2].map((i) => a[i]! + (toCentre[i]! + other[i]!) / (2 * nn)) as unknown as Vec3;
  const radius = len(sub(a, centre));
  const d = sub(p, centre);
  const offPlane = Math.abs(dot3(d, n)) / Math.sqrt(nn);
  return Math.max(offPlane, Math.abs(len(d) - radius)) / Math.max(radius, 1);
}

/** A unit quaternion whose image stays within 20 (w > −0.99): the properties' tolerances are relative to 1. */
const nearQuat = unitQuat.filter((q) => q[3] > -0.99);

describe('s3.project: the closed forms', () => {
  it('puts the identity at the origin', () => {
    expect(s3.project([0, 0, 0, 1])).toEqual([0, 0, 0]);
  });
  it('puts the rotation by θ about n at tan(θ/4) n (three.js builds q)', () => {
    fc.assert(
      fc.property(unitVec3, fc.double({ min: -700, max: 700, noNaN: true }), (n, deg) => {
        const theta = (deg * Math.PI) / 180;
        const t = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...n), theta);
        const expected = n.map((x) => x * Math.tan(theta / 4));
        expect(maxDiff(s3.project([t.x, t.y, t.z, t.w]), expected)).toBeLessThan(
          1e-12 * Math.max(1, len(expected as unknown as Vec3)),
        );
      }),
    );
  });
  it('gives |p|² = (1 − w)/(1 + w): |p| = 1 exactly when w = 0 (the half turns), inside when w > 0', () => {
    fc.assert(
      fc.property(nearQuat, (q) => {
        const r = len(s3.project(q)!);
        expect(Math.abs(r * r - (1 - q[3]) / (1 + q[3]))).toBeLessThan(1e-12 * Math.max(1, r * r));
      }),
    );
    expect(len(s3.project([0, 0.6, 0.8, 0])!)).toBe(1);
  });
  it('turns q1 = (0, 0, 0.866, 0.5) into (0, 0, 0.577) and −q1 into (0, 0, −1.732)', () => {
    const u = quat.normalize([0, 0, 0.866, 0.5]);
    expect(s3.project(u)![2]).toBeCloseTo(0.577, 3);
    expect(s3.project(quat.negate(u))![2]).toBeCloseTo(-1.732, 3);
  });
  it('has no image at q = −1 (null), and refuses a non-finite q', () => {
    expect(s3.project([0, 0, 0, -1])).toBeNull();
    expect(() => s3.project([0, 0, Number.NaN, 1])).toThrow(RangeError);
    expect(() => s3.project([1, 2, 3] as unknown as Quat)).toThrow(/4 finite numbers/);
  });
});

describe('s3.opposite and s3.unproject', () => {
  it('p(−q) = −p(q)/|p(q)|²', () => {
    fc.assert(
      fc.property(
        unitQuat.filter((q) => Math.abs(q[3]) < 0.99),
        (q) => {
          const minus = s3.project([-q[0], -q[1], -q[2], -q[3]])!;
          const p = s3.project(q)!;
          const expected = p.map((x) => -x / dot3(p, p));
          expect(maxDiff(s3.opposite(p), expected)).toBe(0);
          expect(maxDiff(minus, expected)).toBeLessThan(1e-10 * Math.max(1, len(minus)));
        },
      ),
    );
    expect(s3.opposite([0, 0, 0])).toBeNull(); // q = 1: −1 has no image
  });
  it('unproject(project(q)) = q and project(unproject(p)) = p', () => {
    fc.assert(
      fc.property(nearQuat, (q) => {
        expect(maxDiff(s3.unproject(s3.project(q)!), q)).toBeLessThan(1e-13);
      }),
    );
    fc.assert(
      fc.property(fc.tuple(...[0, 1, 2].map(() => fc.double({ min: -50, max: 50, noNaN: true }))), (p) => {
        const back = s3.unproject(p as unknown as Vec3);
        expect(Math.abs(Math.hypot(...back) - 1)).toBeLessThan(1e-15);
        expect(maxDiff(s3.project(back), p)).toBeLessThan(1e-12 * Math.max(1, len(p as unknown as Vec3)));
      }),
    );
    expect(() => s3.unproject([Infinity, 0, 0])).toThrow(RangeError);
  });
});

describe('s3.greatCircle and s3.projectPath', () => {
  const pair = fc.tuple(nearQuat, nearQuat).filter(([a, b]) => Math.abs(quat.dot(a, b)) < 0.999);
  it('holds a and b, and every point of slerp(a, b) and slerp(a, −b), on one circle or line once projected', () => {
    fc.assert(
      fc.property(pair, unitInterval, ([a, b], t) => {
        const circle = s3.greatCircle(a, b, 6);
        expect(maxDiff(circle[0], a)).toBeLessThan(1e-15);
        expect(maxDiff(circle[6], a)).toBeLessThan(1e-14);
        const images = s3.projectPath(circle, 1e4).filter((p): p is Vec3 => p !== null);
        fc.pre(images.length >= 3);
        const [p0, p1, p2] = images as [Vec3, Vec3, Vec3];
        for (const q of [b, quat.slerp(a, b, t, false), quat.slerp(a, quat.negate(b), t, false)]) {
          const p = s3.project(q);
          if (p && len(p) < 100) expect(offCircle(p0, p1, p2, p)).toBeLessThan(1e-7);
        }
      }),
    );
  });
  it('is a line through the origin for the rotations about one axis (the family q(θ) passes through 1 and −1)', () => {
    const n: Vec3 = [0, 0.6, 0.8];
    const path = s3.greatCircle([0, 0, 0, 1], [0, 0.6, 0.8, 0], 8);
    const images = s3.projectPath(path);
    expect(images[4]).toBeNull(); // φ = 180°: q = −1
    for (const p of images) if (p) expect(len(cross(p, n))).toBeLessThan(1e-12 * Math.max(1, len(p)));
    const clipped = s3.projectPath(path, 2); // φ = 135°: |p| = tan(67.5°) ≈ 2.41, off a picture of radius 2
    expect(clipped[3]).toBeNull();
    expect(len(clipped[2]!)).toBeCloseTo(1, 15); // φ = 90°: w = 0, on the unit sphere
  });
  it('refuses b = ±a and a sample count that is not a whole number ≥ 1', () => {
    expect(() => s3.greatCircle([0, 0, 0, 1], [0, 0, 0, 1], 4)).toThrow(RangeError);
    expect(() => s3.greatCircle([0, 0, 0, 1], [0, 0, 0, -1], 4)).toThrow(/b = ±a/);
    expect(() => s3.greatCircle([0, 0, 0, 1], [1, 0, 0, 0], 0)).toThrow(RangeError);
  });
});
