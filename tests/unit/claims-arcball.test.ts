/**
 * The ArcBall page's claims (state.ts CLAIMS) at their boundary states, each against the test's own
 * computation: the lecture's projection written out here, three.js for directions, angles and rotations.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import './helpers'; // the fixed fast-check seed (FC_SEED to explore others)
import * as THREE from 'three';
import {
  DEFAULT_STATE,
  DRIFT_SIZES,
  GESTURES,
  CLAIMS,
  GESTURE_STEPS,
  derive,
  gesturePath,
  projection,
  sphericalTurn,
  type State,
} from '../../src/pages/arcball/state';
import { messages } from '../../src/pages/arcball/messages';
import type { Vec2 } from '../../src/math';

/** The lecture's ProjectionArcBall, written out: (p, √(1 − d²)) inside d < 1/√2, (p, 1/(2d)) outside. */
const own = (p: Vec2) => {
  const d = Math.hypot(p[0], p[1]);
  const v = new THREE.Vector3(p[0], p[1], d < Math.SQRT1_2 ? Math.sqrt(1 - d * d) : 1 / (2 * d));
  return { d, v, unit: v.clone().normalize() };
};
const at = (p1: Vec2, p2: Vec2): State => ({ ...DEFAULT_STATE, p1, p2 });
const cursor = fc.tuple(
  fc.double({ min: -3, max: 3, noNaN: true }),
  fc.double({ min: -3, max: 3, noNaN: true }),
) as unknown as fc.Arbitrary<Vec2>;
const below = (x: number) => x - Number.EPSILON * x; // the double just under x (x near 1)
const above = (x: number) => x + Number.EPSILON * x;

/** The named boundary states: inside, on and outside 1/√2 (and just each side of it), the ball's edge, the centre, the corner. */
const NAMED: readonly (readonly [string, Vec2])[] = [
  ['the centre', [0, 0]],
  ['inside the boundary', [0.3, 0.2]],
  ['just inside 1/√2', [below(Math.SQRT1_2), 0]],
  ['on 1/√2', [Math.SQRT1_2, 0]],
  ['just outside 1/√2', [above(Math.SQRT1_2), 0]],
  ['on 1/√2 diagonally', [0.5, 0.5]],
  ['the ball’s edge', [0, 1]],
  ['the default p₂', DEFAULT_STATE.p2],
  ['outside', [1.2, -0.4]],
  ['the corner', [3, 3]],
];

describe('arcball claims: the table', () => {
  it('lists every conditional sentence with its tolerance, in keys both languages have', () => {
    for (const claim of CLAIMS) {
      expect(claim.tolerance.length).toBeGreaterThan(10);
      for (const key of claim.messages) expect(messages.en[key] ?? messages.fr[key], key).toBeDefined();
    }
  });
});

