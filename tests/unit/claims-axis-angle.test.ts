/**
 * The axis-angle page's claims (CLAIMS in its state.ts) at their boundary states — opposite, parallel,
 * nearly so, each side of the tolerance, θ at 0, π and 2π, lengths near a displayed digit — each checked
 * against three.js or a few lines of this file, never the page's own helpers.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import './helpers'; // the fixed fast-check seed (FC_SEED to explore others)
import * as THREE from 'three';
import {
  ALIGNED_TOLERANCE_RAD,
  CLAIMS,
  DEFAULT_STATE,
  derive,
  parse,
  serialize,
  withPreset,
  type BetweenPreset,
  type State,
} from '../../src/pages/axis-angle/state';
import { formatMagnitude } from '../../src/i18n';
import type { Vec3 } from '../../src/math';

const DEG = Math.PI / 180;
const V = (v: Vec3) => new THREE.Vector3(...v);
const between = (u1: Vec3, u2: Vec3, twistDeg = 0): State => ({ ...DEFAULT_STATE, u1, u2, twistDeg, view: 'between' });
const fromUrl = (query: string) => parse(new URLSearchParams(query)).state;

/** The angle between u1 and u2 as given, by this file's own lines: atan2(‖u1 × u2‖, u1 · u2) (no steep arccos). */
const angleBetween = (u1: Vec3, u2: Vec3) => Math.atan2(V(u1).cross(V(u2)).length(), V(u1).dot(V(u2)));

/**
 * The angle φ ∈ [0, π] of R(u2, ψ) Q, with Q a smallest rotation u1 → u2 of this file's own: about u1 × u2
 * by their angle (about a perpendicular to u1 when u1 × u2 = 0); the product by three.js. (three's
 * setFromUnitVectors takes vectors 10⁻⁶ from opposite as opposite, so it is not the oracle here.)
 */
function threeTurnRad(u1: Vec3, u2: Vec3, twistDeg: number): number {
  const a = V(u1).normalize(),
    b = V(u2).normalize();
  const cross = V(u1).cross(V(u2));
  const axis =
    cross.length() > 0
      ? cross.normalize()
      : new THREE.Vector3(1, 0, 0).cross(a).length() > 0.5
        ? new THREE.Vector3(1, 0, 0).cross(a).normalize()
        : new THREE.Vector3(0, 1, 0).cross(a).normalize();
  const smallest = new THREE.Quaternion().setFromAxisAngle(axis, angleBetween(u1, u2));
  const q = new THREE.Quaternion().setFromAxisAngle(b, twistDeg * DEG).multiply(smallest);
  return 2 * Math.atan2(Math.hypot(q.x, q.y, q.z), Math.abs(q.w));
}
const TWISTS_DEG = [-180, -135, -90, -30, -1, 0, 1, 30, 90, 135, 180];

describe('axis-angle claims: the table', () => {
  it('lists every predicate with its tolerance, each sentence once', () => {
    const keys = CLAIMS.flatMap((c) => c.messages);
    expect(new Set(keys).size).toBe(keys.length);
    for (const c of CLAIMS) expect(c.tolerance.length).toBeGreaterThan(5);
    expect(keys).toEqual(
      expect.arrayContaining([
        'axis-angle.twistWhy',
        'axis-angle.twistWhyOpposite',
        'axis-angle.twistWhyEqual',
        'axis-angle.caseOpposite',
      ]),
    );
  });
});

