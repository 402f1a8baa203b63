/** fast-check properties over thousands of random rotations. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { arcball, axisAngle, camera, euler, mat3, mat4, quat, vec3, type Mat3, type Quat } from '../../src/math';
import {
  angle,
  angleDiff,
  maxDiff,
  property,
  quatDiff,
  rotation,
  unitInterval,
  unitQuat,
  unitVec3,
  vec3In,
} from './helpers';

const convention = fc.constantFrom(...euler.CONVENTIONS);

describe('rotations are rotations', () => {
  it('RᵀR = I and det R = 1 for every representation', () => {
    property(unitQuat, fc.tuple(angle, angle, angle), convention, unitVec3, angle, (q, e, c, n, a) => {
      for (const r of [mat3.fromQuat(q), mat3.fromEuler(e, c), mat3.fromAxisAngle(n, a)]) {
        expect(mat3.orthogonalityError(r)).toBeLessThanOrEqual(1e-15 * 8);
        expect(Math.abs(mat3.determinant(r) - 1)).toBeLessThanOrEqual(1e-15 * 8);
        expect(mat3.isRotation(r)).toBe(true);
      }
    });
  });
  it('q ≡ −q: same matrix, same Euler angles, same axis-angle, same rotated vector', () => {
    property(unitQuat, convention, vec3In(10), (q, c, v) => {
      const p = quat.negate(q);
      expect(maxDiff(mat3.fromQuat(p), mat3.fromQuat(q))).toBe(0);
      expect(maxDiff(quat.rotate(p, v), quat.rotate(q, v))).toBe(0);
      // the same angles, up to 2π: at a half turn an outer angle may come out as −π+ε for q and π for −q
      expect(angleDiff(euler.fromQuat(p, c), euler.fromQuat(q, c))).toBeLessThanOrEqual(1e-12);
      const a = axisAngle.fromQuat(p),
        b = axisAngle.fromQuat(q);
      expect(maxDiff(a.axis, b.axis) + Math.abs(a.angle - b.angle)).toBeLessThanOrEqual(1e-15);
    });
  });
  it('q ≡ −q at angle = π (found by fast-check): outer angles at the ±π cut, the same rotation', () => {
    const q: Quat = [-0, 0.9999999999999948, 1.019738423044555e-7, -1.420475453758124e-9];
    const a = euler.fromQuat(q, 'XYZ'),
      b = euler.fromQuat(quat.negate(q), 'XYZ');
    expect(Math.abs(a[2] - b[2])).toBeCloseTo(2 * Math.PI, 12); // −π+ε and π
    expect(angleDiff(a, b)).toBeLessThanOrEqual(1e-15);
    expect(maxDiff(mat3.fromEuler(a, 'XYZ'), mat3.fromEuler(b, 'XYZ'))).toBeLessThanOrEqual(1e-15);
    for (const x of [...a, ...b]) expect(Math.abs(x)).toBeLessThanOrEqual(Math.PI);
  });
  it('the Hamilton product is associative, not commutative, and composes like matrices', () => {
    property(unitQuat, unitQuat, unitQuat, (a, b, c) => {
      expect(maxDiff(quat.multiply(quat.multiply(a, b), c), quat.multiply(a, quat.multiply(b, c)))).toBeLessThanOrEqual(
        1e-15 * 4,
      );
      expect(
        maxDiff(mat3.fromQuat(quat.multiply(a, b)), mat3.multiply(mat3.fromQuat(a), mat3.fromQuat(b))),
      ).toBeLessThanOrEqual(1e-14);
    });
    const qx = quat.fromAxisAngle([1, 0, 0], Math.PI / 2),
      qy = quat.fromAxisAngle([0, 1, 0], Math.PI / 2);
    expect(quatDiff(quat.multiply(qx, qy), quat.multiply(qy, qx))).toBeGreaterThan(0.5);
  });
  it("the lecture's algebra: i² = j² = k² = ijk = −1, ij = k, jk = i, ki = j", () => {
    const i: Quat = [1, 0, 0, 0],
      j: Quat = [0, 1, 0, 0],
      k: Quat = [0, 0, 1, 0],
      minusOne: Quat = [0, 0, 0, -1];
    const same = (a: Quat, b: Quat) => expect(maxDiff(a, b)).toBe(0);
    for (const x of [i, j, k]) same(quat.multiply(x, x), minusOne);
    same(quat.multiply(quat.multiply(i, j), k), minusOne);
    same(quat.multiply(i, j), k);
    same(quat.multiply(j, k), i);
    same(quat.multiply(k, i), j);
    same(quat.multiply(j, i), quat.negate(k));
  });
});

describe('every conversion round-trips among the four representations', () => {
  it('quaternion → matrix → quaternion, axis-angle, Euler (24 conventions) → back', () => {
    property(unitQuat, convention, (q, c) => {
      const m = mat3.fromQuat(q);
      expect(quatDiff(quat.fromMat3(m), q)).toBeLessThanOrEqual(1e-15 * 4);
      const aa = axisAngle.fromQuat(q);
      expect(quatDiff(quat.fromAxisAngle(aa.axis, aa.angle), q)).toBeLessThanOrEqual(1e-15 * 4);
      expect(maxDiff(mat3.fromAxisAngle(aa.axis, aa.angle), m)).toBeLessThanOrEqual(1e-14);
      const e = euler.fromQuat(q, c);
      expect(quatDiff(quat.fromEuler(e, c), q)).toBeLessThanOrEqual(1e-14);
      expect(maxDiff(mat3.fromEuler(euler.fromMat3(m, c), c), m)).toBeLessThanOrEqual(1e-14);
      const aaM = axisAngle.fromMat3(m);
      expect(maxDiff(mat3.fromAxisAngle(aaM.axis, aaM.angle), m)).toBeLessThanOrEqual(1e-14);
    });
  });
  it('Euler angles → quaternion → Euler angles gives the same angles off gimbal lock', () => {
    property(fc.tuple(angle, angle, angle), convention, (e, c) => {
      const info = euler.conventionInfo(c);
      const middle = info.properEuler ? Math.abs(e[1]) : e[1] / 2; // into the middle angle's range
      const angles = [e[0], middle, e[2]] as const;
      fc.pre(
        euler.distanceToGimbalLock(angles, c) > 1e-3 &&
          Math.abs(Math.abs(e[0]) - Math.PI) > 1e-9 &&
          Math.abs(Math.abs(e[2]) - Math.PI) > 1e-9,
      );
      expect(maxDiff(euler.fromQuat(quat.fromEuler(angles, c), c), angles)).toBeLessThanOrEqual(1e-10);
    });
  });
  it('quat.fromEuler and mat3.fromEuler agree; euler ranges hold', () => {
    property(fc.tuple(angle, angle, angle), convention, (e, c) => {
      expect(maxDiff(mat3.fromQuat(quat.fromEuler(e, c)), mat3.fromEuler(e, c))).toBeLessThanOrEqual(1e-14);
      const back = euler.fromMat3(mat3.fromEuler(e, c), c);
      const [lo, hi] = euler.conventionInfo(c).properEuler ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
      expect(back[1] >= lo && back[1] <= hi).toBe(true);
      expect(back[0] > -Math.PI && back[0] <= Math.PI && back[2] > -Math.PI && back[2] <= Math.PI).toBe(true);
    });
  });
  it('the Jacobian of the Euler map has determinant ±cos a1 (Tait-Bryan) or ±sin a1 (proper)', () => {
    property(fc.tuple(angle, angle, angle), convention, (e, c) => {
      const det = Math.abs(mat3.determinant(euler.jacobian(e, c)));
      const expected = Math.abs(euler.conventionInfo(c).properEuler ? Math.sin(e[1]) : Math.cos(e[1]));
      expect(det).toBeCloseTo(expected, 12);
      // and its columns are the rates: R(a + h e_i) Rᵀ ≈ I + h [J_i]×
      const h = 1e-6,
        i = 1;
      const bumped = [...e] as [number, number, number];
      bumped[i] += h;
      const d = mat3.multiply(mat3.fromEuler(bumped, c), mat3.transpose(mat3.fromEuler(e, c)));
      const omega = [(d[7]! - d[5]!) / (2 * h), (d[2]! - d[6]!) / (2 * h), (d[3]! - d[1]!) / (2 * h)];
      const J = euler.jacobian(e, c);
      expect(maxDiff(omega, [J[i]!, J[3 + i]!, J[6 + i]!])).toBeLessThanOrEqual(1e-6);
    });
  });
});

/** W·diag(σ)·Vᵀ: every invertible matrix, with its conditioning bounded (σ ∈ [0.1, 3]) and either sign of det. */
const sigma = fc.double({ min: 0.1, max: 3, noNaN: true });
const invertibleWithSign = (signs: number[]) =>
  fc.tuple(rotation, rotation, sigma, sigma, sigma, fc.constantFrom(...signs)).map(([w, v, s0, s1, s2, sign]) =>
    mat3.multiply(
      mat3.multiply(
        w,
        mat3.fromRows([
          [s0, 0, 0],
          [0, s1, 0],
          [0, 0, sign * s2],
        ]),
      ),
      mat3.transpose(v),
    ),
  );
