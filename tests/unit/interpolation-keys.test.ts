/**
 * The interpolation page with many keys (`keys=`): the URL contract (as typed, 2 to 8 keys, t over [0, n − 1], no
 * extrapolation), and the numbers at t against an independent computation (three.js' setFromEuler and slerp, and the
 * test's own SQUAD control points from axis-angle).
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { formatNumber } from '../../src/i18n';
import * as THREE from 'three';
import {
  CLAIMS,
  DEFAULT_STATE,
  KEYS_EXAMPLE_DEG,
  KEY_JUMP_DEG,
  SQUAD_SMOOTH_DEG,
  applyNamed,
  isKeyJump,
  derive,
  parse,
  serialize,
  withConvention,
  withKeys,
  withKeysExample,
  withPreset,
  type State,
} from '../../src/pages/interpolation/state';
import type { Quat } from '../../src/math';
import { quatDiff } from './helpers';
import { messageParams } from '../../src/ui/page';

const DEG = Math.PI / 180;
const three = (deg: readonly number[]) =>
  new THREE.Quaternion().setFromEuler(new THREE.Euler(deg[0]! * DEG, deg[1]! * DEG, deg[2]! * DEG, 'XYZ'));
const arr = (q: THREE.Quaternion): Quat => [q.x, q.y, q.z, q.w];
/** The rotation angle between two three.js quaternions, degrees. */
const apartDeg = (a: THREE.Quaternion, b: THREE.Quaternion) => a.angleTo(b) / DEG;

describe('interpolation page, many keys: the URL', () => {
  it('keys and t round-trip as typed; without keys the page is the two-key one', () => {
    const url = 'keys=0,0,0;0,0,90.50;60,0,90;400,120,-90&t=2.25';
    const { state, ignored } = parse(new URLSearchParams(url));
    expect(ignored).toEqual([]);
    expect(state.keysDeg).toEqual([
      [0, 0, 0],
      [0, 0, 90.5],
      [60, 0, 90],
      [400, 120, -90],
    ]);
    expect(state.t).toBe(2.25);
    expect(serialize(state).get('keys')).toBe('0,0,0;0,0,90.5;60,0,90;400,120,-90');
    expect(parse(serialize(state)).state).toEqual(state);
    expect(parse(new URLSearchParams('')).state.keysDeg).toBeUndefined();
    expect(serialize(DEFAULT_STATE).has('keys')).toBe(false);
  });
  it('takes a flat list of 3n numbers without “;” as n keys: a set-state array, flat or nested (issue 25 review)', () => {
    const keysOf = (text: string) => parse(new URLSearchParams({ keys: text })).state.keysDeg;
    expect(keysOf('0,0,0,0,0,90')).toEqual([
      [0, 0, 0],
      [0, 0, 90],
    ]);
    expect(keysOf('0,0,0,0,0,90,60,0,90')).toEqual(keysOf('0,0,0;0,0,90;60,0,90'));
    for (const bad of ['0,0,0,0,0', '0,0,0', Array.from({ length: 27 }, () => '0').join(','), '0,0,0,0,0,x']) {
      expect(keysOf(bad)).toBeUndefined();
    }
    for (const keys of [
      [0, 0, 0, 0, 0, 90],
      [
        [0, 0, 0],
        [0, 0, 90],
      ],
    ]) {
      const { params, ignored } = messageParams({ keys });
      expect(ignored).toEqual([]);
      expect(parse(new URLSearchParams(params)).state.keysDeg).toEqual([
        [0, 0, 0],
        [0, 0, 90],
      ]);
    }
  });
  it('refuses 1 key, 9 keys, a bad triple and a t beyond the last key, naming the parameter', () => {
    const nine = Array.from({ length: 9 }, (_, i) => `${i},0,0`).join(';');
    for (const keys of ['10,20,30', nine, '0,0,0;1,2', '0,0,0;1,2,x', '0,0,0;;1,2,3', '0,0,0;1,2,20000']) {
      const { state, ignored } = parse(new URLSearchParams({ keys }));
      expect(state.keysDeg).toBeUndefined();
      expect(ignored.map((i) => i.name)).toEqual(['keys']);
    }
    const eight = Array.from({ length: 8 }, (_, i) => `${i},0,0`).join(';');
    expect(parse(new URLSearchParams({ keys: eight, t: '7' })).state.keysDeg).toHaveLength(8);
    const beyond = parse(new URLSearchParams({ keys: '0,0,0;0,0,90;0,90,90', t: '2.01' }));
    expect(beyond.ignored.map((i) => i.name)).toEqual(['t']);
    expect(beyond.state.t).toBe(DEFAULT_STATE.t);
    expect(parse(new URLSearchParams({ keys: '0,0,0;0,0,90', t: '-0.1' })).ignored.map((i) => i.name)).toEqual(['t']);
    // two keys: t stays within [0, 1], as on the two-key page
    expect(parse(new URLSearchParams({ t: '1.5' })).ignored.map((i) => i.name)).toEqual(['t']);
  });
  it('a preset goes back to two keys; a new convention keeps the keys’ orientations; fewer keys bring t in', () => {
    const s = withKeysExample(DEFAULT_STATE);
    expect(withPreset(s, 'lecture').keysDeg).toBeUndefined();
    const zyx = withConvention(s, 'ZYX');
    zyx.keysDeg!.forEach((k, i) =>
      expect(quatDiff(derive(zyx).keys!.quats[i]!, derive(s).keys!.quats[i]!)).toBeLessThanOrEqual(1e-12),
    );
    expect(
      withKeys({ ...s, t: 3 }, [
        [0, 0, 0],
        [0, 0, 10],
      ]).t,
    ).toBe(1);
    const named = applyNamed(s, { ...DEFAULT_STATE, convention: 'ZYX' }, new Set(['conv']));
    expect(named.keysDeg).toEqual(zyx.keysDeg);
  });
  it('a key converts exactly as from and to do, digit for digit, on every convention switch and from the URL', () => {
    let state = parse(new URLSearchParams('from=60,0,90&to=00.50,9e1,0&keys=60,0,90;00.50,9e1,0')).state;
    const same = (s: State) => expect(s.keysDeg).toEqual([s.fromDeg, s.toDeg]);
    same(state);
    for (const convention of ['ZYX', 'zxz', 'XYZ', 'yxy', 'XYZ'] as const) {
      state = withConvention(state, convention);
      same(state);
      expect(serialize(state).get('keys')).toBe(`${serialize(state).get('from')};${serialize(state).get('to')}`);
    }
  });
});

