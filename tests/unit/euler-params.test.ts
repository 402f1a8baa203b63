import { describe, expect, it } from 'vitest';
import { canonicalAnglesDeg, eulerAnglesParam, toRad, withAngle, wrapDeg } from '../../src/ui/euler-params';
import { ParamReader } from '../../src/ui/url';
import { quat, type EulerConvention, type Vec3 } from '../../src/math';

describe('an angle typed in a slider field or a URL: any finite angle, kept as typed', () => {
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

  it('720° in α stays 720°; 181° stays 181°; the others stay (issue 21, item 1: angles kept as typed)', () => {
    expect(withAngle(state, 0, 720).anglesDeg).toEqual([720, 20, 30]);
    expect(withAngle(state, 2, 181).anglesDeg).toEqual([10, 20, 181]);
  });

  it('a middle angle out of its range stays as typed; its canonical form is the same rotation, for showing beside', () => {
    const next = withAngle(state, 1, 100);
    expect(next.anglesDeg).toEqual([10, 100, 30]);
    const canonical = canonicalAnglesDeg(next.anglesDeg, 'XYZ');
    expect(canonical[1]).toBeCloseTo(80, 9);
    expect(sameRotation(canonical, [10, 100, 30], 'XYZ')).toBe(true);
    const proper = withAngle({ convention: 'ZXZ' as EulerConvention, anglesDeg: [10, 20, 30] as Vec3 }, 1, -30);
    expect(proper.anglesDeg).toEqual([10, -30, 30]);
    expect(canonicalAnglesDeg(proper.anglesDeg, 'ZXZ')[1]).toBeCloseTo(30, 9);
    expect(sameRotation(canonicalAnglesDeg(proper.anglesDeg, 'ZXZ'), [10, -30, 30], 'ZXZ')).toBe(true);
  });

  it('a URL’s angles are read as written (400°, β = 100°), within ±10⁴°', () => {
    const read = (text: string) => eulerAnglesParam(new ParamReader(new URLSearchParams(text)), 'euler', [1, 2, 3]);
    expect(read('euler=400,100,-200')).toEqual([400, 100, -200]);
    expect(read('euler=0,100,0')).toEqual([0, 100, 0]);
    expect(read('euler=20000,0,0')).toEqual([1, 2, 3]);
  });
});
