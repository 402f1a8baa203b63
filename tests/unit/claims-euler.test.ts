/**
 * The Euler page's claims (CLAIMS in src/pages/euler/state.ts) at their boundary states: β exactly at
 * the lock, 10⁻⁹° and 10⁻³° off, each side of the lock tolerance (10⁻⁹ rad), each side of the 10°
 * "near the lock" line, in all 24 conventions. Each sentence the derived value chooses is checked
 * against a computation of this test's own (three.js quaternions and Euler decompositions, a few lines
 * of trigonometry), never the page's helpers.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { CLAIMS, derive, parse, LOCK_TOLERANCE_RAD, NEAR_LOCK_DEG, TRY_DEG } from '../../src/pages/euler/state';
import { messages } from '../../src/pages/euler/messages';
import { euler, type EulerConvention } from '../../src/math';
import { apart as apartRad, AXIS, expectClaimsListed, isIntrinsic, letters, rotation } from './claims-euler-shared';

const DEG = Math.PI / 180;
const isProper = (c: string) => c[0]!.toLowerCase() === c[2]!.toLowerCase();
/** β's distance to its nearest lock, in degrees, by this test's own folding (exact near the lock: β − 90 is). */
function distanceDeg(c: string, betaDeg: number): number {
  const r = (((isProper(c) ? betaDeg : betaDeg - 90) % 180) + 180) % 180;
  return Math.min(r, 180 - r);
}
/** The pivots (world frame) of the three angles, by this test's own composition: each axis turned by the factors applied after it. */
function pivots(c: string, anglesDeg: readonly number[]): THREE.Vector3[] {
  const ls = letters(c);
  const order = isIntrinsic(c) ? [0, 1, 2] : [2, 1, 0]; // factors from left to right
  const out: THREE.Vector3[] = [];
  const prefix = new THREE.Quaternion();
  for (const i of order) {
    out[i] = AXIS[ls[i]!].clone().applyQuaternion(prefix);
    prefix.multiply(new THREE.Quaternion().setFromAxisAngle(AXIS[ls[i]!], anglesDeg[i]! * DEG));
  }
  return out;
}
const state = (c: EulerConvention, anglesDeg: readonly number[]) =>
  parse(new URLSearchParams({ conv: c, euler: anglesDeg.map(String).join(','), to: '-80,30,150', t: '0.5' })).state;
const locksOf = (c: string) => (isProper(c) ? [0, 180] : [90, -90]);
/** β at a lock, moved towards the inside of its range by `offsetDeg`. */
const near = (c: string, lockDeg: number, offsetDeg: number) =>
  lockDeg === 0 ? offsetDeg : lockDeg === 180 ? 180 - offsetDeg : lockDeg - Math.sign(lockDeg) * offsetDeg;

const TOLERANCE_DEG = LOCK_TOLERANCE_RAD / DEG;
/** Offsets from the lock (degrees), named: exactly at it, at rounding, each side of the tolerance, each side of 10°. */
const OFFSETS: readonly [string, number][] = [
  ['exactly at the lock', 0],
  ['10⁻¹² ° off', 1e-12],
  ['10⁻⁹ ° off', 1e-9],
  ['half the lock tolerance off', TOLERANCE_DEG / 2],
  ['twice the lock tolerance off', 2 * TOLERANCE_DEG],
  ['10⁻⁶ ° off', 1e-6],
  ['10⁻³ ° off', 1e-3],
  ['1° off', 1],
  ['just inside 10°', NEAR_LOCK_DEG - 1e-6],
  ['just past 10°', NEAR_LOCK_DEG + 1e-6],
  ['45° off', 45],
];
const outer = fc
  .integer({ min: -170, max: 170 })
  .chain((a) => fc.double({ min: -0.5, max: 0.5, noNaN: true }).map((f) => a + f));

describe('euler page: CLAIMS', () => {
  it('lists every sentence it names in both languages, each with a tolerance', () =>
    expectClaimsListed(CLAIMS, messages));
});