describe('arcball claims: the projection’s branch and length (item 3: on the hyperbola q is longer than 1, never shorter)', () => {
  it('the default page: ‖q₂‖ = 1.0247 > 1 on the hyperbola, ‖q₁‖ = 1 on the sphere; no sentence says shorter, in either language', () => {
    const d = derive(DEFAULT_STATE).between;
    expect(own(DEFAULT_STATE.p2).v.length()).toBeCloseTo(1.0247, 4);
    expect([d.q1.branch, d.q1.lengthVsOne, d.q2.branch, d.q2.lengthVsOne]).toEqual([
      'sphere',
      'one',
      'hyperbola',
      'longer',
    ]);
    for (const text of [messages.en['arcball.algorithmNote']!, messages.fr['arcball.algorithmNote']!]) {
      expect(text).not.toMatch(/shorter|plus courts?/);
      expect(text).toMatch(/longer than 1|plus long que 1/);
    }
  });
  for (const [name, p] of NAMED) {
    it(`${name}: branch by d < 1/√2, d shown on its side, ‖q‖ = 1 or more, shown more than 1 when it is`, () => {
      const { d, v } = own(p);
      const pr = projection(p);
      expect(pr.branch).toBe(d < Math.SQRT1_2 ? 'sphere' : 'hyperbola');
      expect(Number(pr.d.toFixed(pr.dDigits)) < Math.SQRT1_2).toBe(d < Math.SQRT1_2);
      const length = v.length();
      expect(length).toBeGreaterThan(1 - 1e-15);
      expect(pr.lengthVsOne).toBe(Math.abs(length - 1) <= 1e-12 ? 'one' : 'longer');
      if (pr.lengthVsOne === 'longer') expect(Number(pr.length.toFixed(pr.lengthDigits))).toBeGreaterThan(1);
      // on the hyperbola ‖q‖² = d² + 1/(4d²), which is 1 only at d = 1/√2
      if (d >= Math.SQRT1_2) expect(length ** 2).toBeCloseTo(d * d + 1 / (4 * d * d), 14);
    });
  }
  it('at 1/√2 exactly the two branches meet at length 1; just outside, ‖q‖ = √(d² + 1/(4d²)) ≈ 1 + 1.7 × 10⁻⁸ is longer, and shown with the decimals that say so', () => {
    expect(projection([Math.SQRT1_2, 0]).lengthVsOne).toBe('one');
    const near = projection([0.7072, 0]);
    expect(near.lengthVsOne).toBe('longer');
    expect(near.length - 1).toBeCloseTo(Math.sqrt(0.7072 ** 2 + 1 / (4 * 0.7072 ** 2)) - 1, 15);
    expect(near.length.toFixed(near.lengthDigits)).toBe('1.00000002');
  });
  it('random cursors: the same decisions as the test’s own projection', () => {
    fc.assert(
      fc.property(cursor, (p) => {
        const { d, v } = own(p);
        const pr = projection(p);
        expect(pr.branch).toBe(d < Math.SQRT1_2 ? 'sphere' : 'hyperbola');
        expect(pr.lengthVsOne).toBe(Math.abs(v.length() - 1) <= 1e-12 ? 'one' : 'longer');
        expect(v.length()).toBeGreaterThan(1 - 1e-15);
        if (pr.lengthVsOne === 'longer') expect(Number(pr.length.toFixed(pr.lengthDigits))).toBeGreaterThan(1);
        expect(Number(pr.d.toFixed(pr.dDigits)) < Math.SQRT1_2).toBe(d < Math.SQRT1_2);
      }),
      { numRuns: 500 },
    );
  });
});

describe('arcball claims: R and its axis', () => {
  const cases: readonly (readonly [string, Vec2, Vec2])[] = [
    ['p₁ = p₂', [0.3, 0.2], [0.3, 0.2]],
    ['p₁ = p₂ on the hyperbola', [1.5, -1], [1.5, -1]],
    ['p₁ and p₂ one rounding apart', [0.3, 0.2], [0.3, 0.2 + 2 ** -54]],
    ['p₁ and p₂ 10⁻⁷ apart', [0.3, 0.2], [0.3, 0.2000001]],
    ['opposite points inside', [0.3, 0.2], [-0.3, -0.2]],
    ['opposite points far out', [3, 0], [-3, 0]],
    ['opposite points across 1/√2', [Math.SQRT1_2, 0], [-Math.SQRT1_2, 0]],
    ['the centre to the edge', [0, 0], [1, 0]],
    ['the default', DEFAULT_STATE.p1, DEFAULT_STATE.p2],
  ];
  for (const [name, p1, p2] of cases) {
    it(`${name}: "R is the identity" exactly when ‖q̂₁ × q̂₂‖ ≤ 10⁻⁹, else R's angle and axis`, () => {
      const b = derive(at(p1, p2)).between;
      const [u1, u2] = [own(p1).unit, own(p2).unit];
      const cross = u1.clone().cross(u2);
      expect(b.axis === null).toBe(cross.length() <= 1e-9);
      expect(b.angleRad).toBeCloseTo(u1.angleTo(u2), 9);
      if (b.axis) {
        const R = new THREE.Quaternion().setFromUnitVectors(u1, u2);
        const axis = new THREE.Vector3(R.x, R.y, R.z).normalize();
        expect(axis.distanceTo(new THREE.Vector3(...b.axis))).toBeLessThan(1e-6);
      } else expect(u1.angleTo(u2)).toBeLessThan(1e-9);
    });
  }
  it('random pairs: the axis shown exactly when the test’s own cross product is past the tolerance', () => {
    fc.assert(
      fc.property(cursor, cursor, (p1, p2) => {
        const b = derive(at(p1, p2)).between;
        const cross = own(p1).unit.cross(own(p2).unit).length();
        expect(b.axis === null).toBe(cross <= 1e-9);
      }),
      { numRuns: 300 },
    );
  });
});

