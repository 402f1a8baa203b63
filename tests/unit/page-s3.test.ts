/**
 * The S³ view (issue 25) on its two pages: the quaternions page's `view=s3` and `t` (URL round trip, q₁'s place, the
 * family q(θ) over 720°) and the interpolation page's S³ inset (the nearer of q2 and −q2, the arcs, the chord),
 * against closed forms written here and three.js's quaternions.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import {
  DEFAULT_STATE,
  FAMILY_TOLERANCE,
  HALF_TURN_TOLERANCE,
  derive,
  parse,
  serialize,
  type State,
} from '../../src/pages/quaternions/state';
import { insetOf } from '../../src/pages/interpolation/cards/s3';
import { s3Sentences } from '../../src/pages/quaternions/cards/s3';
import { messages } from '../../src/pages/quaternions/messages';
import { translator } from '../../src/i18n';
import { quat, type Quat, type Vec3 } from '../../src/math';
import { unitQuat } from './helpers';

const at = (query: string): State => parse(new URLSearchParams(query)).state;

describe('quaternions: view=s3 and t in the URL', () => {
  it('reads view=s3 and t, writes them back only when not the default, and refuses others with a notice', () => {
    const s = at('q1=0,0,0.866,0.5&view=s3&t=0.75');
    expect(s.view).toBe('s3');
    expect(s.t).toBe(0.75);
    expect(serialize(s).get('view')).toBe('s3');
    expect(at(serialize(s).toString())).toEqual(s);
    expect(serialize(DEFAULT_STATE).has('view')).toBe(false);
    expect(serialize(DEFAULT_STATE).has('t')).toBe(false);
    const bad = parse(new URLSearchParams('view=hopf&t=2'));
    expect(bad.state.view).toBe('products');
    expect(bad.ignored.map((i) => i.name).sort()).toEqual(['t', 'view']);
  });
  it('round-trips any t in [0, 1] and either view', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.constantFrom('products', 's3'), (t, view) => {
        const s = { ...DEFAULT_STATE, t: t + 0, view } as State;
        expect(at(serialize(s).toString())).toEqual(s);
      }),
    );
  });
});

describe('quaternions: q1 and −q1 seen from −1', () => {
  it('the issue’s example: q1 = (0, 0, 0.866, 0.5) at (0, 0, 0.577), −q1 at (0, 0, −1.732)', () => {
    const { s3 } = derive(at('q1=0,0,0.866,0.5&view=s3'));
    expect(s3.p![2]).toBeCloseTo(0.57735, 4);
    expect(s3.pMinus![2]).toBeCloseTo(-1.73205, 4);
    expect(s3.thetaDeg).toBeCloseTo(120, 2);
    expect(s3.tanQuarter).toBeCloseTo(Math.tan(Math.PI / 6), 4);
    expect(s3.place).toBe('inside');
  });
  it('p(q1) = tan(θ₁/4) n₁ for any q1, θ₁ and n₁ as the sliders show them (three.js rebuilds q1 from them)', () => {
    fc.assert(
      fc.property(
        unitQuat.filter((q) => q[3] > -0.99),
        (q) => {
          const state = parse(new URLSearchParams(`q1=${q.join(',')}`)).state;
          const { s3, u1 } = derive(state);
          const n = state.axis1;
          const t = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...n), (s3.thetaDeg * Math.PI) / 180);
          expect(Math.max(...[t.x, t.y, t.z, t.w].map((x, i) => Math.abs(x - u1[i]!)))).toBeLessThan(1e-12);
          const k = Math.tan((s3.thetaDeg * Math.PI) / 720);
          expect(Math.max(...s3.p!.map((x, i) => Math.abs(x - k * n[i]!)))).toBeLessThan(1e-12 * Math.max(1, k));
        },
      ),
    );
  });
  it('decides the place at its boundaries: 1, −1, a half turn (|w| ≤ tolerance), inside, outside', () => {
    const place = (q1: Quat) => derive({ ...DEFAULT_STATE, q1 }).s3.place;
    expect(place([0, 0, 0, 1])).toBe('identity');
    expect(place([0, 0, 0, -2])).toBe('minusOne');
    expect(place([1e-300, 0, 0, 1])).toBe('identityRounding');
    expect(place([1e-300, 0, 0, -1])).toBe('minusOneRounding');
    expect(place([1e-7, 0, 0, 1])).toBe('inside'); // w = 1 − 5 × 10⁻¹⁵: −q₁ has its (far) point
    expect(derive({ ...DEFAULT_STATE, q1: [0, 0, 0, -1] }).s3.p).toBeNull();
    expect(place([1, 0, 0, 0])).toBe('halfTurn');
    expect(place([1, 0, 0, HALF_TURN_TOLERANCE / 2])).toBe('halfTurn');
    expect(place([1, 0, 0, 1e-9])).toBe('inside');
    expect(place([1, 0, 0, -1e-9])).toBe('outside');
  });
});

describe('quaternions: the S³ card’s sentences at the singular quaternions', () => {
  const en = translator('en', messages),
    fr = translator('fr', messages);
  const facts = (q1: Quat) => derive({ ...DEFAULT_STATE, q1 }).s3;
  const text = (q1: Quat, lang = en) => {
    const say = s3Sentences(facts(q1));
    return [say.q1, say.minus, say.distance, say.place].map((key) => lang(key)).join(' | ');
  };
  it('q₁ = −1: no image, p(−q₁) = p(1) the origin (not −p/|p|²), no tan(90°), and no length of nothing', () => {
    const s = facts([0, 0, 0, -1]);
    expect([s.image, s.minusImage, s.place]).toEqual(['minusOne', 'point', 'minusOne']);
    expect(s.pMinus!.map((x) => Math.abs(x))).toEqual([0, 0, 0]);
    const said = text([0, 0, 0, -1]);
    expect(said).toContain('p(−q₁) = p(1) = (0, 0, 0), the origin');
    expect(said).toContain('tan 90° has no value');
    expect(said).not.toMatch(/−p\/\|p\|²|tan\(θ₁\/4\) = \{tan\}|\|p\(q₁\)\| =|none/);
    expect(text([0, 0, 0, -1], fr)).toContain('pas d’image');
  });
  it('q₁ = (10⁻³⁰⁰, 0, 0, 1): −q₁ is −1 to rounding (1 + w = 0, s ≠ 0), with no image, and nothing says it is outside', () => {
    const s = facts([1e-300, 0, 0, 1]);
    expect([s.image, s.minusImage, s.place]).toEqual(['point', 'minusOneRounding', 'identityRounding']);
    const said = text([1e-300, 0, 0, 1]);
    expect(said).toContain('−q₁ is −1 to rounding (1 + w = 0 in floating point): p(−q₁) has no image');
    expect(said).not.toMatch(/outside|q = −1\)|none/);
    const minus = s3Sentences(facts([-1e-300, 0, 0, -1]));
    expect([minus.q1, minus.minus]).toEqual(['quaternions.s3NoImageRounding', 'quaternions.s3MinusDirect']);
  });
  it('says an image exactly when 1 + w ≠ 0, “−1 exactly” only for (0, 0, 0, −1), and inside/outside as |p| < 1 < |p(−q)|', () => {
    const singular = fc.constantFrom<Quat>(
      [0, 0, 0, 1],
      [0, 0, 0, -1],
      [1e-300, 0, 0, 1],
      [0, -1e-200, 0, -1],
      [1e-8, 0, 0, -1],
    );
    fc.assert(
      fc.property(fc.oneof(unitQuat, singular), (q1) => {
        const s = facts(q1);
        const u = derive({ ...DEFAULT_STATE, q1 }).u1;
        // independently: a double w has 1 + w = 0 only when w = −1 exactly (Sterbenz); s = 0 makes it −1 itself
        const kind = (q: readonly number[]) =>
          q[3] !== -1 ? 'point' : q[0] === 0 && q[1] === 0 && q[2] === 0 ? 'minusOne' : 'minusOneRounding';
        expect(s.image).toBe(kind(u));
        expect(s.minusImage).toBe(kind(u.map((x) => -x)));
        expect(s.p === null).toBe(s.image !== 'point');
        const say = s3Sentences(s);
        if (s.place === 'inside') expect([s.pLength! < 1, s.pMinusLength! > 1]).toEqual([true, true]);
        if (s.place === 'outside') expect([s.pLength! > 1, s.pMinusLength! < 1]).toEqual([true, true]);
        if (s.image !== 'point') expect(say.distance).toBe('quaternions.s3DistanceNone');
        if (s.minusImage !== 'point') expect(['identity', 'identityRounding']).toContain(s.place);
      }),
    );
  });
  it('the picture’s sphere label in both languages', () => {
    expect(en('quaternions.s3SphereName')).toBe('|p| = 1: w = 0');
    expect(fr('quaternions.s3SphereName')).toBe('|p| = 1 : w = 0');
  });
});

describe('quaternions: the family q(θ) about n₁, θ = 720° t', () => {
  const family = (t: number) => derive({ ...at('q1=0,0.6,0.8,0'), t }).family;
  it('comes back as a rotation at 360° (q = −1, no point) and as a point only at 720°', () => {
    expect(family(0).phase).toBe('start');
    expect(family(0).p).toEqual([0, 0, 0]);
    expect(family(0.25).phase).toBe('first');
    expect(family(0.25).pLength).toBeCloseTo(1, 14); // 180°: on the unit sphere
    const back = family(0.5);
    expect(back.phase).toBe('objectBack');
    expect(back.q).toEqual([0, 0, 0, -1]);
    expect(back.p).toBeNull();
    const R = new THREE.Matrix4().makeRotationFromQuaternion(new THREE.Quaternion(...back.q));
    expect(R.equals(new THREE.Matrix4())).toBe(true);
    expect(family(0.75).phase).toBe('second');
    expect(family(1).phase).toBe('bothBack');
    expect(family(1).p).toEqual([0, 0, 0]);
  });
  it('puts q(θ) at tan(θ/4) n₁ on its line; q(θ + 360°) = −q(θ)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 0.5, noNaN: true }), (t) => {
        const a = family(t),
          b = family(t + 0.5);
        const n: Vec3 = [0, 0.6, 0.8];
        expect(Math.max(...a.q.map((x, i) => Math.abs(x + b.q[i]!)))).toBeLessThan(1e-14);
        const k = Math.tan((a.thetaDeg * Math.PI) / 720);
        // near θ = 360°, 1 + w cancels: p's error grows as 2⁻⁵³ |k|³ (|p| = k, 1 + w ≈ 2/k²)
        const error = a.p ? Math.max(...a.p.map((x, i) => Math.abs(x - k * n[i]!))) : 0;
        if (a.p && Math.abs(k) < 1e4) expect(error).toBeLessThan(1e-14 * Math.max(1, Math.abs(k)) ** 3);
      }),
    );
    expect(FAMILY_TOLERANCE).toBeLessThan(1e-9);
  });
});

describe('interpolation: the S³ inset', () => {
  const rot = (x: number, y: number, z: number, deg: number): Quat => {
    const t = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(x, y, z).normalize(), (deg * Math.PI) / 180);
    return [t.x, t.y, t.z, t.w];
  };
  it('keeps q2 when q1 · q2 ≥ 0 and takes −q2 when < 0: the nearer, by the chords', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (q1, q2) => {
        const inset = insetOf(q1, q2, q2);
        const nearerChord = inset.nearerIs === 'q2' ? inset.chordToQ2 : inset.chordToMinusQ2;
        expect(nearerChord).toBeLessThanOrEqual(Math.min(inset.chordToQ2, inset.chordToMinusQ2) + 1e-15);
      }),
    );
    const q1 = rot(1, 0, 0, 30),
      q2 = quat.negate(rot(0, 1, 0, 150));
    const inset = insetOf(q1, q2, quat.negate(q2));
    expect(inset.nearerIs).toBe('minusQ2');
    // the short arc ends at −q2's point, the long one at q2's; the chord joins q1 to the q2 used
    expect(inset.shortArc.at(-1)![1]).toBeCloseTo(inset.pMinus2![1], 12);
    expect(inset.longArc.at(-1)![1]).toBeCloseTo(inset.p2![1], 12);
    expect(inset.chord.at(-1)![1]).toBeCloseTo(inset.pMinus2![1], 12);
  });
  it('has no circle for q2 = ±q1', () => {
    const q: Quat = rot(1, 2, 3, 40);
    expect(insetOf(q, q, q).degenerate).toBe(true);
    expect(insetOf(q, quat.negate(q), q).circle).toEqual([]);
  });
});
