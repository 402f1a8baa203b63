/**
 * The quaternions page's claims (CLAIMS in its state.ts) at their boundary states — commuting and
 * anti-commuting factors, parallel vector parts, q and −q, non-unit and tiny q, v = 0 and v on the line
 * both orders agree on, angles 0, π and 2π, the r = √(1 + trace) shortcut near 180°, norms near a shown
 * digit — each checked against three.js or a few lines of this file, never the page's own helpers.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import './helpers'; // the fixed fast-check seed (FC_SEED to explore others)
import * as THREE from 'three';
import {
  ANTICOMMUTE_TOLERANCE,
  CLAIMS,
  COMMUTE_TOLERANCE,
  DEFAULT_STATE,
  derive,
  negate1,
  parse,
  serialize,
  withAngle,
  withProductTurned,
  withQuat,
  withVector,
  type State,
} from '../../src/pages/quaternions/state';
import { formatMagnitude } from '../../src/i18n';
import type { Quat, Vec3 } from '../../src/math';

const fromUrl = (query: string) => {
  const parsed = parse(new URLSearchParams(query));
  expect(parsed.ignored).toEqual([]);
  return parsed.state;
};
const typed = (s: State, which: 1 | 2, q: Quat): State => {
  const next = withQuat(s, which, q);
  if (typeof next === 'string') throw new Error(next);
  return next;
};
const state = (q1: Quat, q2: Quat, v: Vec3 = [1, 0, 0.5]): State => ({
  ...typed(typed(DEFAULT_STATE, 1, q1), 2, q2),
  v,
});

/** three.js: q1 q2 and q2 q1 (normalized), R1R2 v and R2R1 v, and how far apart. */
function oracle(s: State) {
  const q1 = new THREE.Quaternion(...s.q1).normalize(),
    q2 = new THREE.Quaternion(...s.q2).normalize();
  const p12 = q1.clone().multiply(q2),
    p21 = q2.clone().multiply(q1);
  const diff = (a: THREE.Quaternion, b: THREE.Quaternion, sign: number) =>
    Math.hypot(a.x - sign * b.x, a.y - sign * b.y, a.z - sign * b.z, a.w - sign * b.w);
  const v12 = new THREE.Vector3(...s.v).applyQuaternion(p12),
    v21 = new THREE.Vector3(...s.v).applyQuaternion(p21);
  return {
    commuteGap: diff(p12, p21, 1),
    antiGap: diff(p12, p21, -1),
    vectorGap: v12.distanceTo(v21),
    vLength: new THREE.Vector3(...s.v).length(),
  };
}

describe('quaternions claims: the table', () => {
  it('lists every predicate with its tolerance, each sentence once', () => {
    const keys = CLAIMS.flatMap((c) => c.messages);
    expect(new Set(keys).size).toBe(keys.length);
    for (const c of CLAIMS) expect(c.tolerance.length).toBeGreaterThan(5);
    expect(keys).toEqual(
      expect.arrayContaining([
        'quaternions.product',
        'quaternions.productCommute',
        'quaternions.stepOther',
        'quaternions.stepOtherCommute',
        'quaternions.stepOtherZero',
      ]),
    );
  });
});