describe('arcball claims: the drift', () => {
  /** The trackball along a path, the test's own: each move turns by the rotation between its two projections (three.js). */
  const ownDrift = (path: readonly Vec2[]) => {
    const q = new THREE.Quaternion();
    for (let i = 1; i < path.length; i++)
      q.premultiply(new THREE.Quaternion().setFromUnitVectors(own(path[i - 1]!).unit, own(path[i]!).unit));
    return 2 * Math.acos(Math.min(1, Math.abs(q.w)));
  };
  for (const gesture of GESTURES) {
    it(`${gesture}: "larger loops, larger drift" decided by the drifts at each size, as the test recomputes them; the spherical camera comes back (no axis)`, () => {
      const g = derive({ ...DEFAULT_STATE, gesture }).gesture;
      const drifts = DRIFT_SIZES.map((s) => ownDrift(gesturePath(gesture, s)));
      g.bySize.forEach((s, i) => expect(s.angleRad).toBeCloseTo(drifts[i]!, 9));
      expect(g.bySizeGrows).toBe(drifts.every((x, i) => i === 0 || x > drifts[i - 1]!));
      expect(g.bySizeGrows).toBe(true);
      expect(g.spherical.axis).toBeNull();
      expect(g.spherical.angleRad).toBeLessThan(1e-15);
      expect(g.trackball.axis).not.toBeNull();
    });
  }
  it('at t = 0 nothing has turned yet: no axis, "no rotation"', () => {
    const g = derive({ ...DEFAULT_STATE, t: 0 }).gesture;
    expect([g.trackballNow.axis, g.sphericalNow.axis]).toEqual([null, null]);
  });
  it('the spherical camera has no roll: the screen’s y, turned by it, keeps x = 0, wherever the cursor is (three.js applies the turn)', () => {
    fc.assert(
      fc.property(cursor, cursor, (from, to) => {
        const q = sphericalTurn(from, to).turn;
        const y = new THREE.Vector3(0, 1, 0).applyQuaternion(new THREE.Quaternion(q[0], q[1], q[2], q[3]));
        expect(Math.abs(y.x)).toBeLessThan(1e-15);
      }),
      { numRuns: 300 },
    );
  });
  it('the invariance check with p₁ = p₂: both starts undergo no rotation', () => {
    const inv = derive(at([0.2, 0.1], [0.2, 0.1])).invariance;
    expect(inv.residuals.map((r) => r.axis)).toEqual([null, null]);
  });
});

describe('arcball claims: q unit or not', () => {
  it('‖q‖ within 10⁻⁶ of 1 is unit (no sentence), past it the sentence names ‖q‖', () => {
    for (const [q, unit] of [
      [[0, 0, 0, 1 + 0.9e-6], true],
      [[0, 0, 0, 1 + 1.1e-6], false],
      [[0, 0, 0, 2], false],
      [[0.6, 0, 0, 0.8], true],
    ] as const) {
      expect(derive({ ...DEFAULT_STATE, q }).qNorm === 1).toBe(unit);
    }
  });
});

