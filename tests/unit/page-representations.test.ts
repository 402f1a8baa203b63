import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { euler, mat3, quat } from '../../src/math';
import { DEFAULT_STATE, checkMatrix, derive, parse, quatInput, serialize, withAngle, withConvention, withRotation } from '../../src/pages/representations/state';
import { maxDiff, quatDiff, unitQuat } from './helpers';

const params = (s: string) => new URLSearchParams(s);

describe('representations: URL state', () => {
  it('defaults with no parameters, nothing ignored', () => {
    expect(parse(params(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
  });
  it('round-trips through serialize → parse', () => {
    fc.assert(fc.property(unitQuat, fc.constantFrom(...euler.CONVENTIONS), fc.boolean(), (q, convention, passive) => {
      const state = withRotation({ ...DEFAULT_STATE, convention, passive }, q);
      const back = parse(serialize(state));
      expect(back.ignored).toEqual([]);
      expect(back.state.convention).toBe(convention);
      expect(back.state.passive).toBe(passive);
      expect(maxDiff(back.state.anglesDeg, state.anglesDeg)).toBeLessThanOrEqual(1e-6);
    }), { numRuns: 300 });
  });
  it('ignores garbage with a reason, keeps the rest', () => {
    const { state, ignored } = parse(params('conv=xYz&euler=<script>alert(1)</script>&passive=yes&layout=1e999'));
    expect(state).toEqual(DEFAULT_STATE);
    expect(ignored.map((i) => i.name).sort()).toEqual(['conv', 'euler', 'layout', 'passive']);
    expect(parse(params('euler=1e999,0,0')).ignored[0]!.name).toBe('euler');
    expect(parse(params('euler=NaN,0,0')).state.anglesDeg).toEqual(DEFAULT_STATE.anglesDeg);
  });
  it('canonicalizes angles outside the sliders (same rotation)', () => {
    const { state } = parse(params('conv=XYZ&euler=400,100,-200'));
    expect(Math.abs(state.anglesDeg[1])).toBeLessThanOrEqual(90);
    const same = mat3.fromEuler([400, 100, -200].map((x) => (x * Math.PI) / 180) as unknown as [number, number, number], 'XYZ');
    expect(maxDiff(derive(state).R, same)).toBeLessThanOrEqual(1e-12);
  });
});

describe('representations: transitions and derive', () => {
  it('changing the convention keeps the rotation', () => {
    fc.assert(fc.property(unitQuat, fc.constantFrom(...euler.CONVENTIONS), (q, c) => {
      const before = withRotation(DEFAULT_STATE, q);
      expect(quatDiff(derive(withConvention(before, c)).q, derive(before).q)).toBeLessThanOrEqual(1e-12);
    }), { numRuns: 300 });
  });
  it('a slider changes one angle; passive shows Rᵀ', () => {
    const s = withAngle(DEFAULT_STATE, 1, 90);
    expect(s.anglesDeg).toEqual([30, 90, 45]);
    const d = derive({ ...s, passive: true });
    expect(maxDiff(d.shown, mat3.transpose(d.R))).toBe(0);
    expect(d.lockedCombination).toBe('α + γ');
    expect(derive(withAngle(DEFAULT_STATE, 1, -90)).lockedCombination).toBe('α − γ');
    expect(derive(DEFAULT_STATE).lockedCombination).toBeNull();
  });
  it('the lecture’s example: at β = 90° only α + γ matters', () => {
    const a = derive({ ...DEFAULT_STATE, anglesDeg: [10, 90, 50] }).R;
    const b = derive({ ...DEFAULT_STATE, anglesDeg: [35, 90, 25] }).R;
    expect(maxDiff(a, b)).toBeLessThanOrEqual(1e-15);
  });
  it('checks typed matrices and quaternions', () => {
    const scaled = mat3.fromRows([[2, 0, 0], [0, 1, 0], [0, 0, 1]]);
    const check = checkMatrix(scaled);
    expect(check.isRotation).toBe(false);
    expect(check.determinant).toBe(2);
    expect(mat3.isRotation(check.nearest)).toBe(true);
    expect(checkMatrix(mat3.fromRows([[0.7071, -0.7071, 0], [0.7071, 0.7071, 0], [0, 0, 1]])).isRotation).toBe(true);
    expect(quatInput([0, 0, 0, 2])).toEqual({ q: [0, 0, 0, 1], norm: 2 });
    expect(quatInput([0, 0, 0, 0])).toBeNull();
    expect(quatDiff(derive(withRotation(DEFAULT_STATE, quat.fromAxisAngle([0, 0, 1], 1))).q, quat.fromAxisAngle([0, 0, 1], 1))).toBeLessThanOrEqual(1e-12);
  });
});
