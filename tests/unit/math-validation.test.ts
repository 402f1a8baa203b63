import { describe, expect, it } from 'vitest';
import { axisAngle, euler, mat3, quat, vec3, type Vec3 } from '../../src/math';
import { mat4ToThree } from '../../src/interop/three';

// what untyped JavaScript (a lecturer's page using dist-lib) may pass: a clear RangeError, never NaN or undefined entries
describe('the math module refuses a wrong-length or non-array input with a RangeError that says what it got', () => {
  const bad: unknown[] = [[1, 2], [[1, 2, 3]], '1,2,3', [1, 2, '3'], null];
  it.each(bad.map((b) => [JSON.stringify(b), b]))('%s', (_, b) => {
    expect(() => mat3.fromEuler(b as Vec3, 'XYZ')).toThrow(RangeError);
    expect(() => quat.fromEuler(b as Vec3, 'XYZ')).toThrow(RangeError);
    expect(() => vec3.normalize(b as Vec3)).toThrow(RangeError);
    expect(() => axisAngle.fromRotationVector(b as Vec3)).toThrow(RangeError);
    expect(() => mat4ToThree(b as never)).toThrow(RangeError);
  });
  it('says the count', () => {
    expect(() => mat3.fromEuler([1, 2] as unknown as Vec3, 'XYZ')).toThrow(/must be 3 finite numbers/);
    expect(() => mat4ToThree([1, 2, 3] as never)).toThrow(/16 finite numbers/);
    expect(() => euler.fromMat3('x' as never, 'XYZ')).toThrow(RangeError);
  });
});
