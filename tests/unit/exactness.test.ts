/**
 * Where the peers lose digits, we must not. Each expected value is a closed form derived here
 * (not our own code); each block also shows that a peer misses it, so the test discriminates.
 */
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { glMatrix, quat as glQuat, vec3 as glVec3 } from './gl64';
import {
  axisAngle,
  euler,
  mat3,
  quat,
  vec3,
  type EulerConvention,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../src/math';
import { expectSlerpOnArc, maxDiff, qAxisAngle, quatDiff, seeded, unit } from './helpers';

/** Closed form: Rodrigues' matrix, written out. */
const rodrigues = (n: Vec3, theta: number): Mat3 => {
  const c = Math.cos(theta),
    s = Math.sin(theta),
    t = 2 * Math.sin(theta / 2) ** 2;
  const [x, y, z] = n;
  return mat3.fromRows([
    [c + x * x * t, x * y * t - z * s, x * z * t + y * s],
    [x * y * t + z * s, c + y * y * t, y * z * t - x * s],
    [x * z * t - y * s, y * z * t + x * s, c + z * z * t],
  ]);
};
const rotationAngle = (q: Quat) => 2 * Math.atan2(Math.hypot(q[0], q[1], q[2]), Math.abs(q[3]));

describe('quat.slerp is exact where peers switch to lerp', () => {
  const n = unit([1, 2, 3]);
  const start = 0.7;
  const ts = [0, 1e-3, 0.1, 0.25, 1 / 3, 0.5, 0.77, 0.9, 1];
  // "x rad apart": the rotation angle between the two orientations (4D angle x/2).
  for (const apart of [0.06, 2.5e-3, 1e-8]) {
    it(`between quaternions ${apart} rad apart: error ≤ 1e-15`, () => {
      expectSlerpOnArc(n, start, apart, ts);
    });
  }
  it('between q and nearly −q (dot = −1 + 1e-10) with shortestPath: error ≤ 1e-15', () => {
    const apart = 2 * Math.acos(1 - 1e-10);
    const a = qAxisAngle(n, start),
      b = quat.negate(qAxisAngle(n, start + apart));
    expect(quat.dot(a, b)).toBeCloseTo(-1 + 1e-10, 15);
    for (const t of ts)
      expect(maxDiff(quat.slerp(a, b, t), qAxisAngle(n, start + t * apart))).toBeLessThanOrEqual(1e-15);
  });
  it('where three.js (0.06 rad) and gl-matrix (2.5e-3 rad) lose more than 1e-8', () => {
    const three = (x: Quat) => new THREE.Quaternion(...x);
    const a = qAxisAngle(n, start),
      b = qAxisAngle(n, start + 0.06);
    const t3 = three(a).slerp(three(b), 0.3);
    expect(maxDiff([t3.x, t3.y, t3.z, t3.w], qAxisAngle(n, start + 0.3 * 0.06))).toBeGreaterThan(1e-8);
    const a2 = qAxisAngle(n, start),
      b2 = qAxisAngle(n, start + 2.5e-3);
    const g = glQuat.slerp(glQuat.create(), [...a2], [...b2], 0.3);
    expect(glMatrix.ARRAY_TYPE).toBe(Array);
    expect(maxDiff(g, qAxisAngle(n, start + 0.3 * 2.5e-3))).toBeGreaterThan(1e-8);
  });
});

/** A rotation by an exact number of quarter turns about a basis axis: entries exactly 0 and ±1. */
function quarterTurns(axis: number, turns: number): Mat3 {
  const c = [1, 0, -1, 0][turns % 4]!,
    s = [0, 1, 0, -1][turns % 4]!;
  const rows = [
    [1, 0, 0],
    [0, c, -s],
    [0, s, c],
  ];
  const perm = [
    [0, 1, 2],
    [2, 0, 1],
    [1, 2, 0],
  ][axis]!; // move the x-rotation pattern to the axis
  return mat3.fromRows(perm.map((r) => perm.map((k) => rows[r]![k]!)));
}
const ELEMENTARY = [mat3.rotationX, mat3.rotationY, mat3.rotationZ];

describe('euler.fromMat3 rebuilds the matrix at and near gimbal lock, in all 24 conventions', () => {
  const outer = [
    [0.3, -1.1],
    [2.9, 0.4],
    [-3.1, 3.1],
    [0, 1.234],
  ] as const;
  for (const convention of euler.CONVENTIONS) {
    const info = euler.conventionInfo(convention);
    const locks = info.properEuler ? [0, Math.PI] : [Math.PI / 2, -Math.PI / 2];
    it(`${convention}: exactly at lock (entries exactly 0 and ±1), error ≤ 1e-14`, () => {
      for (const lockTurns of info.properEuler ? [0, 2] : [1, 3]) {
        for (const [a0, a2] of outer) {
          const e = [
            ELEMENTARY[info.axes[0]]!(a0),
            quarterTurns(info.axes[1], lockTurns),
            ELEMENTARY[info.axes[2]]!(a2),
          ];
          const m = info.intrinsic
            ? mat3.multiply(mat3.multiply(e[0]!, e[1]!), e[2]!)
            : mat3.multiply(mat3.multiply(e[2]!, e[1]!), e[0]!);
          const angles = euler.fromMat3(m, convention);
          expect(maxDiff(mat3.fromEuler(angles, convention), m)).toBeLessThanOrEqual(1e-14);
        }
      }
    });
    for (const offset of [0, 1e-12, 1e-7, -1e-7, 1e-4, -1e-4]) {
      it(`${convention}: ${offset} rad from lock, error ≤ 1e-14, angles in range`, () => {
        for (const lock of locks) {
          for (const [a0, a2] of outer) {
            const m = mat3.fromEuler([a0, lock + offset, a2], convention);
            const angles = euler.fromMat3(m, convention);
            expect(maxDiff(mat3.fromEuler(angles, convention), m)).toBeLessThanOrEqual(1e-14);
            const [lo, hi] = info.properEuler ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
            expect(angles[1]).toBeGreaterThanOrEqual(lo);
            expect(angles[1]).toBeLessThanOrEqual(hi);
            for (const k of [0, 2]) expect(Math.abs(angles[k]!)).toBeLessThanOrEqual(Math.PI);
          }
        }
      });
    }
  }
  it('where three.js is off by more than 1e-5 at 1e-4 from lock', () => {
    const m = mat3.fromEuler([0.3, Math.PI / 2 - 1e-4, -1.1], 'XYZ');
    const e = new THREE.Euler().setFromRotationMatrix(
      new THREE.Matrix4().set(m[0]!, m[1]!, m[2]!, 0, m[3]!, m[4]!, m[5]!, 0, m[6]!, m[7]!, m[8]!, 0, 0, 0, 0, 1),
      'XYZ',
    );
    expect(maxDiff(mat3.fromEuler([e.x, e.y, e.z], 'XYZ'), m)).toBeGreaterThan(1e-5);
  });
});

describe('axisAngle.fromQuat keeps small angles', () => {
  for (const theta of [1e-4, 1e-10]) {
    it(`at angle ${theta}: the rotation rebuilds to ≤ 1e-15`, () => {
      for (const n of [unit([1, 2, 3]), unit([0, 0, 1]), unit([-3, 1, 0.5])]) {
        const { axis, angle } = axisAngle.fromQuat(qAxisAngle(n, theta));
        expect(maxDiff(rodrigues(axis, angle), rodrigues(n, theta))).toBeLessThanOrEqual(1e-15);
        expect(maxDiff(axis, n)).toBeLessThanOrEqual(1e-15);
        expect(Math.abs(angle - theta) / theta).toBeLessThanOrEqual(1e-15);
      }
    });
  }
  it('where three.js forces the axis to x and is off by more than 1e-5', () => {
    const n = unit([1, 2, 3]);
    const v = new THREE.Vector4().setAxisAngleFromQuaternion(new THREE.Quaternion(...qAxisAngle(n, 1e-4)));
    expect(maxDiff([v.x, v.y, v.z], n)).toBeGreaterThan(1e-5);
  });
});

describe('quat.rotationBetween takes the minimal arc, even for nearly opposite vectors', () => {
  const starts = [unit([1, 2, 3]), [1, 0, 0] as Vec3, unit([-0.2, 0.9, 0.1]), unit([5, -1, 1e-3])];
  /** u2 = u1 turned by θ about a unit axis m ⟂ u1, in closed form: cos θ u1 + sin θ m × u1. */
  const turned = (u1: Vec3, theta: number): Vec3 => {
    const m = unit(vec3.cross(u1, unit([0.3, -0.5, 0.8])));
    return vec3.add(vec3.scale(u1, Math.cos(theta)), vec3.scale(vec3.cross(m, u1), Math.sin(theta)));
  };
  it('opposite vectors: R u1 = u2 with angle π, about an axis perpendicular to u1', () => {
    for (const u1 of starts) {
      const u2 = vec3.scale(u1, -1);
      const q = quat.rotationBetween(u1, u2);
      expect(maxDiff(quat.rotate(q, u1), u2)).toBeLessThanOrEqual(1e-15);
      expect(rotationAngle(q)).toBe(Math.PI);
      expect(Math.abs(vec3.dot([q[0], q[1], q[2]], u1))).toBeLessThanOrEqual(1e-16);
    }
  });
  for (const theta of [Math.PI - 1e-9, Math.PI - 1e-3, 1e-9, 1]) {
    it(`vectors ${theta} rad apart: R u1 = u2 to ≤ 1e-15, angle = ${theta} to ≤ 1e-15`, () => {
      for (const u1 of starts) {
        for (const scale of [1, 3.7e-3]) {
          const u2 = turned(u1, theta);
          const q = quat.rotationBetween(vec3.scale(u1, scale), vec3.scale(u2, 1 / scale));
          expect(maxDiff(quat.rotate(q, u1), u2)).toBeLessThanOrEqual(1e-15);
          expect(Math.abs(rotationAngle(q) - theta)).toBeLessThanOrEqual(1e-15);
        }
      }
    });
  }
  it('nearly opposite with a subnormal component (found by fast-check): still exact', () => {
    const q = quat.rotationBetween([0, 0, -1e-3], [0, 5e-324, 1e-3]);
    expect(maxDiff(quat.rotate(q, [0, 0, -1]), [0, 0, 1])).toBeLessThanOrEqual(1e-15);
    // two subnormal components: the axis length has few significant bits unless scaled up first
    const r = quat.rotationBetween([-1e-3, 0, 0], [1e-3, -5e-324, 5e-324]);
    expect(Math.abs(quat.norm(r) - 1)).toBeLessThanOrEqual(2.3e-16);
    expect(maxDiff(quat.rotate(r, [-1, 0, 0]), [1, 0, 0])).toBeLessThanOrEqual(1e-15);
  });
  it('nearly the same direction with a subnormal component (found by fast-check): a finite axis, the tiny angle', () => {
    const aa = axisAngle.between([0, 0, -1e-3], [0, 5e-324, -1e-3]);
    expect(maxDiff(aa.axis, [1, 0, 0])).toBe(0);
    expect(aa.angle).toBeGreaterThan(4e-321);
    expect(aa.angle).toBeLessThan(6e-321);
  });
  it('vec3.normalize and quat.normalize of subnormal inputs give unit results', () => {
    for (const v of [
      [5e-324, 5e-324, 0],
      [3e-320, -7e-321, 1e-322],
      [1e-310, 1e-310, 1e-310],
    ] as Vec3[]) {
      expect(Math.abs(vec3.length(vec3.normalize(v)) - 1)).toBeLessThanOrEqual(2.3e-16);
    }
    expect(maxDiff(vec3.normalize([5e-324, 5e-324, 0]), [Math.SQRT1_2, Math.SQRT1_2, 0])).toBeLessThanOrEqual(1.2e-16);
    expect(Math.abs(quat.norm(quat.normalize([5e-324, 0, 5e-324, 1e-323])) - 1)).toBeLessThanOrEqual(2.3e-16);
  });
  it('where gl-matrix is off by more than 1e-4 at π − 1e-3', () => {
    const u1 = unit([1, 2, 3]),
      u2 = turned(u1, Math.PI - 1e-3);
    const g = glQuat.rotationTo(glQuat.create(), [...u1], [...u2]);
    const moved = glVec3.transformQuat(glVec3.create(), [...u1], g);
    expect(maxDiff(moved, u2)).toBeGreaterThan(1e-4);
  });
});

describe('quat.fromMat3 is exact at and near angle π', () => {
  const axes = { x: [1, 0, 0] as Vec3, '(1,1,0)/√2': unit([1, 1, 0]), '(1,1,1)/√3': unit([1, 1, 1]) };
  for (const [name, n] of Object.entries(axes)) {
    for (const [label, theta] of [
      ['π', Math.PI],
      ['π − 1e-9', Math.PI - 1e-9],
      ['π/2', Math.PI / 2],
      ['1e-9', 1e-9],
    ] as const) {
      it(`angle ${label} about ${name}: ≤ 1e-15`, () => {
        expect(quatDiff(quat.fromMat3(rodrigues(n, theta)), qAxisAngle(n, theta))).toBeLessThanOrEqual(1e-15);
      });
    }
  }
  it("where the lecture's r = √(1 + trace) alone loses everything at π", () => {
    const m = rodrigues(unit([1, 1, 1]), Math.PI - 1e-9);
    const r = Math.sqrt(1 + m[0]! + m[4]! + m[8]!);
    const lecture: Quat = [(m[7]! - m[5]!) / (2 * r), (m[2]! - m[6]!) / (2 * r), (m[3]! - m[1]!) / (2 * r), r / 2];
    expect(quatDiff(lecture, qAxisAngle(unit([1, 1, 1]), Math.PI - 1e-9))).toBeGreaterThan(1e-9);
  });
});

describe('10⁶ composed random small rotations stay rotations when renormalized as conventions.md advises', () => {
  const steps = 1_000_000;
  const random = seeded(7);
  const small = () => {
    const n = unit([random() - 0.5, random() - 0.5, random() - 0.5]);
    return { n, theta: 0.02 * random() };
  };
  it('matrices with mat3.orthonormalize every 1000 products: RᵀR − I ≤ 1e-13, same as the quaternion route', () => {
    let m = mat3.identity();
    let q = quat.identity();
    for (let i = 1; i <= steps; i++) {
      const { n, theta } = small();
      m = mat3.multiply(m, rodrigues(n, theta));
      q = quat.normalize(quat.multiply(q, qAxisAngle(n, theta)));
      if (i % 1000 === 0) m = mat3.orthonormalize(m);
    }
    expect(mat3.orthogonalityError(m)).toBeLessThanOrEqual(1e-13);
    expect(Math.abs(mat3.determinant(m) - 1)).toBeLessThanOrEqual(1e-13);
    expect(mat3.orthogonalityError(mat3.fromQuat(q))).toBeLessThanOrEqual(1e-13);
    expect(maxDiff(m, mat3.fromQuat(q))).toBeLessThanOrEqual(1e-9);
  }, 60_000); // 10⁶ steps: about 2 s alone, several times that on a loaded machine
});

export type { EulerConvention };

describe('quat.fromMat3Shortcut is the slide’s r = √(1 + trace), kept to show where it fails', () => {
  it('agrees with the closed form (n sin(θ/2), cos(θ/2)) away from angle π', () => {
    const random = seeded(11);
    for (let i = 0; i < 1000; i++) {
      const n = unit([random() - 0.5, random() - 0.5, random() - 0.5]);
      const theta = random() * 2.5; // trace ≥ 1 + 2 cos 2.5 > −1
      const { q, r, trace } = quat.fromMat3Shortcut(rodrigues(n, theta));
      expect(trace).toBeCloseTo(1 + 2 * Math.cos(theta), 12);
      expect(r).toBeCloseTo(2 * Math.cos(theta / 2), 12);
      expect(quatDiff(q, qAxisAngle(n, theta))).toBeLessThan(1e-12);
    }
  });
  it('loses digits as the angle nears π, and divides 0 by 0 at angle = π (fromMat3 does not)', () => {
    const n = unit([1, 2, 3]);
    const near = quatDiff(quat.fromMat3Shortcut(rodrigues(n, Math.PI - 1e-6)).q, qAxisAngle(n, Math.PI - 1e-6));
    expect(near).toBeGreaterThan(1e-12);
    expect(quatDiff(quat.fromMat3(rodrigues(n, Math.PI - 1e-6)), qAxisAngle(n, Math.PI - 1e-6))).toBeLessThan(1e-15);
    const halfTurn = quat.fromMat3Shortcut(
      mat3.fromRows([
        [-1, 0, 0],
        [0, -1, 0],
        [0, 0, 1],
      ]),
    );
    expect(halfTurn.r).toBe(0);
    expect(halfTurn.q.slice(0, 3).every(Number.isNaN)).toBe(true);
  });
});
