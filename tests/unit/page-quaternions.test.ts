import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { mat3, quat, vec3, type Quat, type Vec3 } from '../../src/math';
import {
  DEFAULT_STATE,
  UNITS,
  derive,
  digitsLost,
  applyNamed,
  negate1,
  parse,
  serialize,
  unitProduct,
  withAngle,
  withProductTurned,
  withQuat,
  withVector,
  type State,
  type Unit,
} from '../../src/pages/quaternions/state';
import { angleAboutDeg, axisOf } from '../../src/ui/quat-params';
import { maxDiff, quatDiff, unitQuat } from './helpers';

const params = (s: string) => new URLSearchParams(s);
const DEG = Math.PI / 180;
const typed = (s: State, which: 1 | 2, q: Quat): State => {
  const next = withQuat(s, which, q);
  if (typeof next === 'string') throw new Error(next);
  return next;
};
/** Any quaternion a student may type: a unit one scaled by 10⁻³ to 10³. */
const anyQuat = fc
  .tuple(unitQuat, fc.double({ min: -3, max: 3, noNaN: true }))
  .map(([q, e]) => q.map((x) => x * 10 ** e) as unknown as Quat);
const vector = fc.tuple(
  ...[0, 1, 2].map(() => fc.double({ min: -10, max: 10, noNaN: true })),
) as unknown as fc.Arbitrary<Vec3>;
const threeQuat = (q: Quat) => new THREE.Quaternion(q[0], q[1], q[2], q[3]);

describe('quaternions page: URL state', () => {
  it('defaults with no parameters, nothing ignored; the default q1 q2 and q2 q1 are the two 120° turns (½, ±½, ½, ½)', () => {
    expect(parse(params(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
    const d = derive(DEFAULT_STATE);
    expect(maxDiff(d.product.p12, [0.5, 0.5, 0.5, 0.5])).toBeLessThan(1e-15);
    expect(maxDiff(d.product.p21, [0.5, -0.5, 0.5, 0.5])).toBeLessThan(1e-15);
  });
  it('round-trips exactly through serialize → parse, whatever was typed, slid or negated: the state keeps every digit, and so does the URL', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, vector, fc.double({ min: -360, max: 360, noNaN: true }), (q1, q2, v, deg) => {
        const states = [typed(typed(DEFAULT_STATE, 1, q1), 2, q2)];
        states.push(withVector(states[0]!, v) as State, negate1(states[0]!), withAngle(states[0]!, 2, deg));
        for (const s of states) {
          const back = parse(serialize(s));
          expect(back.ignored).toEqual([]);
          expect([back.state.q1, back.state.q2, back.state.v]).toEqual([s.q1, s.q2, s.v]);
          expect(serialize(back.state).toString()).toBe(serialize(s).toString());
        }
      }),
      { numRuns: 300 },
    );
  });
  it('writes the URL’s shortest exact digits: the θ slider at −35° about z', () => {
    const s = withAngle(DEFAULT_STATE, 1, -35);
    expect(serialize(s).get('q1')).toBe('0,0,-0.3007057995042731,0.9537169507482269');
    expect(serialize(DEFAULT_STATE).toString()).toBe(
      'q1=0%2C0%2C0.7071067811865475%2C0.7071067811865476&q2=0.7071067811865475%2C0%2C0%2C0.7071067811865476&v=1%2C0%2C0.5',
    );
    expect(serialize(typed(DEFAULT_STATE, 1, [1e-9, 0, 0, 2e-9])).get('q1')).toBe('1e-9,0,0,2e-9'); // a tiny q keeps its scale
    expect(serialize(typed(DEFAULT_STATE, 1, [-0, 0, 1, 1])).get('q1')).toBe('0,0,1,1'); // never −0
  });
  it('ignores garbage with a reason, keeps the rest: the zero quaternion, non-finite numbers, too many or too few', () => {
    const bad = parse(params('q1=<script>alert(1)</script>&q2=1,2&v=NaN,0,0'));
    expect(bad.state).toEqual(DEFAULT_STATE);
    expect(bad.ignored.map((i) => i.name)).toEqual(['q1', 'q2', 'v']);
    const zero = parse(params('q1=0,0,0,0&q2=0,0,1,0'));
    expect(zero.ignored).toEqual([{ name: 'q1', reason: { key: 'quaternions.reasonZero' } }]);
    expect(zero.state.q1).toEqual(DEFAULT_STATE.q1);
    expect(zero.state.q2).toEqual([0, 0, 1, 0]);
    for (const text of ['1e999,0,0,1', 'Infinity,0,0,1', '2e6,0,0,1']) {
      expect(
        parse(params(`q2=${text}`)).ignored.map((i) => i.name),
        text,
      ).toEqual(['q2']);
    }
  });
  it('a set-state naming only q2 keeps q1, its axis (kept through θ = 0) and v', () => {
    const current = withAngle(typed(DEFAULT_STATE, 1, [0, 1, 0, 1]), 1, 0); // q1 = 1, about y still
    expect(current.q1).toEqual([0, 0, 0, 1]);
    const next = { ...current };
    const p = serialize(current);
    p.set('q2', '0,0,1,0');
    const parsed = parse(p).state;
    expect(parsed.axis1).toEqual(DEFAULT_STATE.axis1); // the URL has no axis for q1 = 1
    const followed = applyNamed(current, parsed, new Set(['q2']));
    expect(followed).toEqual({ ...next, q2: [0, 0, 1, 0], axis2: [0, 0, 1] });
    expect(applyNamed(current, parse(params('q1=1,0,0,0')).state, new Set(['q1']))).toMatchObject({
      q1: [1, 0, 0, 0],
      axis1: [1, 0, 0],
      v: current.v,
    });
  });
});

