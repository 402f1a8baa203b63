/** three.js and gl-matrix (float64) as independent implementations: we agree on generic inputs. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { glMatrix, mat3 as glMat3, mat4 as glMat4, quat as glQuat } from './gl64';
import { camera, euler, mat3, mat4, quat, vec3, type Mat4, type Vec3 } from '../../src/math';
import {
  eulerToThree,
  mat4FromThree,
  mat4ToThree,
  quatFromThree,
  quatToThree,
  threeOrderOf,
} from '../../src/interop/three';
import { mat4FromGl, mat4ToGl } from '../../src/interop/gl-matrix';
import { angle, maxDiff, property, quatDiff, rotation, unitInterval, unitQuat, unitVec3, vec3In } from './helpers';

const affine: fc.Arbitrary<Mat4> = fc
  .tuple(
    rotation,
    vec3In(5),
    vec3In(2).map((s) => s.map((x) => 0.5 + Math.abs(x)) as unknown as Vec3),
  )
  .map(([r, t, s]) =>
    mat4.compose(
      t,
      mat3.multiply(
        r,
        mat3.fromRows([
          [s[0], 0.3, 0],
          [0, s[1], 0],
          [0.1, 0, s[2]],
        ]),
      ),
    ),
  );
const toDeg = 180 / Math.PI;

describe('three.js', () => {
  it('Euler orders: our 6 intrinsic and 6 extrinsic Tait-Bryan conventions through eulerToThree', () => {
    const tb = euler.CONVENTIONS.filter((c) => !euler.conventionInfo(c).properEuler);
    expect(tb).toHaveLength(12);
    property(fc.tuple(angle, angle, angle), fc.constantFrom(...tb), (e, c) => {
      const three = new THREE.Matrix4().makeRotationFromEuler(eulerToThree(e, c));
      expect(maxDiff(mat4.linearPart(mat4FromThree(three)), mat3.fromEuler(e, c))).toBeLessThanOrEqual(1e-14);
      const tq = new THREE.Quaternion().setFromEuler(eulerToThree(e, c));
      expect(quatDiff(quatFromThree(tq), quat.fromEuler(e, c))).toBeLessThanOrEqual(1e-15 * 4);
    });
    expect(threeOrderOf('xyz')).toEqual({ order: 'ZYX', reversed: true });
    expect(threeOrderOf('ZXZ')).toBeNull();
    expect(() => eulerToThree([0, 0, 0], 'zxz')).toThrow(RangeError);
  });
  it('quaternion ↔ matrix', () => {
    property(unitQuat, (q) => {
      const fromThree = mat4FromThree(new THREE.Matrix4().makeRotationFromQuaternion(quatToThree(q)));
      expect(maxDiff(mat4.linearPart(fromThree), mat3.fromQuat(q))).toBeLessThanOrEqual(1e-15 * 4);
      const back = new THREE.Quaternion().setFromRotationMatrix(mat4ToThree(mat4.fromMat3(mat3.fromQuat(q))));
      expect(quatDiff(quatFromThree(back), quat.fromMat3(mat3.fromQuat(q)))).toBeLessThanOrEqual(1e-15 * 4);
    });
  });
  it('Hamilton product, slerp (outside its lerp threshold), vector rotation', () => {
    property(unitQuat, unitQuat, unitInterval, vec3In(4), (a, b, t, v) => {
      expect(maxDiff(quatFromThree(quatToThree(a).multiply(quatToThree(b))), quat.multiply(a, b))).toBeLessThanOrEqual(
        1e-15 * 4,
      );
      fc.pre(Math.abs(quat.dot(a, b)) < 0.999);
      expect(quatDiff(quatFromThree(quatToThree(a).slerp(quatToThree(b), t)), quat.slerp(a, b, t))).toBeLessThanOrEqual(
        1e-13,
      );
      const tv = new THREE.Vector3(...v).applyQuaternion(quatToThree(a));
      expect(maxDiff([tv.x, tv.y, tv.z], quat.rotate(a, v))).toBeLessThanOrEqual(1e-14);
    });
  });
  it('matrix product, inverse, normal matrix; set() takes rows, .elements is column-major', () => {
    property(affine, affine, (m1, m2) => {
      expect(
        maxDiff(mat4FromThree(mat4ToThree(m1).multiply(mat4ToThree(m2))), mat4.multiply(m1, m2)),
      ).toBeLessThanOrEqual(1e-13);
      expect(maxDiff(mat4FromThree(mat4ToThree(m1).invert()), mat4.invert(m1))).toBeLessThanOrEqual(1e-12);
      const n = new THREE.Matrix3().getNormalMatrix(mat4ToThree(m1));
      // Matrix3.elements is column-major too
      const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => n.elements[3 * c + r]!));
      expect(maxDiff(mat3.fromRows(rows), mat3.normalMatrix(m1))).toBeLessThanOrEqual(1e-12);
      expect(Array.from(mat4ToThree(m1).elements)).toEqual(Array.from(mat4.toColumnMajor(m1)));
    });
  });
  it('lookAt: three.js Matrix4.lookAt is the rotation part of our camera frame', () => {
    property(vec3In(10), vec3In(10), unitVec3, (eye, target, up) => {
      fc.pre(
        vec3.length(vec3.sub(eye, target)) > 1e-2 &&
          vec3.length(vec3.cross(vec3.normalize(vec3.sub(eye, target)), up)) > 1e-2,
      );
      const t = new THREE.Matrix4().lookAt(
        new THREE.Vector3(...eye),
        new THREE.Vector3(...target),
        new THREE.Vector3(...up),
      );
      expect(
        maxDiff(mat4.linearPart(mat4FromThree(t)), mat4.linearPart(camera.frame(eye, target, up))),
      ).toBeLessThanOrEqual(1e-13);
    });
  });
});

describe('gl-matrix (float64)', () => {
  it('runs in float64, including its internal temporaries', () => {
    expect(glMatrix.ARRAY_TYPE).toBe(Array);
    // rotationTo uses module-level temporaries: float32 ones would lose digits here
    const u: Vec3 = vec3.normalize([1, 2, 3]),
      w: Vec3 = vec3.normalize([-2, 0.5, 1]);
    expect(
      quatDiff(
        glQuat.rotationTo(glQuat.create(), [...u], [...w]) as unknown as [number, number, number, number],
        quat.rotationBetween(u, w),
      ),
    ).toBeLessThanOrEqual(1e-15);
  });
  it('matrix product, inverse, normal matrix, lookAt, layout', () => {
    property(affine, affine, vec3In(10), unitVec3, (m1, m2, eye, up) => {
      expect(
        maxDiff(mat4FromGl(glMat4.multiply(glMat4.create(), mat4ToGl(m1), mat4ToGl(m2))), mat4.multiply(m1, m2)),
      ).toBeLessThanOrEqual(1e-13);
      expect(maxDiff(mat4FromGl(glMat4.invert(glMat4.create(), mat4ToGl(m1))!), mat4.invert(m1))).toBeLessThanOrEqual(
        1e-12,
      );
      const n = glMat3.normalFromMat4(glMat3.create(), mat4ToGl(m1))!;
      const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => n[3 * c + r]!));
      expect(maxDiff(mat3.fromRows(rows), mat3.normalMatrix(m1))).toBeLessThanOrEqual(1e-12);
      fc.pre(vec3.length(eye) > 1e-2 && vec3.length(vec3.cross(vec3.normalize(eye), up)) > 1e-2);
      const view = glMat4.lookAt(glMat4.create(), [...eye], [0, 0, 0], [...up]);
      expect(maxDiff(mat4FromGl(view), camera.lookAt(eye, [0, 0, 0], up))).toBeLessThanOrEqual(1e-13);
    });
  });
  it('quaternions: product, slerp, from matrix, from Euler angles (intrinsic, in degrees)', () => {
    const orders = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'] as const;
    property(
      unitQuat,
      unitQuat,
      unitInterval,
      fc.tuple(angle, angle, angle),
      fc.constantFrom(...orders),
      (a, b, t, e, order) => {
        expect(maxDiff(glQuat.multiply(glQuat.create(), [...a], [...b]), quat.multiply(a, b))).toBeLessThanOrEqual(
          1e-15 * 4,
        );
        const m = mat3.fromQuat(a);
        const fromM = glQuat.fromMat3(
          glQuat.create(),
          [0, 1, 2].flatMap((c) => [m[c]!, m[3 + c]!, m[6 + c]!]),
        );
        expect(quatDiff(fromM as unknown as [number, number, number, number], quat.fromMat3(m))).toBeLessThanOrEqual(
          1e-15 * 4,
        );
        const ge = glQuat.fromEuler(glQuat.create(), e[0] * toDeg, e[1] * toDeg, e[2] * toDeg, order);
        const upper = order.toUpperCase() as 'XYZ';
        const inOrder = [...upper].map((l) => e['XYZ'.indexOf(l)]!) as unknown as Vec3;
        expect(
          quatDiff(ge as unknown as [number, number, number, number], quat.fromEuler(inOrder, upper)),
        ).toBeLessThanOrEqual(1e-14);
        fc.pre(Math.abs(quat.dot(a, b)) < 0.999);
        const gs = glQuat.slerp(glQuat.create(), [...a], [...b], t);
        expect(quatDiff(gs as unknown as [number, number, number, number], quat.slerp(a, b, t))).toBeLessThanOrEqual(
          1e-13,
        );
      },
    );
  });
});
