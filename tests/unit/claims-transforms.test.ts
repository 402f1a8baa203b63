/**
 * The transforms page's sentences at their boundaries: each predicate of CLAIMS driven through parse/derive
 * (t = 0, R = I, t or p₀ on R's axis, p₀ = 0, a turn of 10⁻⁴°, points 10⁻⁹ apart, s < 0) and checked against
 * gl-matrix, three.js and the test's own lines; and a set-state that names the pivot's inputs (item 20).
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import * as glMatrix from './gl64';
import { euler, type EulerConvention, type Vec3 } from '../../src/math';
import { stateFromMessage } from '../../src/ui/page';
import {
  CLAIMS,
  DEFAULT_STATE,
  derive,
  applyNamed,
  parse,
  serialize,
  type State,
} from '../../src/pages/transforms/state';
import { messages } from '../../src/pages/transforms/messages';
import './helpers'; // fast-check's fixed seed

const state = (query: string): State => parse(new URLSearchParams(query)).state;
const RAD = Math.PI / 180;

/** R as three.js builds it from the Euler angles (its orders are the intrinsic ones; the extrinsic ones are them reversed). */
function threeRotation(s: State): THREE.Matrix4 {
  const intrinsic = s.convention === s.convention.toUpperCase();
  const order = (intrinsic ? s.convention : [...s.convention.toUpperCase()].reverse().join('')) as THREE.EulerOrder;
  const angles = intrinsic ? s.anglesDeg : [...s.anglesDeg].reverse();
  const perAxis = [0, 0, 0];
  [...order].forEach((axis, i) => (perAxis['XYZ'.indexOf(axis)] = angles[i]! * RAD));
  return new THREE.Matrix4().makeRotationFromEuler(new THREE.Euler(perAxis[0], perAxis[1], perAxis[2], order));
}
/** R v and what a reader sees of v and R v at these decimals. */
const turned = (s: State, v: Vec3) => new THREE.Vector3(...v).applyMatrix4(threeRotation(s)).toArray();
const readsAlike = (a: readonly number[], b: readonly number[], digits: number) =>
  a.every((x, i) => Number(x.toFixed(digits)) === Number(b[i]!.toFixed(digits))); // −0.000 reads 0.000
/** Alike at every number of decimals the page may print them with (3 … 12): two that straddle a rounding step at 9 decimals read apart there. */
const alikeAtEvery = (a: readonly number[], b: readonly number[]) =>
  Array.from({ length: 10 }, (_, i) => i + 3).every((d) => readsAlike(a, b, d));

describe('transforms CLAIMS: the table', () => {
  it('names only messages of the page, each predicate with a tolerance in words and numbers', () => {
    for (const c of CLAIMS) {
      for (const key of c.messages) expect(messages.en, key).toHaveProperty([key]);
      expect(c.tolerance).toMatch(/\d/);
    }
  });
  it('three.js’s Euler is the page’s R (the oracle below is sound), in every convention three.js has', () => {
    for (const conv of euler.CONVENTIONS.filter((c) => new Set(c.toUpperCase()).size === 3)) {
      const s = { ...DEFAULT_STATE, convention: conv as EulerConvention, anglesDeg: [10, 20, 30] as Vec3 };
      const R = threeRotation(s).elements;
      const ours = derive(s).R; // row by row
      for (let r = 0; r < 3; r++)
        for (let c = 0; c < 3; c++) expect(Math.abs(R[4 * c + r]! - ours[3 * r + c]!)).toBeLessThan(1e-15);
    }
  });
});