const generalMat3 = invertibleWithSign([1, -1]);
const positiveDetMat3 = invertibleWithSign([1]);

describe('interpolation', () => {
  it('slerp has constant angular speed along the shortest arc', () => {
    property(unitQuat, unitQuat, unitInterval, unitInterval, (a, b, t, u) => {
      const total = quat.angleBetween(a, b);
      fc.pre(total < Math.PI - 1e-6);
      const qt = quat.slerp(a, b, t),
        qu = quat.slerp(a, b, u);
      expect(Math.abs(quat.norm(qt) - 1)).toBeLessThanOrEqual(1e-15 * 4);
      expect(quat.angleBetween(qt, qu)).toBeCloseTo(Math.abs(t - u) * total, 10);
      expect(quat.angleBetween(a, qt)).toBeCloseTo(t * total, 10);
    });
  });
  it('nlerp stays on the same great arc as slerp (same points, another speed)', () => {
    property(unitQuat, unitQuat, unitInterval, (a, b, t) => {
      fc.pre(quat.angleBetween(a, b) < Math.PI - 1e-6);
      const n = quat.nlerp(a, b, t);
      const bb = quat.dot(a, b) < 0 ? quat.negate(b) : b;
      // n lies in the plane of a and bb: it is slerp at the parameter of its own angle
      const omega = quat.angleBetween(a, bb);
      fc.pre(omega > 1e-6);
      const s = quat.angleBetween(a, n) / omega;
      expect(quatDiff(n, quat.slerp(a, bb, s))).toBeLessThanOrEqual(1e-9);
    });
  });
  it('nlerp and slerp hit both ends; shortestPath chooses between b and −b', () => {
    property(unitQuat, unitQuat, (a, b) => {
      for (const f of [quat.slerp, quat.nlerp]) {
        expect(quatDiff(f(a, b, 0), a)).toBeLessThanOrEqual(1e-15 * 2);
        expect(quatDiff(f(a, b, 1), b)).toBeLessThanOrEqual(1e-15 * 2);
      }
      // the midpoint is the normalized sum: of a and b along the long way, of a and ±b along the short one
      const bb = quat.dot(a, b) < 0 ? quat.negate(b) : b;
      fc.pre(quat.norm([a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]) > 1e-6);
      const sum = (x: Quat, y: Quat) => quat.normalize([x[0] + y[0], x[1] + y[1], x[2] + y[2], x[3] + y[3]]);
      expect(maxDiff(quat.slerp(a, b, 0.5, false), sum(a, b))).toBeLessThanOrEqual(1e-9);
      expect(maxDiff(quat.slerp(a, b, 0.5, true), sum(a, bb))).toBeLessThanOrEqual(1e-12);
    });
  });
  it('interpolateAffine gives M1 at 0 and M2 at 1', () => {
    const affine = fc.tuple(generalMat3, vec3In(5)).map(([l, t]) => mat4.compose(t, l));
    property(affine, affine, (m1, m2) => {
      expect(maxDiff(mat4.interpolateAffine(m1, m2, 0), m1)).toBeLessThanOrEqual(1e-12);
      expect(maxDiff(mat4.interpolateAffine(m1, m2, 1), m2)).toBeLessThanOrEqual(1e-12);
    });
  });
});