describe('quaternions claims: the order of the factors (item 6)', () => {
  it('commuting factors, q1 = (0, 0, 1, 1), q2 = (0, 0, −2, 1): q1q2 = q2q1, the same vector, the objects turned alike', () => {
    const s = fromUrl('q1=0,0,1,1&q2=0,0,-2,1');
    const c = derive(s).claims;
    expect(c.order).toBe('commute');
    const o = oracle(s);
    expect(o.commuteGap).toBeLessThan(1e-15);
    expect(o.vectorGap).toBeLessThan(1e-15);
    expect(c.vectorDistance).toBeLessThan(1e-15);
  });
  it('commuting factors with v = 0: still "commute"; v = 0 is its own claim, unchanged by any rotation', () => {
    const s = fromUrl('q1=0,0,1,1&q2=0,0,-2,1&v=0,0,0');
    expect(derive(s).claims).toMatchObject({ order: 'commute', vector: 'zero' });
    const other = fromUrl('v=0,0,0'); // the default q1, q2 do not commute
    expect(derive(other).claims).toMatchObject({ order: 'neither', vector: 'zero' });
    expect(oracle(other).commuteGap).toBeGreaterThan(0.5);
  });
  it('anti-commuting factors, two half turns about perpendicular axes, q1 = i, q2 = j: q1q2 = −q2q1, one rotation', () => {
    for (const [q1, q2] of [
      [
        [1, 0, 0, 0],
        [0, 1, 0, 0],
      ],
      [
        [1, 1, 0, 0],
        [2, -2, 3, 0],
      ],
    ] as [Quat, Quat][]) {
      const s = state(q1, q2);
      const c = derive(s).claims;
      expect(c.order).toBe('antiCommute');
      const o = oracle(s);
      expect(o.antiGap).toBeLessThan(1e-15);
      expect(o.commuteGap).toBeGreaterThan(1);
      expect(o.vectorGap).toBeLessThan(1e-15);
    }
  });
  it('parallel vector parts typed as decimals, (0.1, 0.2, 0.3, 1) and (0.3, 0.6, 0.9, −2); q and −q; the identity: commute', () => {
    for (const [q1, q2] of [
      [
        [0.1, 0.2, 0.3, 1],
        [0.3, 0.6, 0.9, -2],
      ],
      [
        [1, 2, 3, 4],
        [-1, -2, -3, -4],
      ],
      [
        [0, 0, 0, 1],
        [1, 2, 3, 4],
      ],
      [
        [0, 0, 0, -5],
        [1, 0, 0, 0],
      ],
    ] as [Quat, Quat][]) {
      const s = state(q1, q2);
      expect(derive(s).claims.order, `${q1} ${q2}`).toBe('commute');
      expect(oracle(s).commuteGap).toBeLessThan(1e-15);
    }
  });
  it('just each side of the tolerance: vector parts 10⁻¹³ apart (relative) commute, 10⁻¹¹ do not', () => {
    expect(COMMUTE_TOLERANCE).toBeGreaterThan(1e-13);
    expect(COMMUTE_TOLERANCE).toBeLessThan(1e-11);
    expect(derive(state([0, 0, 1, 1], [1e-13, 0, 1, 2])).claims.order).toBe('commute');
    const apart = state([0, 0, 1, 1], [1e-11, 0, 1, 2]);
    expect(derive(apart).claims.order).toBe('neither');
    expect(oracle(apart).commuteGap).toBeGreaterThan(1e-12);
    // anti-commuting: w = 10⁻¹³ is a half turn to the tolerance, w = 10⁻¹¹ is not
    expect(ANTICOMMUTE_TOLERANCE).toBeLessThan(1e-11);
    expect(derive(state([1, 0, 0, 1e-13], [0, 1, 0, 0])).claims.order).toBe('antiCommute');
    expect(derive(state([1, 0, 0, 1e-11], [0, 1, 0, 0])).claims.order).toBe('neither');
  });
  it('tiny and huge q: the claims are those of q scaled to unit size (no underflow of ‖q‖²)', () => {
    for (const k of [1e-300, 1e-150, 1e5]) {
      const small = derive(state([1 * k, 2 * k, 0, k], [0, 0, 1, 1])).claims.order;
      expect(small).toBe('neither');
      expect(derive(state([0, 0, k, k], [0, 0, 1, 1])).claims.order).toBe('commute');
    }
    // a turn of 10⁻³²⁰ about y does not commute with z's in exact arithmetic; its products equal q₂'s to their rounding: commute
    const denormal = state([0, 1e-320, 0, 1], [0, 0, 1, 1]);
    expect(derive(denormal).claims.order).toBe('commute');
    expect(oracle(denormal).commuteGap).toBeLessThan(1e-300);
    expect(derive(state([0, 1e-14, 0, 1], [0, 0, 1, 1])).claims.order).toBe('neither'); // 10⁻¹⁴ apart, said (and shown × 10ⁿ)
  });
  it('v on the one line both orders agree on (the axis of (R2R1)⁻¹ R1R2): the same vector, though the orders differ', () => {
    const s0 = DEFAULT_STATE;
    const q1 = new THREE.Quaternion(...s0.q1).normalize(),
      q2 = new THREE.Quaternion(...s0.q2).normalize();
    const c = q2.clone().multiply(q1).invert().multiply(q1.clone().multiply(q2)); // (q2 q1)⁻¹ q1 q2: fixes exactly that line
    const axis = new THREE.Vector3(c.x, c.y, c.z).normalize().multiplyScalar(2);
    const s = { ...s0, v: axis.toArray() as unknown as Vec3 };
    expect(derive(s).claims).toMatchObject({ order: 'neither', vector: 'same' });
    expect(oracle(s).vectorGap).toBeLessThan(1e-14);
    // a hair off that line: another vector
    const off = { ...s, v: [s.v[0] + 1e-6, s.v[1], s.v[2]] as Vec3 };
    expect(derive(off).claims.vector).toBe('other');
    expect(oracle(off).vectorGap).toBeGreaterThan(1e-8);
  });
  it('any q1, q2, v, and families that reach the boundaries: the sentence chosen is true by three.js', () => {
    const c = fc.double({ min: -3, max: 3, noNaN: true });
    const q = fc.tuple(c, c, c, c).filter((x) => Math.hypot(...x) > 1e-3) as fc.Arbitrary<Quat>;
    const kind = fc.constantFrom('any', 'parallel', 'antiCommute', 'identity');
    fc.assert(
      fc.property(q, q, fc.tuple(c, c, c), kind, fc.double({ min: -2, max: 2, noNaN: true }), (q1, w, v, k, scale) => {
        const s1 = new THREE.Vector3(q1[0], q1[1], q1[2]);
        const perpendicular = new THREE.Vector3(w[0], w[1], w[2]).cross(s1);
        const q2: Quat =
          k === 'any'
            ? w
            : k === 'parallel'
              ? [q1[0] * scale, q1[1] * scale, q1[2] * scale, w[3]]
              : k === 'identity'
                ? [0, 0, 0, w[3] || 1]
                : [perpendicular.x, perpendicular.y, perpendicular.z, 0];
        const first: Quat = k === 'antiCommute' ? [q1[0], q1[1], q1[2], 0] : q1;
        const vLength = Math.hypot(...v);
        if (Math.hypot(...q2) < 1e-3 || Math.hypot(...first) < 1e-3 || (vLength > 0 && vLength < 1e-100)) return; // three.js's v′ underflows there
        const s = state(first, q2, v as Vec3);
        const claims = derive(s).claims;
        const o = oracle(s);
        if (claims.order === 'commute') expect(o.commuteGap).toBeLessThan(1e-11);
        if (claims.order === 'antiCommute') expect(o.antiGap).toBeLessThan(1e-11);
        if (claims.order === 'neither') expect(Math.min(o.commuteGap, o.antiGap)).toBeGreaterThan(1e-16);
        if (claims.order !== 'neither' || claims.vector !== 'other')
          expect(o.vectorGap).toBeLessThanOrEqual(1e-10 * Math.max(o.vLength, 1e-300));
        if (claims.vector === 'other') expect(o.vectorGap).toBeGreaterThan(1e-13 * o.vLength);
        if (claims.vector === 'zero') expect(o.vLength).toBe(0);
        if (k === 'parallel' || k === 'identity') expect(claims.order).toBe('commute');
        if (k === 'antiCommute' && perpendicular.length() > 1e-3) expect(claims.order).toBe('antiCommute');
      }),
      { numRuns: 500 },
    );
  });
});