describe('euler page: lock, rank, distance, verdict against an independent computation', () => {
  for (const [name, offsetDeg] of OFFSETS) {
    it(`${name}: locked, rank, distance shown and the try verdict, in all 24 conventions at each lock`, () => {
      fc.assert(
        fc.property(fc.constantFrom(...euler.CONVENTIONS), fc.boolean(), outer, outer, (c, second, alpha, gamma) => {
          const lockDeg = locksOf(c)[second ? 1 : 0]!;
          const s = state(c, [alpha, near(c, lockDeg, offsetDeg), gamma]);
          const d = derive(s);
          const dist = distanceDeg(c, s.anglesDeg[1]);
          const locked = dist * DEG <= LOCK_TOLERANCE_RAD;
          expect(d.locked !== null, 'locked').toBe(locked);
          // rank: |det| of the pivots is sin(distance); rank 2 exactly when locked
          const [p0, p1, p2] = pivots(c, s.anglesDeg);
          const det = Math.abs(p0!.dot(p1!.clone().cross(p2!)));
          expect(Math.abs(det - Math.sin(dist * DEG))).toBeLessThan(1e-12);
          expect(d.rank < 3, 'rank').toBe(locked);
          expect(d.lostAxis.rates === null).toBe(locked);
          // the distance printed: 0 only when β is the lock to rounding; else the distance itself
          if (offsetDeg === 0) expect(d.distanceShownDeg).toBe(0);
          else expect(Math.abs(d.distanceShownDeg - dist)).toBeLessThanOrEqual(1e-12 * Math.max(1, dist));
          expect(d.lostAxis.verdict).toBe(locked ? 'locked' : dist < NEAR_LOCK_DEG ? 'near' : 'free');
        }),
        { numRuns: 60 },
      );
    });
  }

  it('at the lock: lectureSum when α + δ, γ − δ is the same rotation, lectureDifference when α + δ, γ + δ is; the combination shown rebuilds it', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...euler.CONVENTIONS),
        fc.boolean(),
        outer,
        outer,
        fc.double({ min: 5, max: 60, noNaN: true }),
        (c, second, alpha, gamma, delta) => {
          const beta = locksOf(c)[second ? 1 : 0]!;
          const d = derive(state(c, [alpha, beta, gamma]));
          const R = rotation(c, [alpha, beta, gamma]);
          const sumKept = apartRad(rotation(c, [alpha + delta, beta, gamma - delta]), R) < 1e-9;
          const differenceKept = apartRad(rotation(c, [alpha + delta, beta, gamma + delta]), R) < 1e-9;
          expect(sumKept !== differenceKept).toBe(true);
          expect(d.lock.sign > 0).toBe(sumKept);
          // the outer angle alone, at the combination shown, gives the same rotation
          const alone = isIntrinsic(c) ? [d.lock.combinationDeg, beta, 0] : [0, beta, d.lock.combinationDeg];
          expect(apartRad(rotation(c, alone), R)).toBeLessThan(1e-9);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('the slide note: only XYZ with β nearest to +90° is the lecture’s own example', () => {
    for (const c of euler.CONVENTIONS) {
      // angles as typed: β beyond the middle range has its own nearest lock (β = 181° is nearest 270° ≡ −90°)
      for (const beta of [-90, -30, 0, 30, 89.999, 90, 120, 179, 181, 450]) {
        const s = state(c, [10, beta, 20]);
        const locks = isProper(c) ? [-180, 0, 180, 360, 540] : [-90, 90, 270, 450];
        const nearest = locks.reduce((a, b) => (Math.abs(b - beta) <= Math.abs(a - beta) ? b : a)); // a tie (β = 0 in XYZ) goes up
        expect(derive(s).lock.isSlide).toBe(c === 'XYZ' && (nearest === 90 || nearest === 450));
      }
    }
  });

  it('away from the lock (≥ 10°) the first-order change is within 10 % of the exact one, by three.js’s own decomposition (Tait-Bryan)', () => {
    const threeOrders = euler.CONVENTIONS.filter((c) => !isProper(c));
    fc.assert(
      fc.property(
        fc.constantFrom(...threeOrders),
        fc.double({ min: NEAR_LOCK_DEG, max: 90, noNaN: true }),
        fc.boolean(),
        outer,
        outer,
        (c, dist, second, alpha, gamma) => {
          const beta = second ? -90 + dist : 90 - dist;
          const s = state(c, [alpha, beta, gamma]);
          const d = derive(s);
          expect(d.lostAxis.verdict).toBe('free');
          const n = new THREE.Vector3(...d.lostAxis.axis); // the direction asked about (its own claims are the page's tests)
          // exact: turn by TRY_DEG about n, decompose with three.js (intrinsic order; extrinsic = intrinsic reversed)
          const turned = new THREE.Quaternion().setFromAxisAngle(n, TRY_DEG * DEG).multiply(rotation(c, s.anglesDeg));
          const order = (isIntrinsic(c) ? c : [...c.toUpperCase()].reverse().join('')) as THREE.EulerOrder;
          const e = new THREE.Euler().setFromQuaternion(turned, order);
          const perAxis = { X: e.x, Y: e.y, Z: e.z };
          const intrinsicAngles = [...order].map((l) => perAxis[l as 'X' | 'Y' | 'Z'] / DEG);
          const after = isIntrinsic(c) ? intrinsicAngles : [...intrinsicAngles].reverse();
          const wrap = (x: number) => ((((x + 180) % 360) + 360) % 360) - 180;
          const exact = after.map((x, i) => wrap(x - s.anglesDeg[i]!));
          // first order: solve J r = n, J's columns the pivots, by three.js
          const [p0, p1, p2] = pivots(c, s.anglesDeg);
          const J = new THREE.Matrix3().set(p0!.x, p1!.x, p2!.x, p0!.y, p1!.y, p2!.y, p0!.z, p1!.z, p2!.z);
          const r = n.clone().applyMatrix3(J.invert());
          const linear = [r.x, r.y, r.z].map((x) => x * TRY_DEG);
          const size = Math.max(...linear.map(Math.abs));
          expect(Math.max(...linear.map((x, i) => Math.abs(x - exact[i]!)))).toBeLessThanOrEqual(0.1 * size);
        },
      ),
      { numRuns: 300 },
    );
  });
});
