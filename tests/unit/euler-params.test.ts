import { describe, expect, it } from 'vitest';
import { canonicalAnglesDeg, toRad, withAngle, wrapDeg } from '../../src/ui/euler-params';
import { quat, type EulerConvention, type Vec3 } from '../../src/math';

describe('an angle typed in a slider field: any finite angle, the state canonical', () => {
  const state = { convention: 'XYZ' as EulerConvention, anglesDeg: [10, 20, 30] as Vec3 };
  const sameRotation = (a: Vec3, b: Vec3, c: EulerConvention) =>
    Math.abs(Math.abs(quat.dot(quat.fromEuler(toRad(a), c), quat.fromEuler(toRad(b), c))) - 1) < 1e-12;

  it('wraps into [−180°, 180°], exactly, keeping what is already there', () => {
    expect(wrapDeg(720)).toBe(0);
    expect(Object.is(wrapDeg(-720), 0)).toBe(true); // not −0
    expect(wrapDeg(181)).toBe(-179);
    expect(wrapDeg(-181)).toBe(179);
    expect(wrapDeg(180)).toBe(180);
    expect(wrapDeg(-180)).toBe(-180);
    expect(wrapDeg(540)).toBe(180);
    expect(wrapDeg(370.25)).toBe(10.25);
    expect(Math.abs(wrapDeg(1e300))).toBeLessThanOrEqual(180);
  });

  it('720° in α is α = 0°; 181° is −179°; the others stay', () => {
    expect(withAngle(state, 0, 720).anglesDeg).toEqual([0, 20, 30]);
    expect(withAngle(state, 2, 181).anglesDeg).toEqual([10, 20, -179]);
  });

  it('a middle angle out of its range gives the same rotation’s canonical angles', () => {
    const next = withAngle(state, 1, 100);
    expect(next.anglesDeg[1]).toBeCloseTo(80, 9);
    expect(sameRotation(next.anglesDeg, [10, 100, 30], 'XYZ')).toBe(true);
    expect(next.anglesDeg).toEqual(canonicalAnglesDeg(next.anglesDeg, 'XYZ'));
    const proper = withAngle({ convention: 'ZXZ' as EulerConvention, anglesDeg: [10, 20, 30] as Vec3 }, 1, -30);
    expect(proper.anglesDeg[1]).toBeCloseTo(30, 9);
    expect(sameRotation(proper.anglesDeg, [10, -30, 30], 'ZXZ')).toBe(true);
  });

  it('450° in β at XYZ is β = 90° (the lock), with α and γ as they were', () => {
    expect(withAngle(state, 1, 450).anglesDeg).toEqual([10, 90, 30]);
  });
});