describe('transforms CLAIMS: the pivot on R’s axis (issue 21, item 4)', () => {
  it('mode=pivot&euler=0,0,60&p0=0,0,5: R p₀ = p₀ and M = R, no “≠”, no arc', () => {
    const s = state('mode=pivot&euler=0,0,60&p0=0,0,5');
    const d = derive(s);
    expect(d.pivot.fixed).toBe('axis');
    const Rp = turned(s, s.p0);
    expect(readsAlike(Rp, s.p0, 3)).toBe(true);
    // M = T(p₀) R T(−p₀) by gl-matrix is R
    const M = glMatrix.mat4.create();
    glMatrix.mat4.translate(M, M, s.p0 as unknown as glMatrix.vec3);
    glMatrix.mat4.multiply(M, M, threeRotation(s).elements as unknown as glMatrix.mat4);
    glMatrix.mat4.translate(M, M, s.p0.map((x) => -x) as unknown as glMatrix.vec3);
    const R = threeRotation(s).elements;
    for (let i = 0; i < 16; i++) expect(Math.abs(M[i]! - R[i]!)).toBeLessThan(1e-14);
  });

  it('p₀ = 0, R = I, p₀ on a slanted axis: fixed, for the reason the test finds', () => {
    expect(derive(state('mode=pivot&euler=10,20,30&p0=0,0,0')).pivot.fixed).toBe('zero');
    expect(derive(state('mode=pivot&euler=0,0,0&p0=1,2,3')).pivot.fixed).toBe('identity');
    const slanted = state('mode=pivot&conv=ZYX&euler=30,45,60');
    // R's axis by the test's own lines: the eigenvector of eigenvalue 1, from R − Rᵀ
    const R = threeRotation(slanted).elements;
    const axis = new THREE.Vector3(R[6]! - R[9]!, R[8]! - R[2]!, R[1]! - R[4]!).normalize();
    const onAxis = axis.clone().multiplyScalar(2.5).toArray() as Vec3;
    const d = derive({ ...slanted, p0: onAxis });
    expect(d.pivot.fixed).toBe('axis');
    expect(readsAlike(turned(slanted, onAxis), onAxis, 12)).toBe(true);
  });

  it('fc: whenever R p₀ and p₀ read alike at the decimals shown, no “≠” is said; when it is said, they read apart', () => {
    const near = fc.tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.integer({ min: -14, max: 0 }));
    fc.assert(
      fc.property(
        fc.constantFrom(...euler.CONVENTIONS),
        fc.tuple(
          fc.double({ min: -180, max: 180, noNaN: true }),
          fc.double({ min: -80, max: 80, noNaN: true }),
          fc.double({ min: -180, max: 180, noNaN: true }),
        ),
        near,
        fc.boolean(),
        (conv, angles, [k, e], alongAxis) => {
          const base = state(`mode=pivot&conv=${conv}&euler=${angles.join(',')}`);
          const R = threeRotation(base).elements;
          const axis = new THREE.Vector3(R[6]! - R[9]!, R[8]! - R[2]!, R[1]! - R[4]!);
          fc.pre(axis.length() > 1e-3);
          axis.normalize();
          // on the axis, plus an offset 10^e across it (or anywhere, scaled by 10^e)
          const across = new THREE.Vector3(1, 2, 3)
            .cross(axis)
            .normalize()
            .multiplyScalar(10 ** e);
          const p0 = (
            alongAxis ? axis.clone().multiplyScalar(k).add(across) : new THREE.Vector3(k, 1, -2).multiplyScalar(10 ** e)
          ).toArray() as Vec3;
          const s = { ...base, p0 };
          const d = derive(s).pivot;
          const Rp = turned(s, p0);
          if (d.fixed === null) expect(readsAlike(Rp, p0, d.digits)).toBe(false);
          else expect(d.fixed === 'axis' || d.fixed === 'digits' || d.fixed === 'zero').toBe(true);
          if (alikeAtEvery(Rp, p0)) expect(d.fixed).not.toBeNull();
        },
      ),
      { numRuns: 120 },
    );
  });
});