describe('polar decomposition M = R D', () => {
  /** Eigenvalues of a symmetric 3×3 matrix in closed form (Smith 1961), independent of our SVD. */
  const eigenvaluesOfSymmetric = (d: Mat3) => {
    const [d00, d01, d02, , d11, d12, , , d22] = d as unknown as [
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
    ];
    const q = (d00 + d11 + d22) / 3;
    const p = Math.sqrt(((d00 - q) ** 2 + (d11 - q) ** 2 + (d22 - q) ** 2 + 2 * (d01 ** 2 + d02 ** 2 + d12 ** 2)) / 6);
    if (p === 0) return [q, q, q];
    const b = mat3.unsafeFromArray(d.map((x, i) => (x - (i % 4 === 0 ? q : 0)) / p));
    const phi = Math.acos(Math.min(1, Math.max(-1, mat3.determinant(b) / 2))) / 3;
    const l1 = q + 2 * p * Math.cos(phi),
      l3 = q + 2 * p * Math.cos(phi + (2 * Math.PI) / 3);
    return [l1, 3 * q - l1 - l3, l3];
  };
  it('R·D = M, R a rotation, D symmetric, PSD when det > 0 (one negative eigenvalue when det < 0)', () => {
    property(generalMat3, (m) => {
      const { R, D } = mat3.polar(m);
      const scale = Math.max(1, ...m.map(Math.abs));
      expect(maxDiff(mat3.multiply(R, D), m)).toBeLessThanOrEqual(1e-13 * scale);
      expect(mat3.isRotation(R, 1e-13)).toBe(true);
      expect(maxDiff(D, mat3.transpose(D))).toBe(0);
      const det = mat3.determinant(m);
      const negative = eigenvaluesOfSymmetric(D).filter((x) => x < -1e-12 * scale).length;
      expect(negative).toBe(det > 1e-9 ? 0 : det < -1e-9 ? 1 : negative);
    });
  });
  it('R is the nearest rotation: no random rotation is closer to M', () => {
    property(generalMat3, rotation, (m, other) => {
      const { R } = mat3.polar(m);
      const dist = (a: Mat3) => a.reduce((s, x, i) => s + (x - m[i]!) ** 2, 0);
      expect(dist(R)).toBeLessThanOrEqual(dist(other) + 1e-12);
    });
  });
  it("the lecture's iteration R ← ½(R + R⁻ᵀ) converges to the same R when det > 0", () => {
    property(positiveDetMat3, (m) => {
      const steps = mat3.polarIteration(m);
      expect(maxDiff(steps.at(-1)!, mat3.polar(m).R)).toBeLessThanOrEqual(1e-12);
      expect(steps.length).toBeLessThan(60);
    });
  });
  it('handles rank-deficient and zero matrices', () => {
    for (const m of [
      mat3.fromRows([
        [1, 2, 3],
        [2, 4, 6],
        [0, 0, 1],
      ]),
      mat3.fromRows([
        [1, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
      ]),
      mat3.fromRows([
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
      ]),
    ]) {
      const { R, D } = mat3.polar(m);
      expect(mat3.isRotation(R, 1e-13)).toBe(true);
      expect(maxDiff(mat3.multiply(R, D), m)).toBeLessThanOrEqual(1e-13);
    }
  });
});

describe('transforms', () => {
  it('normalMatrix keeps normals perpendicular to transformed tangents', () => {
    property(generalMat3, unitVec3, unitVec3, vec3In(3), (l, n, w, t) => {
      const tangent = vec3.cross(n, w); // ⟂ n
      fc.pre(vec3.length(tangent) > 1e-3);
      const m4 = mat4.compose(t, l);
      const n2 = mat3.transformVector(mat3.normalMatrix(m4), n);
      const t2 = mat4.transformDirection(m4, tangent);
      expect(Math.abs(vec3.dot(n2, t2)) / (vec3.length(n2) * vec3.length(t2))).toBeLessThanOrEqual(1e-12);
    });
  });
  it('cofactor is det(M) (M⁻¹)ᵀ, and Mᵀ C = det(M) I for every M', () => {
    property(generalMat3, (m) => {
      const c = mat3.cofactor(m);
      const det = mat3.determinant(m);
      expect(
        maxDiff(c, mat3.fromRows(mat3.toRows(mat3.normalMatrix(mat4.fromMat3(m))).map((r) => r.map((x) => x * det)))),
      ).toBeLessThanOrEqual(1e-12);
      expect(
        maxDiff(
          mat3.multiply(mat3.transpose(m), c),
          mat3.fromRows([
            [det, 0, 0],
            [0, det, 0],
            [0, 0, det],
          ]),
        ),
      ).toBeLessThanOrEqual(1e-12);
    });
  });
  it("cofactor of a matrix flattening space to a plane (rank 2): normals still go to the plane's normal", () => {
    property(rotation, rotation, sigma, sigma, unitVec3, (w, v, s0, s1, n) => {
      const flat = mat3.multiply(
        mat3.multiply(
          w,
          mat3.fromRows([
            [s0, 0, 0],
            [0, s1, 0],
            [0, 0, 0],
          ]),
        ),
        mat3.transpose(v),
      ); // image: span of w's first two columns
      const planeNormal = mat3.transformVector(w, [0, 0, 1]);
      const c = mat3.cofactor(flat);
      expect(Math.abs(mat3.determinant(c))).toBeLessThanOrEqual(1e-12);
      expect(
        maxDiff(
          mat3.multiply(mat3.transpose(flat), c),
          mat3.fromRows([
            [0, 0, 0],
            [0, 0, 0],
            [0, 0, 0],
          ]),
        ),
      ).toBeLessThanOrEqual(1e-12);
      const image = mat3.transformVector(c, n);
      fc.pre(vec3.length(image) > 1e-6);
      expect(vec3.length(vec3.cross(vec3.normalize(image), planeNormal))).toBeLessThanOrEqual(1e-9); // along ± the plane's normal
    });
  });
  it('lookAt sends the eye to the origin and the target onto −Z; frame is its inverse', () => {
    property(vec3In(10), vec3In(10), unitVec3, (eye, target, up) => {
      const toTarget = vec3.sub(target, eye);
      fc.pre(vec3.length(toTarget) > 1e-3 && vec3.length(vec3.cross(vec3.normalize(toTarget), up)) > 1e-3);
      const view = camera.lookAt(eye, target, up);
      expect(maxDiff(mat4.transformPoint(view, eye), [0, 0, 0])).toBeLessThanOrEqual(1e-13);
      const t = mat4.transformPoint(view, target);
      expect(Math.abs(t[0]) + Math.abs(t[1])).toBeLessThanOrEqual(1e-12);
      expect(t[2]).toBeCloseTo(-vec3.length(toTarget), 12);
      expect(mat3.isRotation(mat4.linearPart(view), 1e-14)).toBe(true);
      expect(maxDiff(camera.frame(eye, target, up), mat4.invert(view))).toBeLessThanOrEqual(1e-12);
    });
  });
  it('mat4: invert, multiply, column-major round trip', () => {
    property(rotation, vec3In(5), fc.double({ min: 0.1, max: 10, noNaN: true }), (r, t, s) => {
      const m = mat4.compose(t, mat3.fromRows(mat3.toRows(r).map((row) => row.map((x) => x * s))));
      expect(maxDiff(mat4.multiply(m, mat4.invert(m)), mat4.identity())).toBeLessThanOrEqual(1e-13);
      expect(mat4.fromColumnMajor(mat4.toColumnMajor(m))).toEqual(m);
      expect(mat4.fromRows(mat4.toRows(m))).toEqual(m);
    });
  });
  it('mat3: invert and transpose', () => {
    property(generalMat3, (m) => {
      expect(maxDiff(mat3.multiply(m, mat3.invert(m)), mat3.identity())).toBeLessThanOrEqual(1e-13);
      expect(mat3.transpose(mat3.transpose(m))).toEqual(m);
      expect(mat3.determinant(mat3.transpose(m))).toBeCloseTo(mat3.determinant(m), 12);
    });
  });
});

describe('arcball', () => {
  it('the projection is continuous at d = 1/√2 (sphere meets hyperbola)', () => {
    property(angle, fc.double({ min: -1e-9, max: 1e-9, noNaN: true }), (phi, e) => {
      const d = Math.SQRT1_2;
      const inside = arcball.project([(d - 1e-12) * Math.cos(phi), (d - 1e-12) * Math.sin(phi)]);
      const outside = arcball.project([
        (d + Math.abs(e) + 1e-12) * Math.cos(phi),
        (d + Math.abs(e) + 1e-12) * Math.sin(phi),
      ]);
      expect(maxDiff(inside, outside)).toBeLessThanOrEqual(4e-9);
      expect(inside[2]).toBeCloseTo(Math.SQRT1_2, 11);
    });
  });
  it('rotation(p1, p2) takes the projected p1 to the projected p2', () => {
    const p = fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true }));
    property(p, p, (p1, p2) => {
      const u1 = vec3.normalize(arcball.project(p1)),
        u2 = vec3.normalize(arcball.project(p2));
      expect(maxDiff(quat.rotate(arcball.rotation(p1, p2), u1), u2)).toBeLessThanOrEqual(1e-15 * 4);
    });
  });
});