describe('arcball claims: Shoemake’s mode', () => {
  /** Shoemake's turn from the press to the cursor, the test's own: twice the arc û_press → û, by three.js. */
  // atan2(‖a × b‖, a · b): three.js's angleTo (an arccos) keeps only half the digits of a tiny angle
  const ownArc = (a: THREE.Vector3, b: THREE.Vector3) =>
    Math.atan2(new THREE.Vector3().crossVectors(a, b).length(), a.dot(b));
  const ownShoemake = (from: Vec2, to: Vec2) => {
    const [a, b] = [own(from).unit, own(to).unit];
    const axis = new THREE.Vector3().crossVectors(a, b);
    return axis.length() === 0
      ? new THREE.Quaternion()
      : new THREE.Quaternion().setFromAxisAngle(axis.normalize(), 2 * ownArc(a, b));
  };
  for (const gesture of GESTURES) {
    it(`${gesture}: "comes back exactly" decided by the residual at the end (≤ 10⁻⁹ rad), as the test recomputes it from the press`, () => {
      for (const size of [0.1, 0.6, 0.9]) {
        const state: State = { ...DEFAULT_STATE, mode: 'shoemake', gesture, size, t: 1 };
        const g = derive(state).gesture;
        const path = gesturePath(gesture, size);
        const left = 2 * Math.acos(Math.min(1, Math.abs(ownShoemake(path[0]!, path.at(-1)!).w)));
        expect(g.shoemakeBack).toBe(left <= 1e-9);
        expect(g.shoemakeBack).toBe(true);
        // halfway the object is turned, and the residual says so (an axis): the predicate is not a constant
        const half = derive({ ...state, t: 0.5 }).gesture.shoemakeNow;
        const halfOwn = 2 * Math.acos(Math.min(1, Math.abs(ownShoemake(path[0]!, path[GESTURE_STEPS / 2]!).w)));
        expect(half.angleRad).toBeCloseTo(halfOwn, 9);
        expect(half.axis === null).toBe(halfOwn <= 1e-9);
      }
    });
  }
  /** Which of Shoemake's sentences is true, by the test's own projection: no axis, a half turn (arc 90°), past it, or below. */
  const ownCase = (p1: Vec2, p2: Vec2) => {
    const [a, b] = [own(p1).unit, own(p2).unit];
    if (new THREE.Vector3().crossVectors(a, b).length() <= 1e-9) return 'none';
    const arc = ownArc(a, b);
    return Math.abs(arc - Math.PI / 2) <= 1e-9 ? 'halfTurn' : arc > Math.PI / 2 ? 'pastHalfTurn' : 'double';
  };
  const NAMED_DRAGS: readonly (readonly [string, Vec2, Vec2, string])[] = [
    ['the default p₁, p₂', DEFAULT_STATE.p1, DEFAULT_STATE.p2, 'double'],
    ['the same point (no axis: no arc, no turn)', [0.2, 0.1], [0.2, 0.1], 'none'],
    ['the centre, twice (no axis)', [0, 0], [0, 0], 'none'],
    ['a tiny drag', [0.2, 0.1], [0.2 + 1e-7, 0.1], 'double'],
    ['across the seam, a half turn (arc 90°)', [-Math.SQRT1_2, 0], [Math.SQRT1_2, 0], 'halfTurn'],
    ['a hair past it, within 10⁻⁹ rad: a half turn', [-Math.SQRT1_2, 0], [Math.SQRT1_2 + 1e-12, 0], 'halfTurn'],
    ['just short of the arc 90° (10⁻⁶): below a half turn', [-Math.SQRT1_2, 0], [Math.SQRT1_2 - 1e-6, 0], 'double'],
    ['just past the arc 90° (10⁻⁶): past a half turn', [-Math.SQRT1_2, 0], [Math.SQRT1_2 + 1e-6, 0], 'pastHalfTurn'],
    ['far on the hyperbola, a turn past 180°', [-3, 0], [3, 0], 'pastHalfTurn'],
  ];
  for (const [name, p1, p2, expected] of NAMED_DRAGS) {
    it(`${name}: Shoemake's sentence is "${expected}", decided by the axis, |turn − 2 arc| and |arc − 90°|, against three.js`, () => {
      const b = derive(at(p1, p2)).between;
      const arc = ownArc(own(p1).unit, own(p2).unit);
      expect(b.angleRad).toBeCloseTo(arc, 9);
      const s = ownShoemake(p1, p2);
      const turn = 2 * Math.atan2(Math.hypot(s.x, s.y, s.z), s.w); // in [0, 2π], as the page's
      expect(b.turnRad).toBeCloseTo(turn, 9);
      expect(b.turnIsDouble).toBe(Math.abs(b.turnRad - 2 * b.angleRad) <= 1e-9);
      expect(b.turnIsDouble).toBe(true);
      expect(ownCase(p1, p2)).toBe(expected);
      expect(b.shoemakeCase).toBe(expected);
      if (expected === 'pastHalfTurn') expect(s.w).toBeLessThan(0);
    });
  }
  it('Shoemake’s sentence follows its case on random drags', () => {
    fc.assert(
      fc.property(cursor, cursor, (p1, p2) => {
        const b = derive(at(p1, p2)).between;
        expect(b.shoemakeCase).toBe(ownCase(p1, p2));
      }),
      { numRuns: 2000 },
    );
  });
  it('the two sentences of each claim exist in both languages, and the doubled one names both numbers', () => {
    for (const lang of ['en', 'fr'] as const) {
      for (const key of ['arcball.shoemakeDouble', 'arcball.shoemakeHalfTurn', 'arcball.shoemakePastHalfTurn'] as const)
        expect(messages[lang][key]).toMatch(/\{turn\} = 2 × \{arc\}/);
      // no axis: neither a turn nor an axis n is said
      expect(messages[lang]['arcball.shoemakeNone']).not.toMatch(/\{turn\}|\{arc\}| n\b|2 ×/);
      expect(messages[lang]['arcball.shoemakeNotBack']).toMatch(/\{angle\}/);
    }
  });
});