describe('quaternions page: typed input and the sliders', () => {
  it('non-unit: kept as typed (the URL says what was written), turned by q/‖q‖, said with its norm', () => {
    const s = typed(DEFAULT_STATE, 1, [0, 0, 2, 2]);
    expect(serialize(s).get('q1')).toBe('0,0,2,2');
    const d = derive(s);
    expect(d.unit1).toBe(false);
    expect(d.norm1).toBeCloseTo(Math.sqrt(8), 14);
    expect(maxDiff(d.u1, [0, 0, Math.SQRT1_2, Math.SQRT1_2])).toBeLessThan(1e-15);
    expect(d.angle1Deg).toBeCloseTo(90, 12);
    // q v q* with the raw q scales by ‖q‖² = 8
    expect(d.scaling.typed).toBe(true);
    expect(d.scaling.normSquared).toBeCloseTo(8, 13);
    expect(maxDiff(d.scaling.result, vec3.scale(d.rotation.vPrime, 8))).toBeLessThan(1e-13);
    // unit, or off by the URL's rounding only: unit; the unit card then shows 2 q1, scaling by 4
    const unit = derive(DEFAULT_STATE);
    expect([unit.unit1, unit.unit2, unit.scaling.typed]).toEqual([true, true, false]);
    expect(unit.scaling.normSquared).toBeCloseTo(4, 12);
  });
  it('zero quaternion and too large: refused, the state kept', () => {
    expect(withQuat(DEFAULT_STATE, 1, [0, 0, 0, 0])).toBe('zero');
    expect(withQuat(DEFAULT_STATE, 2, [0, -0, 0, 0])).toBe('zero');
    expect(withQuat(DEFAULT_STATE, 1, [2e6, 0, 0, 1])).toBe('tooLarge');
    expect(withVector(DEFAULT_STATE, [0, -3e6, 0])).toBe('tooLarge');
    expect(withVector(DEFAULT_STATE, [0, 0, 0])).toMatchObject({ v: [0, 0, 0] });
  });
  it('θ about the axis: in [−360°, 360°], read back from q; through 0 the axis stays; −q is θ ∓ 360° about the same axis', () => {
    fc.assert(
      fc.property(fc.double({ min: -359.99, max: 360, noNaN: true }), (deg) => {
        const s = withAngle(typed(DEFAULT_STATE, 1, [1, 2, 2, 0.5]), 1, deg);
        const d = derive(s);
        expect(Math.abs(d.angle1Deg - deg)).toBeLessThan(1e-4); // 7 digits of q
        expect(maxDiff(s.axis1, [1 / 3, 2 / 3, 2 / 3])).toBeLessThan(1e-15);
        const minus = derive(negate1(s));
        expect(Math.abs(minus.angle1Deg - d.angle1Deg)).toBeCloseTo(360, 4); // on the other side of 0: 360° − θ about −n
        expect(minus.angle1Deg).toBeGreaterThanOrEqual(-360);
        expect(minus.angle1Deg).toBeLessThanOrEqual(360);
        expect(maxDiff(mat3.fromQuat(minus.u1), mat3.fromQuat(d.u1))).toBe(0);
      }),
      { numRuns: 300 },
    );
    const identity = withAngle(DEFAULT_STATE, 1, 0);
    expect(identity.q1).toEqual([0, 0, 0, 1]);
    expect(identity.axis1).toEqual([0, 0, 1]);
    expect(withAngle(identity, 1, 30).q1).toEqual([0, 0, Math.sin(15 * DEG), Math.cos(15 * DEG)]);
    expect(derive(negate1(identity)).angle1Deg).toBe(360);
  });
  it('a typed q gets its own axis, its first non-zero component positive: (0, 0, −0.7, 0.7) is −90° about z', () => {
    expect(axisOf([0, 0, -0.7, 0.7], [1, 0, 0])).toEqual([0, 0, 1]);
    expect(angleAboutDeg(quat.normalize([0, 0, -0.7, 0.7]), [0, 0, 1])).toBeCloseTo(-90, 12);
    expect(axisOf([0, 0, 0, -1], [0, 1, 0])).toEqual([0, 1, 0]);
    expect(maxDiff(axisOf([-1, 2, 0, 0], [0, 0, 1]), vec3.normalize([1, -2, 0]))).toBe(0);
  });
});

