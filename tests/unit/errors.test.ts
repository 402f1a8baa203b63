/** Bad input: a RangeError whose message says what was wrong and what is expected. */
import { describe, expect, it } from 'vitest';
import {
  axisAngle,
  camera,
  euler,
  mat3,
  mat4,
  quat,
  vec3,
  type EulerConvention,
  type Quat,
  type Vec3,
} from '../../src/math';

const rangeError = (f: () => unknown, message: RegExp) => {
  expect(f).toThrow(RangeError);
  expect(f).toThrow(message);
};

describe('bad input gets a RangeError a student understands', () => {
  it('zero or non-finite quaternion', () => {
    for (const q of [
      [0, 0, 0, 0],
      [NaN, 0, 0, 1],
      [Infinity, 0, 0, 1],
    ] as Quat[]) {
      rangeError(() => quat.normalize(q), /cannot be normalized: expected finite components, not all zero/);
      rangeError(() => euler.fromQuat(q, 'XYZ'), /cannot be normalized/);
      rangeError(() => axisAngle.fromQuat(q), /cannot be normalized/);
    }
    expect(quat.normalize([1e200, 1e200, 0, 0])[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(quat.normalize([1e-200, 0, 0, 1e-200])[3]).toBeCloseTo(Math.SQRT1_2, 15);
  });
  it('zero or non-finite axis or vector', () => {
    rangeError(() => quat.fromAxisAngle([0, 0, 0], 1), /rotation axis \(0, 0, 0\) has no direction/);
    rangeError(
      () => mat3.fromAxisAngle([NaN, 1, 0], 1),
      /rotation axis .* has no direction: expected a finite, non-zero vector/,
    );
    rangeError(() => axisAngle.rotate([1, 0, 0], [0, 0, 0], 1), /rotation axis/);
    rangeError(() => quat.fromAxisAngle([1, 0, 0], Infinity), /angle Infinity is not a finite number of radians/);
    rangeError(() => quat.rotationBetween([0, 0, 0], [1, 0, 0]), /first vector \(0, 0, 0\) has no direction/);
    rangeError(() => quat.rotationBetween([1, 0, 0], [0, 0, 0]), /second vector/);
    rangeError(() => vec3.normalize([0, 0, 0]), /has no direction/);
    rangeError(() => axisAngle.between([0, 0, 0], [1, 0, 0]), /first vector/);
  });
  it('singular matrices', () => {
    const flat = mat3.fromRows([
      [1, 2, 3],
      [2, 4, 6],
      [1, 0, 1],
    ]);
    rangeError(() => mat3.invert(flat), /singular \(det = 0\): it flattens space, so it has no inverse/);
    rangeError(() => mat3.normalMatrix(mat4.fromMat3(flat)), /model matrix's 3×3 part is singular/);
    rangeError(() => mat4.invert(mat4.fromMat3(flat)), /4×4 matrix is singular/);
    rangeError(() => mat3.polarIteration(flat), /singular/);
    // nearly flat is singular too; tiny but well-shaped is not
    rangeError(
      () =>
        mat3.invert(
          mat3.fromRows([
            [1, 0, 0],
            [0, 1, 0],
            [1, 1, 1e-16],
          ]),
        ),
      /singular/,
    );
    expect(
      mat3.invert(
        mat3.fromRows([
          [1e-9, 0, 0],
          [0, 1e-9, 0],
          [0, 0, 1e-9],
        ]),
      )[0],
    ).toBeCloseTo(1e9, 0);
  });
  it('malformed matrices', () => {
    rangeError(
      () =>
        mat3.fromRows([
          [1, 0],
          [0, 1],
        ]),
      /exactly 3 rows of 3 numbers/,
    );
    rangeError(
      () =>
        mat3.fromRows([
          [1, 0, 0],
          [0, 1, 0],
          [0, 0, NaN],
        ]),
      /must be a finite number/,
    );
    rangeError(() => mat4.fromRows([[1, 0, 0, 0]]), /exactly 4 rows of 4 numbers/);
    rangeError(() => mat4.fromColumnMajor([1, 2, 3]), /16 numbers, not 3/);
    rangeError(() => quat.fromMat3(mat3.unsafeFromArray([NaN, 0, 0, 0, 1, 0, 0, 0, 1])), /not a rotation/);
  });
  it('unknown Euler convention: the message lists the 24 valid ones', () => {
    for (const bad of ['xxy', 'xYz', '', 'XYZW', 'abc', 'constructor', '__proto__', 'toString']) {
      rangeError(() => euler.parseConvention(bad), /Unknown Euler convention/);
      rangeError(
        () => mat3.fromEuler([0, 0, 0], bad as EulerConvention),
        /XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, .*, zxz, zyz\./,
      );
      rangeError(() => quat.fromEuler([0, 0, 0], bad as EulerConvention), /Unknown Euler convention/);
      rangeError(() => euler.fromQuat([0, 0, 0, 1], bad as EulerConvention), /Unknown Euler convention/);
    }
    expect(euler.parseConvention('zyz')).toBe('zyz');
    rangeError(() => mat3.fromEuler([0, NaN, 0], 'XYZ'), /Euler angles \(0, NaN, 0\) must be 3 finite numbers/);
  });
  it('lookAt with up zero or parallel to the view direction, or eye = target', () => {
    rangeError(
      () => camera.lookAt([0, 5, 0], [0, 0, 0], [0, 1, 0]),
      /up vector \(0, 1, 0\) is parallel to the view direction/,
    );
    rangeError(() => camera.lookAt([0, 5, 0], [0, 0, 0], [0, -3, 1e-14]), /parallel/);
    rangeError(() => camera.lookAt([1, 2, 3], [1, 2, 3], [0, 1, 0]), /eye and target must differ/);
    rangeError(() => camera.frame([1, 2, 3], [1, 2, 3], [0, 1, 0]), /eye and target must differ/);
    rangeError(
      () => camera.lookAt([1, 2, 3], [0, 0, 0], [0, 0, 0]),
      /up vector \(0, 0, 0\) is zero: it gives no direction up/,
    );
    rangeError(() => camera.lookAt([NaN, 2, 3], [0, 0, 0], [0, 1, 0]), /must be finite/);
  });
  it('functions never change their inputs', () => {
    const q: Quat = Object.freeze([0.1, 0.2, 0.3, 0.9]) as Quat;
    const v: Vec3 = Object.freeze([1, 2, 3]) as Vec3;
    expect(() => [
      quat.normalize(q),
      quat.rotate(quat.normalize(q), v),
      vec3.normalize(v),
      quat.slerp(quat.normalize(q), quat.identity(), 0.3),
    ]).not.toThrow();
  });
});