describe('interpolation page, many keys: the numbers', () => {
  const example: State = withKeysExample(DEFAULT_STATE);
  it('the four-key example: SLERP’s speed 90, 60, 120 °/t, jumping at keys 1 and 2; SQUAD smooth', () => {
    const k = derive(example).keys!;
    expect(KEYS_EXAMPLE_DEG).toHaveLength(4);
    expect(k.segmentSpeedDeg.map((x) => Math.round(x * 1e9) / 1e9)).toEqual([90, 60, 120]);
    expect(k.jumps.map((j) => [j.key, Math.round(j.beforeDeg), Math.round(j.afterDeg)])).toEqual([
      [1, 90, 60],
      [2, 60, 120],
    ]);
    expect(k.squadKeyChangeDeg).toBeLessThanOrEqual(SQUAD_SMOOTH_DEG);
    expect(k.squadSmooth).toBe(true);
    // the plot's SLERP series is a step function; its samples at the keys are the next segment's speed
    expect(k.curves.ts).toHaveLength(3 * 50 + 1);
    expect(k.curves.speedDeg.keySlerp[49]).toBeCloseTo(90, 9);
    expect(k.curves.speedDeg.keySlerp[50]).toBeCloseTo(60, 9);
  });
  it('at t = 1.5: piecewise SLERP is three.js’ slerp of keys 1 and 2; SQUAD the test’s own Shoemake formula', () => {
    const k = derive(example).keys!;
    const keys = KEYS_EXAMPLE_DEG.map(three);
    for (let i = 1; i < keys.length; i++)
      if (keys[i]!.dot(keys[i - 1]!) < 0) keys[i]!.set(-keys[i]!.x, -keys[i]!.y, -keys[i]!.z, -keys[i]!.w);
    const slerp = keys[1]!.clone().slerp(keys[2]!, 0.5);
    expect(quatDiff(k.at.q.keySlerp, arr(slerp))).toBeLessThanOrEqual(1e-12);
    // SQUAD: s_i = q_i exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1}))/4), the logs through three's axis-angle
    const logOf = (q: THREE.Quaternion) => {
      const w = Math.min(1, Math.abs(q.w)),
        sign = q.w < 0 ? -1 : 1;
      const half = Math.acos(w),
        s = Math.sin(half);
      return s === 0 ? new THREE.Vector3() : new THREE.Vector3(q.x, q.y, q.z).multiplyScalar((sign * half) / s);
    };
    const control = (i: number) => {
      const inv = keys[i]!.clone().invert();
      const u = logOf(inv.clone().multiply(keys[i + 1]!))
        .add(logOf(inv.clone().multiply(keys[i - 1]!)))
        .multiplyScalar(-0.25);
      const len = u.length();
      const e =
        len === 0 ? new THREE.Quaternion() : new THREE.Quaternion().setFromAxisAngle(u.clone().normalize(), 2 * len);
      return keys[i]!.clone().multiply(e);
    };
    const s1 = control(1),
      s2 = control(2);
    const squad = keys[1]!
      .clone()
      .slerp(keys[2]!, 0.5)
      .slerp(s1.clone().slerp(s2, 0.5), 2 * 0.5 * 0.5);
    expect(quatDiff(k.at.q.squad, arr(squad))).toBeLessThanOrEqual(1e-12);
    expect(k.at.apartDeg).toBeCloseTo(apartDeg(slerp, squad), 9);
    expect(k.at.speedDeg.keySlerp).toBeCloseTo(60, 9);
  });
  it('the two-key part stays on [0, 1] when t runs beyond it', () => {
    const d = derive({ ...example, t: 2.5 });
    expect(d.at.q.slerp).toEqual(derive({ ...example, t: 1, keysDeg: undefined }).at.q.slerp);
    expect(derive(DEFAULT_STATE).keys).toBeNull();
  });
  it('keys.jumps at its boundary: a jump only when the speeds shown (one decimal) differ (KEY_JUMP_DEG)', () => {
    const about = (a: number, b: number) =>
      derive(
        withKeys(example, [
          [0, 0, 0],
          [0, 0, a],
          [0, 0, a + b],
        ]),
      ).keys!;
    expect(about(30, 30).jumps).toEqual([]);
    // the review's cases: 90.0 before and 90.0 after, printed, are no jump
    expect(about(90, 90.00001).jumps).toEqual([]);
    expect(about(90, 90.04).jumps).toEqual([]);
    expect(about(90, 90.09).jumps).toEqual([]);
    const j = about(90, 90.2).jumps;
    expect(j.map((x) => x.key)).toEqual([1]);
    expect(formatNumber(j[0]!.beforeDeg, 'en', 1)).not.toBe(formatNumber(j[0]!.afterDeg, 'en', 1));
    // the threshold itself, both sides: one unit of the digit shown
    expect(KEY_JUMP_DEG).toBe(0.1);
    expect(isKeyJump(0, 0.1)).toBe(true);
    expect(isKeyJump(0, -0.1)).toBe(true);
    expect(isKeyJump(0, 0.0999999)).toBe(false);
    // at the rounding boundary: values within 0.1 may print alike (no jump); a jump never prints one value twice
    expect(isKeyJump(89.96, 90.04)).toBe(false);
    expect(formatNumber(89.96, 'en', 1)).toBe(formatNumber(90.04, 'en', 1)); // both 90.0: no jump to say
    expect(isKeyJump(89.9, 90.05)).toBe(true);
    expect(formatNumber(89.9, 'en', 1)).not.toBe(formatNumber(90.05, 'en', 1));
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 720, noNaN: true }),
        fc.double({ min: 0, max: 720, noNaN: true }),
        (a, b) => {
          fc.pre(isKeyJump(a, b));
          expect(formatNumber(a, 'en', 1)).not.toBe(formatNumber(b, 'en', 1));
        },
      ),
      { numRuns: 5000 },
    );
    // SQUAD through equal turns about one axis is that uniform turn: speed 30 °/t everywhere (to the difference's error)
    expect(Math.max(...about(30, 30).curves.speedDeg.squad.map((x) => Math.abs(x - 30)))).toBeLessThanOrEqual(1e-4);
  });
  it('equal keys: no jump, SQUAD constant; the claims name their predicates', () => {
    const k = derive(
      withKeys(example, [
        [10, 20, 30],
        [10, 20, 30],
        [10, 20, 30],
      ]),
    ).keys!;
    expect(k.jumps).toEqual([]);
    expect(k.curves.speedDeg.squad.every((x) => x === 0)).toBe(true); // exactly: no rounding turns it
    const predicates = CLAIMS.map((c) => c.predicate);
    expect(predicates).toContain('keys.jumps');
    expect(predicates).toContain('keys.squadSmooth');
  });
});