describe('quaternions page: the algebra', () => {
  it('the table of 1, i, j, k is the lecture’s: i² = j² = k² = ijk = −1, ij = −ji = k, jk = −kj = i, ki = −ik = j', () => {
    const written = (a: Unit, b: Unit) => {
      const p = unitProduct(a, b);
      return `${p.sign < 0 ? '-' : ''}${p.unit}`;
    };
    expect(UNITS.map((a) => UNITS.map((b) => written(a, b)))).toEqual([
      ['1', 'i', 'j', 'k'],
      ['i', '-1', 'k', '-j'],
      ['j', '-k', '-1', 'i'],
      ['k', 'j', '-i', '-1'],
    ]);
    const [i, j, k] = [
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
    ] as Quat[];
    expect(quat.multiply(quat.multiply(i!, j!), k!)).toEqual([0, 0, 0, -1]);
  });
  it('conjugate, norm, inverse of q1 as typed: q1 q1⁻¹ = 1, q1⁻¹ = q1* only when unit; no overflow at 10⁻³⁰⁰', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const d = derive(typed(DEFAULT_STATE, 1, q));
        expect(maxDiff(d.algebra.identity, [0, 0, 0, 1])).toBeLessThan(1e-14);
        expect(
          maxDiff(d.algebra.conjugate, [-d.u1[0] * d.norm1, -d.u1[1] * d.norm1, -d.u1[2] * d.norm1, d.u1[3] * d.norm1]),
        ).toBeLessThan(1e-12 * Math.max(1, d.norm1));
      }),
      { numRuns: 300 },
    );
    const tiny = derive(typed(DEFAULT_STATE, 1, [0, 0, 1e-300, 1e-300]));
    expect(tiny.algebra.inverse.every(Number.isFinite)).toBe(true);
    expect(maxDiff(tiny.algebra.identity, [0, 0, 0, 1])).toBeLessThan(1e-15);
  });
  it('q1 q2 ≠ q2 q1: the difference is 2 (s1 × s2, 0); the component form and the vector form both give the product (three.js as oracle)', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const d = derive(typed(typed(DEFAULT_STATE, 1, a), 2, b));
        const p = d.product;
        expect(maxDiff(p.difference, p.twiceCross)).toBeLessThan(1e-15);
        const oracle12 = threeQuat(d.u1).multiply(threeQuat(d.u2));
        const oracle21 = threeQuat(d.u2).multiply(threeQuat(d.u1));
        expect(maxDiff(p.p12, oracle12.toArray())).toBeLessThan(1e-15);
        expect(maxDiff(p.p21, oracle21.toArray())).toBeLessThan(1e-15);
        const signs = [
          [1, 1, 1, -1],
          [1, 1, 1, -1],
          [1, 1, 1, -1],
          [1, -1, -1, -1],
        ];
        expect(
          maxDiff(
            p.terms12.map((terms, r) => terms.reduce((sum, x, c) => sum + signs[r]![c]! * x, 0)),
            p.p12,
          ),
        ).toBeLessThan(1e-15);
        for (const [form, product] of [
          [p.vector12, p.p12],
          [p.vector21, p.p21],
        ] as const) {
          expect(maxDiff([...vec3.add(form.symmetric, form.cross), form.scalar], product)).toBeLessThan(1e-15);
        }
        expect(p.vector21.cross).toEqual(vec3.cross([d.u2[0], d.u2[1], d.u2[2]], [d.u1[0], d.u1[1], d.u1[2]]));
      }),
      { numRuns: 500 },
    );
    const d = derive(DEFAULT_STATE); // 90° about z and x: they do not commute
    expect(maxDiff(d.product.difference, [0, 1, 0, 0])).toBeLessThan(1e-6);
    const sameAxis = derive(typed(DEFAULT_STATE, 2, [0, 0, 0.3, 0.9]));
    expect(maxDiff(sameAxis.product.p12, sameAxis.product.p21)).toBeLessThan(1e-16); // parallel axes commute
  });
  it('q v q* = R(q) v = the lecture’s (w² − ‖s‖²) v + 2 (s·v) s + 2w (s × v), a pure quaternion (three.js applyQuaternion as oracle)', () => {
    fc.assert(
      fc.property(anyQuat, vector, (q, v) => {
        const s = withVector(typed(DEFAULT_STATE, 1, q), v) as State;
        const r = derive(s).rotation;
        const scale = Math.max(1, vec3.length(s.v));
        expect(maxDiff(r.qv, [...s.v, 0])).toBe(0);
        expect(Math.abs(r.result[3])).toBeLessThan(1e-14 * scale);
        expect(maxDiff(r.vPrime, r.lecture)).toBeLessThan(1e-14 * scale);
        expect(maxDiff(r.vPrime, r.matrix)).toBeLessThan(1e-14 * scale);
        expect(r.agreement).toBeLessThan(1e-14 * scale);
        expect(
          maxDiff(r.vPrime, new THREE.Vector3(...s.v).applyQuaternion(threeQuat(derive(s).u1)).toArray()),
        ).toBeLessThan(1e-14 * scale);
        expect(maxDiff(vec3.add(vec3.add(r.scaled, r.along), r.turned), r.lecture)).toBe(0);
      }),
      { numRuns: 500 },
    );
  });
  it('composition: q1 q2 turns like R1 R2 (R2 first), the lecture’s demonstration step by step; q2 q1 like R2 R1', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, vector, (a, b, v) => {
        const s = withVector(typed(typed(DEFAULT_STATE, 1, a), 2, b), v) as State;
        const d = derive(s);
        const c = d.composition;
        const scale = Math.max(1, vec3.length(s.v));
        expect(maxDiff(c.R2v, quat.rotate(d.u2, s.v))).toBe(0);
        expect(maxDiff(c.p12v, c.R1R2v)).toBeLessThan(1e-14 * scale);
        expect(maxDiff(c.R2R1v, quat.rotate(d.product.p21, s.v))).toBeLessThan(1e-14 * scale);
        expect(c.matrixError).toBeLessThan(1e-14);
      }),
      { numRuns: 300 },
    );
    expect(derive(DEFAULT_STATE).composition.orderDifference).toBeCloseTo(1, 6);
  });
  it('q ≡ −q: the same R entry by entry; −R is no rotation: det −1', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const d = derive(typed(DEFAULT_STATE, 1, q));
        expect(d.negation.sameR).toBe(0);
        expect(quat.equals(d.negation.minus, d.u1)).toBe(true);
        expect(d.negation.minusRDeterminant).toBeCloseTo(-1, 12);
        expect(mat3.isRotation(d.negation.minusR)).toBe(false);
      }),
      { numRuns: 300 },
    );
  });
});

