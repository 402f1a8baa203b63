import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { euler, mat3, quat } from '../../src/math';
import { DEFAULT_STATE, TRY_DEG, atLock, derive, parse, serialize, withAngle, withConvention } from '../../src/pages/euler/state';
import { maxDiff, quatDiff } from './helpers';

describe('euler page: URL state', () => {
  it('defaults, round trip, garbage ignored with a reason', () => {
    expect(parse(new URLSearchParams(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
    const s = { ...DEFAULT_STATE, convention: 'zyz' as const, anglesDeg: [10, 120, -30] as const, toDeg: [1, 2, 3] as const, t: 0.25 };
    expect(parse(serialize(s)).state).toEqual(s);
    const bad = parse(new URLSearchParams('conv=ZZX&euler=1,2&to=<x>&t=1.5'));
    expect(bad.state).toEqual(DEFAULT_STATE);
    expect(bad.ignored.map((i) => i.name)).toEqual(['conv', 'euler', 'to', 't']);
    expect(parse(new URLSearchParams('t=NaN')).ignored.map((i) => i.name)).toEqual(['t']);
  });
});

describe('euler page: derive', () => {
  it('the rings compose to the rotation of the convention (outer ring = leftmost factor)', () => {
    fc.assert(fc.property(fc.constantFrom(...euler.CONVENTIONS), (c) => {
      const d = derive({ ...DEFAULT_STATE, convention: c, anglesDeg: [25, 40, -70] });
      const axes = [mat3.rotationX, mat3.rotationY, mat3.rotationZ];
      const product = d.ringFactors.reduce((m, f, k) => mat3.multiply(m, axes[f.axis]!(d.ringAnglesRad[k]!)), mat3.identity());
      expect(maxDiff(product, d.R)).toBeLessThanOrEqual(1e-14);
      expect(d.ringFactors[0]!.index).toBe(euler.conventionInfo(c).intrinsic ? 0 : 2);
    }));
  });
  it('at gimbal lock: rank 2, the lost axis cannot be reached; off lock rank 3 and nothing is missed', () => {
    for (const c of euler.CONVENTIONS) {
      const locked = derive(atLock({ ...DEFAULT_STATE, convention: c, anglesDeg: [20, euler.conventionInfo(c).properEuler ? 5 : 80, 30] }));
      expect(locked.locked).not.toBeNull();
      expect(locked.rank).toBe(2);
      expect(locked.sigma[2]).toBeLessThan(1e-12);
      expect(locked.attempt.missedDeg).toBeCloseTo(TRY_DEG, 9);
      const free = derive({ ...DEFAULT_STATE, convention: c, anglesDeg: [20, euler.conventionInfo(c).properEuler ? 60 : 30, 30] });
      expect(free.rank).toBe(3);
      expect(free.attempt.missedDeg).toBeLessThan(1e-9);
    }
    // near the lock, the angle changes needed grow like 1 / distance
    const near = derive(withAngle(DEFAULT_STATE, 1, 89.9));
    expect(Math.max(...near.attempt.deltaDeg.map(Math.abs))).toBeGreaterThan(100 * TRY_DEG);
  });
  it("the lecture's example depends on α + γ only", () => {
    const a = derive({ ...DEFAULT_STATE, anglesDeg: [10, 0, 50] }).lecture;
    const b = derive({ ...DEFAULT_STATE, anglesDeg: [45, 0, 15] }).lecture;
    expect(maxDiff(a.rows, b.rows)).toBeLessThanOrEqual(1e-15);
    expect(a.sumDeg).toBe(60);
    const r = (60 * Math.PI) / 180;
    expect(maxDiff(a.rows, [[0, 0, 1], [Math.sin(r), Math.cos(r), 0], [-Math.cos(r), Math.sin(r), 0]])).toBeLessThanOrEqual(1e-15);
  });
  it('paths: both start and end at the two orientations; slerp is the shortest', () => {
    const d = derive(DEFAULT_STATE);
    expect(maxDiff(d.paths.euler[0], d.paths.slerp[0])).toBeLessThanOrEqual(1e-12);
    expect(maxDiff(d.paths.euler.at(-1), d.paths.slerp.at(-1))).toBeLessThanOrEqual(1e-12);
    expect(d.paths.slerpTurnDeg).toBeLessThanOrEqual(d.paths.eulerTurnDeg + 1e-9);
    expect(d.paths.slerpTipLength).toBeLessThanOrEqual(d.paths.eulerTipLength + 1e-9);
  });
  it('the dots at t: both at the start for t = 0 and at the end for t = 1; slerp turns in proportion to t', () => {
    const start = derive({ ...DEFAULT_STATE, t: 0 });
    expect(maxDiff(start.paths.at.euler, start.paths.euler[0])).toBeLessThanOrEqual(1e-14);
    expect(maxDiff(start.paths.at.slerp, start.paths.euler[0])).toBeLessThanOrEqual(1e-14);
    expect(start.paths.at.apartDeg).toBeLessThan(1e-6);
    const end = derive({ ...DEFAULT_STATE, t: 1 });
    expect(maxDiff(end.paths.at.euler, end.paths.slerp.at(-1))).toBeLessThanOrEqual(1e-12);
    expect(end.paths.at.eulerTurnDeg).toBeCloseTo(end.paths.eulerTurnDeg, 9);
    expect(end.paths.at.slerpTurnDeg).toBeCloseTo(end.paths.slerpTurnDeg, 9);
    fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (t) => {
      const d = derive({ ...DEFAULT_STATE, t });
      expect(d.paths.at.slerpTurnDeg).toBeCloseTo(t * d.paths.slerpTurnDeg, 9);
      // the slerp dot is on the traced path: within a chord's sagitta of the nearest sample
      const nearest = Math.min(...d.paths.slerp.map((p) => Math.hypot(p[0] - d.paths.at.slerp[0], p[1] - d.paths.at.slerp[1], p[2] - d.paths.at.slerp[2])));
      expect(nearest).toBeLessThan(d.paths.slerpTipLength / 96);
    }), { numRuns: 200 });
    // the two ways part in the middle: here by more than 20°
    expect(derive({ ...DEFAULT_STATE, t: 0.5 }).paths.at.apartDeg).toBeGreaterThan(20);
  });
  it('changing the convention keeps both orientations', () => {
    const next = withConvention(DEFAULT_STATE, 'zxz');
    expect(quatDiff(derive(next).q, derive(DEFAULT_STATE).q)).toBeLessThanOrEqual(1e-12);
    const to = (s: typeof next) => quat.fromEuler(s.toDeg.map((x) => (x * Math.PI) / 180) as unknown as [number, number, number], s.convention);
    expect(quatDiff(to(next), to(DEFAULT_STATE))).toBeLessThanOrEqual(1e-12);
  });
});