describe('axis-angle claims: what ψ does (item 7)', () => {
  it('opposite vectors, u1 = (0, 0, 1), u2 = (0, 0, −2), ψ = 90°: every ψ gives a half turn, none is the smallest', () => {
    const s = fromUrl('u1=0,0,1&u2=0,0,-2&twist=90&view=between');
    const b = derive(s).between;
    expect(b.case).toBe('opposite');
    expect(b.twistEffect).toBe('allHalfTurns');
    for (const psi of TWISTS_DEG) {
      expect(threeTurnRad(s.u1, s.u2, psi)).toBeCloseTo(Math.PI, 12);
      expect(derive({ ...s, twistDeg: psi }).between.turnRad).toBeCloseTo(Math.PI, 12);
    }
  });
  it('parallel vectors, u1 = (0, 0, 1), u2 = (0, 0, 2): every ψ gives a turn of |ψ|, ψ = 0 (the identity) the smallest', () => {
    const s = between([0, 0, 1], [0, 0, 2]);
    expect(derive(s).between).toMatchObject({ case: 'equal', twistEffect: 'turnIsPsi' });
    for (const psi of TWISTS_DEG) {
      expect(threeTurnRad(s.u1, s.u2, psi)).toBeCloseTo(Math.abs(psi) * DEG, 12);
      expect(derive({ ...s, twistDeg: psi }).between.turnRad).toBeCloseTo(Math.abs(psi) * DEG, 12);
    }
  });
  it('parallel and opposite as typed decimals, (0.1, 0.2, 0.3) and ±(0.3, 0.6, 0.9): not "nearly", though not proportional in binary', () => {
    expect(derive(between([0.1, 0.2, 0.3], [0.3, 0.6, 0.9])).between.case).toBe('equal');
    expect(derive(between([0.1, 0.2, 0.3], [-0.3, -0.6, -0.9])).between.case).toBe('opposite');
    expect(derive(between([1, 2, 3], [3, 6, 9])).between.case).toBe('equal');
  });
  it('just each side of the tolerance: u2 = ∓u1 + δ p, δ = 10⁻¹³ is parallel (opposite), 10⁻¹¹ nearly so', () => {
    const u1: Vec3 = [0, 0, 1],
      p: Vec3 = [1, 0, 0];
    const at = (sign: number, delta: number) => derive(between(u1, [p[0] * delta, 0, sign])).between;
    expect(ALIGNED_TOLERANCE_RAD).toBeGreaterThan(1e-13);
    expect(ALIGNED_TOLERANCE_RAD).toBeLessThan(1e-11);
    expect(at(1, 1e-13)).toMatchObject({ case: 'equal', twistEffect: 'turnIsPsi' });
    expect(at(1, 1e-11)).toMatchObject({ case: 'nearlyParallel', twistEffect: 'smallestAtZero' });
    expect(at(-1, 1e-13)).toMatchObject({ case: 'opposite', twistEffect: 'allHalfTurns' });
    expect(at(-1, 1e-11)).toMatchObject({ case: 'nearlyOpposite', twistEffect: 'smallestAtZero' });
    // independently: at 10⁻¹¹ from opposite, ψ = 0 is still (by a hair) smaller than every other ψ
    const near0 = threeTurnRad(u1, [1e-11, 0, -1], 0);
    for (const psi of TWISTS_DEG.filter((x) => x !== 0))
      expect(threeTurnRad(u1, [1e-11, 0, -1], psi)).toBeGreaterThan(near0);
  });
  it('the nearly parallel and nearly opposite presets: ψ = 0 is the smallest, and gives θ itself (three.js)', () => {
    for (const preset of ['nearlyParallel', 'nearlyOpposite'] as const) {
      const s = withPreset(DEFAULT_STATE, preset);
      const b = derive(s).between;
      expect(b.twistEffect).toBe('smallestAtZero');
      expect(threeTurnRad(s.u1, s.u2, 0)).toBeCloseTo(angleBetween(s.u1, s.u2), 12);
      for (const psi of TWISTS_DEG.filter((x) => x !== 0))
        expect(threeTurnRad(s.u1, s.u2, psi)).toBeGreaterThan(threeTurnRad(s.u1, s.u2, 0));
    }
  });
  it('any u1, u2: the angle of R = R(u2, ψ) R(n, θ) is three.js’s, and the sentence chosen is true of it', () => {
    const dir = fc
      .tuple(
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
      )
      .filter((v) => Math.hypot(...v) > 1e-2) as fc.Arbitrary<Vec3>;
    // a family that reaches the boundaries: u2 = k u1 + δ p for k = ±1, δ from 0 to 10⁻²
    const kind = fc.constantFrom('any', 'parallel', 'opposite');
    const delta = fc.constantFrom(0, 1e-14, 1e-9, 1e-4, 1e-2);
    fc.assert(
      fc.property(dir, dir, kind, delta, fc.double({ min: -180, max: 180, noNaN: true }), (u1, w, k, d, psi) => {
        const p = V(w)
          .cross(V(u1))
          .normalize()
          .multiplyScalar(d * Math.hypot(...u1));
        const u2: Vec3 =
          k === 'any'
            ? w
            : (V(u1)
                .multiplyScalar(k === 'parallel' ? 2 : -2)
                .add(p)
                .toArray() as unknown as Vec3);
        if (V(w).cross(V(u1)).length() < 1e-3 * V(w).length() * V(u1).length()) return;
        const b = derive(between(u1, u2, psi)).between;
        const phi = threeTurnRad(u1, u2, psi),
          theta = angleBetween(u1, u2);
        expect(Math.abs(b.turnRad - phi)).toBeLessThan(1e-7);
        if (b.twistEffect === 'allHalfTurns') expect(phi).toBeCloseTo(Math.PI, 7);
        if (b.twistEffect === 'turnIsPsi') expect(phi).toBeCloseTo(Math.abs(psi) * DEG, 7);
        if (b.twistEffect === 'smallestAtZero') expect(phi).toBeGreaterThanOrEqual(threeTurnRad(u1, u2, 0) - 1e-12);
        // the case said: opposite and parallel only when three.js finds them so, "nearly" only when they are not exactly
        if (b.case === 'opposite') expect(Math.PI - theta).toBeLessThan(1e-7);
        if (b.case === 'equal') expect(theta).toBeLessThan(1e-7);
        if (k !== 'any' && d >= 1e-9) expect(['nearlyParallel', 'nearlyOpposite']).toContain(b.case);
      }),
      { numRuns: 400 },
    );
  });
});