describe('quaternions page: quaternion → matrix → quaternion', () => {
  it('the shortcut r = √(1 + trace) is right away from 180°, as accurate as quat.fromMat3', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const d = derive(typed(DEFAULT_STATE, 1, q)).matrix;
        fc.pre(1 + d.trace > 0.5);
        expect(d.shortcutError).toBeLessThan(4e-15);
        expect(d.appError).toBeLessThan(4e-15);
      }),
      { numRuns: 300 },
    );
  });
  it('angle = 180° (trace = −1): the shortcut divides 0 by 0, every digit lost; the app’s branch is exact', () => {
    for (const q of [
      [0, 0, 1, 0],
      [1, 0, 0, 0],
      [0.6, 0.8, 0, 0],
      [2 / 3, -1 / 3, 2 / 3, 0],
    ] as Quat[]) {
      const s = typed(DEFAULT_STATE, 1, q);
      const d = derive(s);
      expect(d.angle1Deg).toBeCloseTo(180, 12);
      expect(d.matrix.trace).toBeCloseTo(-1, 15);
      expect(Number.isFinite(d.matrix.shortcutError)).toBe(false);
      expect(digitsLost(d.matrix.shortcutError)).toBe(16);
      expect(d.matrix.appError).toBeLessThan(1e-15);
      expect(digitsLost(d.matrix.appError)).toBe(0);
      // the picture's arc goes halfway round: it ends at v′
      expect(maxDiff(d.scene.arc.at(-1)!, d.rotation.vPrime)).toBeLessThan(1e-14);
    }
    const halfTurn = quat.fromMat3Shortcut(
      mat3.fromRows([
        [-1, 0, 0],
        [0, -1, 0],
        [0, 0, 1],
      ]),
    );
    expect(halfTurn.r).toBe(0);
    expect(halfTurn.q.slice(0, 3).every(Number.isNaN)).toBe(true); // 0 / 0
  });
  it('trace → −1: at 179.9999° the shortcut loses about 11 of the 16 digits, the app none; the loss grows as 1/(1 + trace)', () => {
    const near = derive(withAngle(DEFAULT_STATE, 1, 179.9999)).matrix;
    expect(1 + near.trace).toBeGreaterThan(0);
    expect(1 + near.trace).toBeLessThan(1e-11);
    expect(digitsLost(near.shortcutError)).toBeGreaterThanOrEqual(9);
    expect(digitsLost(near.appError)).toBeLessThanOrEqual(1);
    const farther = derive(withAngle(DEFAULT_STATE, 1, 179)).matrix;
    expect(digitsLost(farther.shortcutError)).toBeLessThan(digitsLost(near.shortcutError));
    expect([digitsLost(0), digitsLost(1e-16), digitsLost(1.1e-5), digitsLost(NaN)]).toEqual([0, 0, 11, 16]);
  });
  it('the arc from v to v′ is the short way (≤ 180°), the same for q1 and −q1', () => {
    const s = withAngle(DEFAULT_STATE, 1, 270);
    const [d, minus] = [derive(s), derive(negate1(s))];
    expect(maxDiff(d.scene.arc, minus.scene.arc)).toBe(0);
    expect(maxDiff(d.scene.arc.at(-1)!, d.rotation.vPrime)).toBeLessThan(1e-15);
    expect(
      maxDiff(d.scene.arc[24]!, quat.rotate(quat.fromAxisAngle([0, 0, 1], -45 * DEG), DEFAULT_STATE.v)),
    ).toBeLessThan(1e-6);
    expect(quatDiff(d.matrix.exact, quat.fromAxisAngle([0, 0, 1], 270 * DEG))).toBeLessThan(1e-7);
  });
});

describe('quaternions page: a product’s body turned with the pointer (the ArcBall)', () => {
  it('the body dragged turns by the turn; q₂ and ‖q₁‖ are kept', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitQuat, fc.double({ min: 0.5, max: 3, noNaN: true }), (q1, q2, turn, scale) => {
        const state = { ...DEFAULT_STATE, q1: q1.map((x) => x * scale) as unknown as Quat, q2 };
        for (const product of ['q1q2', 'q2q1'] as const) {
          const next = withProductTurned(state, product, turn);
          expect(next.q2).toBe(state.q2);
          expect(quat.norm(next.q1)).toBeCloseTo(scale, 6); // the URL's 10 digits
          const [before, after] = [derive(state), derive(next)].map((d) =>
            product === 'q1q2' ? d.product.p12 : d.product.p21,
          );
          expect(quatDiff(after!, quat.multiply(turn, before!))).toBeLessThan(1e-8);
        }
      }),
      { numRuns: 300 },
    );
  });
});
