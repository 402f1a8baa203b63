/**
 * Issue 21, item 13: at gimbal lock the split of the turn between the outer angles is rounding noise;
 * euler.fromMat3 and euler.fromQuat give the whole turn to the first angle and 0 to the last (scipy's
 * rule) whenever the middle angle is at the lock to rounding, not only when it is exactly there.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { euler, mat3, quat, type EulerConvention, type Vec3 } from '../../src/math';
import { angleDiff, maxDiff } from './helpers';

const DEG = Math.PI / 180;
const rad = (a: readonly number[]): Vec3 => [a[0]! * DEG, a[1]! * DEG, a[2]! * DEG];
const deg = (a: readonly number[]): number[] => a.map((x) => x / DEG);
/** The locked values of the middle angle, by the convention's family (letters 1 and 3 the same or not). */
const locksOf = (c: EulerConvention): number[] =>
  c[0]!.toLowerCase() === c[2]!.toLowerCase() ? [0, Math.PI] : [Math.PI / 2, -Math.PI / 2];
const outerAngle = fc.double({ min: -1.2 * Math.PI, max: 1.2 * Math.PI, noNaN: true });

describe('euler at gimbal lock: the whole turn in the first angle, 0 in the last', () => {
  it('XYZ (30°, 90°, 20°) gives (50°, 90°, 0°) as scipy does (was (25, 90, 25))', () => {
    const angles = euler.fromMat3(mat3.fromEuler(rad([30, 90, 20]), 'XYZ'), 'XYZ');
    expect(maxDiff(deg(angles), [50, 90, 0])).toBeLessThan(1e-12);
    expect(angles[2]).toBe(0);
  });
  it('XYZ (10°, 90°, −40°) gives (−30°, 90°, 0°) (was (−7.87, 90, −22.13))', () => {
    const angles = euler.fromMat3(mat3.fromEuler(rad([10, 90, -40]), 'XYZ'), 'XYZ');
    expect(maxDiff(deg(angles), [-30, 90, 0])).toBeLessThan(1e-12);
    expect(angles[2]).toBe(0);
  });
  it('three.js agrees on the rotation of (50°, 90°, 0°)', () => {
    const m = new THREE.Matrix4().makeRotationFromEuler(new THREE.Euler(30 * DEG, 90 * DEG, 20 * DEG, 'XYZ'));
    const e = new THREE.Euler().setFromRotationMatrix(m, 'XYZ'); // three.js sets z = 0 at the lock too
    expect(angleDiff([e.x, e.y, e.z], euler.fromMat3(mat3.fromEuler(rad([30, 90, 20]), 'XYZ'), 'XYZ'))).toBeLessThan(
      1e-7,
    );
  });
  for (const convention of euler.CONVENTIONS) {
    for (const lock of locksOf(convention)) {
      it(`${convention} at the lock ${lock / DEG}°, random outer angles: last 0, middle at the lock, rebuilt to 2·10⁻¹⁵`, () => {
        fc.assert(
          fc.property(outerAngle, outerAngle, (alpha, gamma) => {
            const input: Vec3 = [alpha, lock, gamma];
            for (const [angles, rebuilt] of [
              [euler.fromMat3(mat3.fromEuler(input, convention), convention), mat3.fromEuler(input, convention)],
              [
                euler.fromQuat(quat.fromEuler(input, convention), convention),
                mat3.fromQuat(quat.fromEuler(input, convention)),
              ],
            ] as const) {
              expect(angles[2]).toBe(0);
              expect(Math.abs(Math.cos(angles[1]) ** 2 - Math.cos(lock) ** 2)).toBeLessThan(1e-15);
              expect(angles[0]).toBeGreaterThan(-Math.PI);
              expect(angles[0]).toBeLessThanOrEqual(Math.PI);
              expect(maxDiff(mat3.fromEuler(angles, convention), rebuilt)).toBeLessThan(2e-15);
              // Only α ± γ survives at the lock: the first angle is one of them.
              expect(
                Math.min(angleDiff([angles[0]], [alpha + gamma]), angleDiff([angles[0]], [alpha - gamma])),
              ).toBeLessThan(1e-13);
            }
          }),
          { numRuns: 200 },
        );
      });
    }
  }
});

describe('euler off the lock: results unchanged', () => {
  // Outputs of fromMat3 before the rule was widened, bit for bit: 10⁻⁹ rad and more from the lock.
  const before: [number[], EulerConvention, number[]][] = [
    [[30, 90 - 1e-9 / DEG, 20], 'XYZ', [0.5235987154314945, 1.570796325794897, 0.3490659105656701]],
    [[10, -90 + 1e-6 / DEG, -40], 'zyx', [0.17453292519456154, -1.5707953267948966, -0.6981317008026032]],
    [[40, 1e-12 / DEG, -10], 'ZXZ', [0.6981317007977318, 9.999999999999998e-13, -0.1745329251994331]],
    [[40, 180 - 1e-9 / DEG, -10], 'yxy', [0.6981317007977317, 3.141592652589793, -0.17453292519943286]],
    [[170, 0.001 / DEG, -150], 'zxz', [2.9670597283903604, 0.001, -2.617993877991495]],
  ];
  it.each(before)('%j %s: the same angles as before, bit for bit', (input, convention, expected) => {
    expect(euler.fromMat3(mat3.fromEuler(rad(input), convention), convention)).toEqual(expected);
  });
  // Far from the lock (issue 24) the angles are read off the matrix, no more through the quaternion: [12, 45, 77] XZY
  // gave [0.2094395102393195, 0.7853981633974483, 1.343903524035634], now 1 ulp from it, as near the input.
  it('[12, 45, 77] XZY, 45° from the lock: the input angles back within 2 ulps', () => {
    const input = rad([12, 45, 77]);
    const back = euler.fromMat3(mat3.fromEuler(input, 'XZY'), 'XZY');
    for (let k = 0; k < 3; k++) expect(Math.abs(back[k]! - input[k]!)).toBeLessThanOrEqual(2 * 2 ** -52 * input[k]!);
  });
  it('every convention, 10⁻³ rad or more from the lock: the input angles back (the decomposition is unique there)', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...euler.CONVENTIONS),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: -Math.PI * 0.999, max: Math.PI * 0.999, noNaN: true }),
        fc.double({ min: -Math.PI * 0.999, max: Math.PI * 0.999, noNaN: true }),
        (convention, u, alpha, gamma) => {
          const [lo, hi] = euler.middleAngleRange(convention);
          const input: Vec3 = [alpha, lo + 1e-3 + u * (hi - lo - 2e-3), gamma];
          expect(angleDiff(euler.fromMat3(mat3.fromEuler(input, convention), convention), input)).toBeLessThan(1e-11);
        },
      ),
      { numRuns: 2000 },
    );
  });
});