describe('vectors', () => {
  it('rotationBetween is the smallest rotation: its angle is the angle between the vectors', () => {
    property(vec3In(5), vec3In(5), (u1, u2) => {
      fc.pre(vec3.length(u1) > 1e-3 && vec3.length(u2) > 1e-3);
      const q = quat.rotationBetween(u1, u2);
      const a = vec3.normalize(u1),
        b = vec3.normalize(u2);
      expect(maxDiff(quat.rotate(q, a), b)).toBeLessThanOrEqual(1e-15 * 4);
      const between = Math.atan2(vec3.length(vec3.cross(a, b)), vec3.dot(a, b));
      expect(axisAngle.fromQuat(q).angle).toBeCloseTo(between, 14);
      expect(maxDiff(axisAngle.between(u1, u2).axis, axisAngle.fromQuat(q).axis)).toBe(0);
    });
  });
  it("axisAngle.rotate is Rodrigues' matrix applied, and quat.rotate is q v q*", () => {
    property(vec3In(5), unitVec3, angle, (v, n, a) => {
      expect(maxDiff(axisAngle.rotate(v, n, a), mat3.transformVector(mat3.fromAxisAngle(n, a), v))).toBeLessThanOrEqual(
        1e-14,
      );
      const q = quat.fromAxisAngle(n, a);
      const qvq = quat.multiply(quat.multiply(q, [v[0], v[1], v[2], 0]), quat.conjugate(q));
      expect(maxDiff(quat.rotate(q, v), qvq.slice(0, 3))).toBeLessThanOrEqual(1e-14);
      expect(Math.abs(qvq[3])).toBeLessThanOrEqual(1e-14);
    });
  });
});