describe('transforms CLAIMS: TR against RT at its boundaries', () => {
  it('t = 0, R = I, t on R’s axis: TR = RT, as gl-matrix’s products say', () => {
    for (const [query, why] of [
      ['euler=0,0,90&trans=0,0,0', 'zero'],
      ['euler=0,0,0&trans=1,2,3', 'identity'],
      ['euler=0,0,90&trans=0,0,2', 'axis'],
      ['euler=0,0,1e-5&trans=1,0,0', 'identity'],
    ] as const) {
      const s = state(`mode=order&${query}`),
        d = derive(s);
      expect(d.order.commute, query).toBe(why);
      const R = threeRotation(s).elements as unknown as glMatrix.mat4;
      const T = glMatrix.mat4.fromTranslation(glMatrix.mat4.create(), s.trans as unknown as glMatrix.vec3);
      const TR = glMatrix.mat4.multiply(glMatrix.mat4.create(), T, R),
        RT = glMatrix.mat4.multiply(glMatrix.mat4.create(), R, T);
      expect(Math.max(...Array.from(TR).map((x, i) => Math.abs(x - RT[i]!))), query).toBeLessThan(1e-5);
    }
  });

  it('a turn of 10⁻⁴° moves t = (1, 0, 0) by 1.7·10⁻⁶: TR ≠ RT, and t and Rt are printed with the decimals that show it; the angle does not read 0.0°', () => {
    const s = state('mode=order&euler=0,0,0.0001&trans=1,0,0'),
      d = derive(s);
    expect(d.order.commute).toBeNull();
    const Rt = turned(s, s.trans);
    expect(readsAlike(Rt, s.trans, 3)).toBe(true); // what the page printed next to “not to t”
    expect(readsAlike(Rt, s.trans, d.order.digits)).toBe(false);
    expect(d.order.digits).toBe(6);
    expect(Number(d.angleDeg.toFixed(d.angleDigits))).not.toBe(0);
    expect(Number((d.angleDeg * RAD).toFixed(d.angleDigits + 2))).not.toBe(0);
  });

  it('fc: “≠” only between t and Rt that read apart; alike at every decimal up to 12 is never “≠”', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -180, max: 180, noNaN: true }),
          fc.double({ min: -80, max: 80, noNaN: true }),
          fc.double({ min: -180, max: 180, noNaN: true }),
        ),
        fc.tuple(
          fc.double({ min: -3, max: 3, noNaN: true }),
          fc.double({ min: -3, max: 3, noNaN: true }),
          fc.double({ min: -3, max: 3, noNaN: true }),
        ),
        fc.integer({ min: -14, max: 1 }),
        (angles, v, e) => {
          const s = state(
            `mode=order&conv=zyx&euler=${angles.map((x) => x * 10 ** Math.min(0, e + 6)).join(',')}&trans=${v.map((x) => x * 10 ** e).join(',')}`,
          );
          const d = derive(s);
          const Rt = turned(s, s.trans);
          if (d.order.commute === null) expect(readsAlike(Rt, s.trans, d.order.digits)).toBe(false);
          if (alikeAtEvery(Rt, s.trans)) expect(d.order.commute).not.toBeNull();
        },
      ),
      { numRuns: 120 },
    );
  });

  it('s < 0 is a reflection: det M = s³ < 0 by gl-matrix', () => {
    for (const sc of [-2, -0.5, 0.5, 2]) {
      const s = state(`mode=inverse&euler=10,20,30&trans=1,2,3&s=${sc}`),
        d = derive(s);
      const M = glMatrix.mat4.scale(glMatrix.mat4.create(), threeRotation(s).elements as unknown as glMatrix.mat4, [
        sc,
        sc,
        sc,
      ]);
      expect(Math.sign(glMatrix.mat4.determinant(M))).toBe(Math.sign(sc));
      expect(d.inverse.reflection).toBe(sc < 0);
    }
  });
});

describe('transforms: a set-state names what it sends, and only that is answered (item 20)', () => {
  const page = { parse, serialize, applyNamed };
  const send = (current: State, message: Record<string, string>) =>
    stateFromMessage(page, current, Object.entries(message));

  it('{mode: pivot, p0, euler, conv} from the inverse mode: no error about trans or s, which were not sent', () => {
    const current = state('mode=inverse&trans=1,2,3&s=2');
    const next = send(current, { mode: 'pivot', p0: '0,0,5', euler: '0,0,60', conv: 'XYZ' });
    expect(next.ignored).toEqual([]);
    expect(next.state).toMatchObject({ mode: 'pivot', p0: [0, 0, 5], anglesDeg: [0, 0, 60], trans: [1, 2, 3], s: 2 });
    expect(derive(next.state!).pivot.fixed).toBe('axis');
  });

  it('a parameter the host did send that the mode does not use is still answered; what is kept is kept', () => {
    const current = state('mode=order&trans=1,2,3');
    const next = send(current, { mode: 'pivot', trans: '4,5,6' });
    expect(next.ignored.map((i) => [i.name, i.reason.key])).toEqual([['trans', 'transforms.reasonOtherMode']]);
    expect(next.state).toMatchObject({ mode: 'pivot', trans: [1, 2, 3] });
    expect(send(current, { euler: '1,2' }).ignored.map((i) => i.name)).toEqual(['euler']);
    expect(send(current, { tilt: '3' }).state).toBeNull();
  });
});