describe('quaternions claims: unit or not, and the shortcut', () => {
  it('a norm near a shown digit: "unit" exactly when ‖q‖ reads 1 at the 7 digits shown', () => {
    for (const excess of [0, 1e-9, 4.9e-7, 5.1e-7, -4.9e-8, -6e-8, -4.9e-7, 3e-6]) {
      const q: Quat = [0, 0, 0, 1 + excess];
      const d = derive(typed(DEFAULT_STATE, 1, q));
      const shown = formatMagnitude(Math.hypot(...q), 'en', 7);
      expect(d.unit1, `${excess}: ${shown}`).toBe(Number(shown) === 1);
    }
    // typed with 7 digits, a unit quaternion: unit
    expect(derive(typed(DEFAULT_STATE, 1, [0, 0, 0.7071068, 0.7071068])).unit1).toBe(true);
  });
  it('angle = π exactly (q1 = i): 1 + trace = 0, the shortcut divides by r = 0; near π it gives a result, losing digits', () => {
    const d = derive(typed(DEFAULT_STATE, 1, [1, 0, 0, 0]));
    const m = new THREE.Matrix4().makeRotationFromQuaternion(new THREE.Quaternion(1, 0, 0, 0)).elements;
    expect(1 + m[0]! + m[5]! + m[10]!).toBe(0);
    expect(d.claims.shortcut).toBe('divideByZero');
    expect(d.claims.shortcutLost.kind).toBe('all');
    expect(d.claims.appLost.kind).toBe('none');
    const near = derive(withAngle(DEFAULT_STATE, 1, 179.9999));
    expect(near.claims.shortcut).toBe('result');
    expect(near.claims.shortcutLost.kind).toBe('some');
    expect(near.claims.shortcutLost.count).toBeGreaterThanOrEqual(9);
  });
  it('at and near π, about any axis: "no result" exactly when the shortcut’s numbers are not numbers; its cause said right', () => {
    const c = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(
      fc.property(
        fc.tuple(c, c, c).filter((x) => Math.hypot(...x) > 1e-3),
        fc.constantFrom(0, 1e-17, 1e-9, 1e-4),
        (axis, w) => {
          const d = derive(typed(DEFAULT_STATE, 1, [...axis, w] as unknown as Quat));
          const m = d.matrix;
          const finite = m.shortcut.every(Number.isFinite);
          expect(d.claims.shortcut === 'result').toBe(finite);
          if (d.claims.shortcut === 'negativeRoot') expect(1 + m.trace).toBeLessThan(0);
          if (d.claims.shortcut === 'divideByZero') expect(m.r).toBe(0);
          // three.js's trace agrees with the page's to rounding
          const e = new THREE.Matrix4().makeRotationFromQuaternion(
            new THREE.Quaternion(...axis, w).normalize(),
          ).elements;
          expect(Math.abs(e[0]! + e[5]! + e[10]! - m.trace)).toBeLessThan(1e-14);
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe('quaternions: links keep every digit (item 16)', () => {
  const bits = (s: State) => [...s.q1, ...s.q2, ...s.v];
  const same = (a: State, b: State) => bits(a).forEach((x, i) => expect(Object.is(x, bits(b)[i]), `${i}`).toBe(true));
  it('the presets (θ₁ = 179.9999° and 180°), a slider, −q1, a drag: parse(serialize(s)) is s, bit for bit', () => {
    const c = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(
      fc.property(
        fc.tuple(c, c, c, c).filter((x) => Math.hypot(...x) > 1e-3),
        fc.double({ min: -360, max: 360, noNaN: true }),
        (q, deg) => {
          const base = typed(DEFAULT_STATE, 2, q as unknown as Quat);
          const turn = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 2, 3).normalize(), deg / 100);
          const states = [
            withAngle(base, 1, 179.9999),
            withAngle(base, 1, 180),
            withAngle(base, 2, deg),
            negate1(base),
            withProductTurned(base, 'q2q1', [turn.x, turn.y, turn.z, turn.w]),
            withVector(base, [deg, -0, 1e-300]) as State,
          ];
          for (const s of states) {
            const back = parse(serialize(s));
            expect(back.ignored).toEqual([]);
            same(back.state, s);
          }
        },
      ),
      { numRuns: 200 },
    );
    // the near-180° preset keeps its w ≈ 8.7 × 10⁻⁷ to the last bit, and so the digits the shortcut loses
    const preset = withAngle(DEFAULT_STATE, 1, 179.9999);
    const back = parse(serialize(preset)).state;
    expect(derive(back).claims.shortcutLost).toEqual(derive(preset).claims.shortcutLost);
    expect(derive(back).matrix.shortcutError).toBe(derive(preset).matrix.shortcutError);
  });
});

describe('quaternions: the same vector near the commuting threshold (review)', () => {
  it('q₂ 5·10⁻¹³ off q₁’s axis: the orders differ, and v = (1, 0, 0), off the line they agree on, is another vector', () => {
    const s = fromUrl(
      'q1=0,0,0.7071067811865475,0.7071067811865476&q2=5e-13,0,0.25881904510252074,0.9659258262890683&v=1,0,0',
    );
    const d = derive(s);
    expect(d.claims.order).toBe('neither');
    expect(d.claims.vector).toBe('other');
  });
});
