/** The rotation vector θn (scipy's rotvec): radians, norm in [0, π], exact near 0 and π. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { axisAngle, quat, vec3, type Vec3 } from '../../src/math';
import { maxDiff, property, quatDiff, unitQuat, unitVec3 } from './helpers';

const relative = (a: Vec3, b: Vec3) => vec3.length(vec3.sub(a, b)) / Math.max(vec3.length(b), Number.MIN_VALUE);

describe('axisAngle.toRotationVector and fromRotationVector', () => {
  it('round trip: q → θn → q is the same rotation, and ‖θn‖ ∈ [0, π]', () => {
    property(unitQuat, (q) => {
      const v = axisAngle.toRotationVector(q);
      expect(vec3.length(v)).toBeLessThanOrEqual(Math.PI * (1 + 2 ** -51)); // π, up to the rounding of v's components
      const { axis, angle } = axisAngle.fromRotationVector(v);
      expect(quatDiff(quat.fromAxisAngle(axis, angle), q)).toBeLessThanOrEqual(1e-15 * 4);
    });
  });

  it('round trip: θn → (n, θ) → θn for every ‖θn‖ < π', () => {
    property(unitVec3, fc.double({ min: 0, max: Math.PI - 1e-6, noNaN: true }), (n, theta) => {
      const v = vec3.scale(n, theta);
      const back = axisAngle.toRotationVector(axisAngle.fromRotationVector(v));
      expect(maxDiff(back, v)).toBeLessThanOrEqual(1e-15 * 4);
    });
  });

  it('takes a quaternion or an axis-angle (any axis length, any angle: wrapped to [0, π])', () => {
    const n: Vec3 = [0, 0.6, 0.8];
    expect(maxDiff(axisAngle.toRotationVector({ axis: [0, 3, 4], angle: 1 }), vec3.scale(n, 1))).toBeLessThanOrEqual(
      2.3e-16,
    );
    // 270° about n is 90° about −n
    expect(
      maxDiff(axisAngle.toRotationVector({ axis: n, angle: (3 * Math.PI) / 2 }), vec3.scale(n, -Math.PI / 2)),
    ).toBeLessThanOrEqual(1e-15);
    expect(
      maxDiff(axisAngle.toRotationVector(quat.negate(quat.fromAxisAngle(n, 1))), vec3.scale(n, 1)),
    ).toBeLessThanOrEqual(1e-15);
    expect(axisAngle.toRotationVector([0, 0, 0, 1])).toEqual([0, 0, 0]);
    expect(axisAngle.fromRotationVector([0, 0, 0])).toEqual({ axis: [1, 0, 0], angle: 0 });
  });

  it('exact at θ = 1e-12, θ = π − 1e-9 and θ = π, both ways', () => {
    const n: Vec3 = vec3.normalize([1, -2, 2]);
    for (const theta of [1e-300, 1e-12, 1e-8, Math.PI - 1e-9, Math.PI]) {
      const v = axisAngle.toRotationVector(quat.fromAxisAngle(n, theta));
      expect(relative(v, vec3.scale(n, theta)), `θ = ${theta}`).toBeLessThanOrEqual(4e-16);
      const back = axisAngle.fromRotationVector(vec3.scale(n, theta));
      expect(Math.abs(back.angle - theta) / theta).toBeLessThanOrEqual(2.3e-16);
      expect(maxDiff(back.axis, n)).toBeLessThanOrEqual(2.3e-16);
      const q = quat.fromAxisAngle(back.axis, back.angle);
      expect(Math.abs(q[0] / n[0] - Math.sin(theta / 2)) / Math.sin(theta / 2)).toBeLessThanOrEqual(4.5e-16);
    }
  });

  it('at exactly π, n and −n are one rotation: the vector is that of fromQuat (first non-zero component > 0)', () => {
    const v = axisAngle.toRotationVector([0, -0.6, -0.8, 0]);
    expect(maxDiff(v, [0, 0.6 * Math.PI, 0.8 * Math.PI])).toBeLessThanOrEqual(1e-15);
  });

  it('a vector longer than π is a turn the other way round (scipy accepts it too)', () => {
    const { axis, angle } = axisAngle.fromRotationVector([0, 0, 2 * Math.PI - 0.5]);
    expect(quatDiff(quat.fromAxisAngle(axis, angle), quat.fromAxisAngle([0, 0, -1], 0.5))).toBeLessThanOrEqual(1e-15);
  });

  it('rejects non-finite vectors with a RangeError', () => {
    expect(() => axisAngle.fromRotationVector([NaN, 0, 0])).toThrow(RangeError);
    expect(() => axisAngle.fromRotationVector([Infinity, 0, 0])).toThrow(RangeError);
  });
});