describe('axis-angle claims: the other sentences', () => {
  it('a length near a displayed digit: "normalized" exactly when it does not read 1.000000 at the 7 digits shown', () => {
    for (const excess of [0, 1e-9, 4.9e-7, 5.1e-7, -4.9e-8, -5.1e-8, -4.9e-7, -5.1e-7, 1e-5, 3e-6]) {
      const axis: Vec3 = [0, 0, 1 + excess];
      const d = derive({ ...DEFAULT_STATE, axis });
      const shown = formatMagnitude(Math.hypot(...axis), 'en', 7);
      expect(d.n.normalized, `${excess}: ${shown}`).toBe(Number(shown) !== 1);
    }
    expect(derive({ ...DEFAULT_STATE, axis: [0, 0, 1 - 6e-8] }).n.normalized).toBe(true); // reads 0.9999999
    expect(derive({ ...DEFAULT_STATE, axis: [0, 0, 1 + 4.9e-7] }).n.normalized).toBe(false); // reads 1.000000
    // a 4-digit "unit" vector is not unit: it is said to be normalized (it was silently before)
    expect(derive({ ...DEFAULT_STATE, axis: [0.5774, 0.5774, 0.5774] }).n.normalized).toBe(true);
  });
  it('θ at 0, π and 2π (and a hair off): the identity and the half turn, as three.js’s matrices are', () => {
    const n = new THREE.Vector3(1, 2, 2).normalize();
    for (const [deg, expected] of [
      [0, 'identity'],
      [360, 'identity'],
      [-360, 'identity'],
      [180, 'halfTurn'],
      [-180, 'halfTurn'],
      [180 + 1e-10, 'halfTurn'],
      [180 + 1e-6, null],
      [1e-6, null],
      [90, null],
    ] as const) {
      const d = derive({ ...DEFAULT_STATE, axis: n.toArray() as unknown as Vec3, angleDeg: deg });
      expect(d.special, `${deg}`).toBe(expected);
      const m = new THREE.Matrix4().makeRotationAxis(n, deg * DEG).elements;
      const symmetric = Math.max(Math.abs(m[1]! - m[4]!), Math.abs(m[2]! - m[8]!), Math.abs(m[6]! - m[9]!));
      const identity = Math.max(Math.abs(m[0]! - 1), Math.abs(m[5]! - 1), Math.abs(m[10]! - 1), symmetric);
      if (expected === 'identity') expect(identity).toBeLessThan(1e-9);
      if (expected === 'halfTurn') expect(symmetric).toBeLessThan(1e-9);
      if (expected === null) expect(Math.min(identity, symmetric)).toBeGreaterThan(1e-9);
    }
  });
});

describe('axis-angle: links keep every digit (item 16)', () => {
  const bits = (s: State) => [...s.axis, s.angleDeg, ...s.v, ...s.u1, ...s.u2, s.twistDeg];
  it('the nearly parallel preset, θ = 1.000000000025539 × 10⁻⁶, reloads as the same state, bit for bit, with the same digits lost', () => {
    const s = withPreset(DEFAULT_STATE, 'nearlyParallel');
    const back = parse(serialize(s));
    expect(back.ignored).toEqual([]);
    bits(back.state).forEach((x, i) => expect(Object.is(x, bits(s)[i]), `${i}`).toBe(true));
    expect(back.state).toEqual(s);
    expect(derive(back.state).between.atan2Rad).toBe(1.000000000025539e-6);
    expect(derive(back.state).between.acosLost).toBe(derive(s).between.acosLost);
  });
  it('every preset, from any u1 and ψ: parse(serialize(s)) is s, bit for bit', () => {
    const component = fc.double({ min: -5, max: 5, noNaN: true });
    const presets: BetweenPreset[] = ['equal', 'opposite', 'nearlyOpposite', 'nearlyParallel'];
    fc.assert(
      fc.property(
        fc.tuple(component, component, component),
        fc.constantFrom(...presets),
        fc.double({ min: -180, max: 180, noNaN: true }),
        (u1, preset, psi) => {
          if (Math.hypot(...u1) < 1e-3) return;
          const s = { ...withPreset({ ...DEFAULT_STATE, u1: u1 as Vec3 }, preset), twistDeg: psi + 0 };
          const back = parse(serialize(s)).state;
          bits(back).forEach((x, i) => expect(Object.is(x, bits(s)[i])).toBe(true));
        },
      ),
      { numRuns: 300 },
    );
  });
});
