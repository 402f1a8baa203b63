/**
 * The interpolation page's claims (CLAIMS in its state.ts) driven through their boundary states — t = 0
 * and 1, q1 · q2 just each side of 0, opposite and identical keys, the matrix lerp through det = 0,
 * angles beyond ±180° and beyond the middle angle's range — and each checked against an independent
 * computation: three.js (Quaternion.slerp, setFromEuler) or a few lines of this file, never the page's helpers.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { CLAIMS, JUMP_DEG, METHODS, derive, parse, serialize, type State } from '../../src/pages/interpolation/state';
import { euler, type EulerConvention, type Quat } from '../../src/math';
import './helpers'; // the fixed fast-check seed (FC_SEED to explore others)

type Q = readonly [number, number, number, number];
const DEG = Math.PI / 180;

// ---- the test's own quaternions (x, y, z, w), from the contract: 'XYZ' is Rx Ry Rz, 'xyz' is Rz Ry Rx ----
const mul = (a: Q, b: Q): Q => [
  a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
  a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
  a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
  a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
];
const about = (letter: string, deg: number): Q => {
  const q = [0, 0, 0, Math.cos((deg * DEG) / 2)];
  q['xyz'.indexOf(letter.toLowerCase())] = Math.sin((deg * DEG) / 2);
  return q as unknown as Q;
};
function ownQuat(deg: readonly number[], convention: string): Q {
  const [a, b, c] = [0, 1, 2].map((i) => about(convention[i]!, deg[i]!));
  return convention === convention.toUpperCase() ? mul(mul(a!, b!), c!) : mul(mul(c!, b!), a!);
}
const dot4 = (a: Q, b: Q) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
/** The angle between two rotations, degrees (q ≡ −q), from the chords: every digit kept near 0 and 180°. */
const turnDeg = (a: Q, b: Q) => {
  const d = Math.hypot(...a.map((x, i) => x - b[i]!)),
    s = Math.hypot(...a.map((x, i) => x + b[i]!));
  return (4 * Math.atan2(Math.min(d, s), Math.max(d, s))) / DEG;
};
/**
 * SLERP along the great circle from a through b, either way round (three.js's slerp takes the short way
 * only): cos(tΩ) a + sin(tΩ) p, p the unit quaternion ⟂ a towards b (the lecture's weights, rearranged).
 */
function ownSlerp(a: Q, b: Q, t: number): Q {
  const c = dot4(a, b);
  const omega = 2 * Math.atan2(Math.hypot(...a.map((x, i) => x - b[i]!)), Math.hypot(...a.map((x, i) => x + b[i]!))); // not acos: every digit near 0
  const r = b.map((x, i) => x - c * a[i]!);
  const n = Math.hypot(...r);
  if (n === 0) return a;
  return a.map((x, i) => Math.cos(t * omega) * x + Math.sin(t * omega) * (r[i]! / n)) as unknown as Q;
}
/** A rotation matrix (rows) of a unit quaternion. */
function ownMatrix([x, y, z, w]: Q): number[][] {
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
  ];
}
const lerpRows = (a: number[][], b: number[][], t: number) =>
  a.map((row, r) => row.map((x, c) => (1 - t) * x + t * b[r]![c]!));
const det3 = (m: number[][]) =>
  m[0]![0]! * (m[1]![1]! * m[2]![2]! - m[1]![2]! * m[2]![1]!) -
  m[0]![1]! * (m[1]![0]! * m[2]![2]! - m[1]![2]! * m[2]![0]!) +
  m[0]![2]! * (m[1]![0]! * m[2]![1]! - m[1]![1]! * m[2]![0]!);
const orthogonalityError = (m: number[][]) => {
  let e = 0;
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++)
      e = Math.max(e, Math.abs(m.reduce((s, row) => s + row[i]! * row[j]!, 0) - (i === j ? 1 : 0)));
  return e;
};
/** The sliders' ranges, from the contract: α, γ within ±180°, β within ±90° (Tait-Bryan) or [0°, 180°] (proper Euler). */
const inSliderRanges = (deg: readonly number[], convention: string) => {
  const proper = convention[0]!.toLowerCase() === convention[2]!.toLowerCase();
  const [lo, hi] = proper ? [0, 180] : [-90, 90];
  return Math.abs(deg[0]!) <= 180 && Math.abs(deg[2]!) <= 180 && deg[1]! >= lo && deg[1]! <= hi;
};

const state = (query: string): State => {
  const parsed = parse(new URLSearchParams(query));
  expect(parsed.ignored, query).toEqual([]);
  return parsed.state;
};

/** Every claim of the page at one state, checked against the test's own numbers. */
function checkClaims(s: State): void {
  const d = derive(s);
  const label = serialize(s).toString();
  const q1 = ownQuat(s.fromDeg, s.convention),
    q2 = ownQuat(s.toDeg, s.convention);
  // the ends are the typed angles' quaternions, sign included (the sign decides the long way)
  expect(Math.max(...q1.map((x, i) => Math.abs(x - d.ends.q1[i]!))), label).toBeLessThanOrEqual(1e-12);
  expect(Math.max(...q2.map((x, i) => Math.abs(x - d.ends.q2[i]!))), label).toBeLessThanOrEqual(1e-12);
  const dot = dot4(q1, q2);
  const thetaDeg = turnDeg(q1, q2);
  // ends.shortAlready: 'q1 · q2 ≥ 0 … already the short way' / 'q1 · q2 < 0: the two ways round'
  if (Math.abs(dot) > 1e-12) expect(d.ends.shortAlready, label).toBe(dot > 0);
  expect(Math.abs(d.ends.thetaDeg - thetaDeg), label).toBeLessThanOrEqual(1e-7);
  // ends.way: which way LERP and SLERP go, and SLERP's whole turn says it (θ, or 360° − θ)
  const way = d.ends.shortAlready ? null : s.shortest ? 'short' : 'long';
  expect(d.ends.way, label).toBe(way);
  const slerpTurn = way === 'long' ? 360 - thetaDeg : thetaDeg;
  expect(Math.abs(d.curves.totalTurnDeg.slerp - slerpTurn), label).toBeLessThanOrEqual(1e-6);
  // at t: SLERP is the lecture's formula with the q2 used, and three.js's when short (its slerp is good to ~10⁻⁵° only)
  const q2Used = way === 'short' ? (q2.map((x) => -x) as unknown as Q) : q2;
  const expected = ownSlerp(q1, q2Used, s.t);
  expect(turnDeg(expected, d.at.q.slerp!), label).toBeLessThanOrEqual(1e-6);
  if (way !== 'long')
    expect(
      turnDeg(
        new THREE.Quaternion(...q1).slerp(new THREE.Quaternion(...q2Used), s.t).toArray() as unknown as Q,
        d.at.q.slerp!,
      ),
      label,
    ).toBeLessThanOrEqual(1e-4);
  // ends.omegaZero: 'Ω = 0: both ends are the same'
  if (d.ends.omegaZero) expect(Math.max(...q1.map((x, i) => Math.abs(x - q2[i]!))), label).toBe(0);
  // at.isRotation: M(t) = (1 − t) R1 + t R2, its det and orthogonality recomputed here
  const M = lerpRows(ownMatrix(q1), ownMatrix(q2), s.t);
  const det = det3(M),
    err = orthogonalityError(M);
  if (err > 1e-8 || Math.abs(det - 1) > 1e-8) expect(d.at.isRotation, label).toBe(false);
  if (err < 1e-10 && Math.abs(det - 1) < 1e-10) expect(d.at.isRotation, label).toBe(true);
  // 'undefined' for the matrix lerp: where det M(t) is 0 (to rounding)
  if (det > 1e-8) expect(d.at.q.matrix, label).not.toBeNull();
  if (det < 1e-10) expect(d.at.q.matrix, label).toBeNull();
  // at.manifoldIs: 'It is SLERP' only where R1 exp(t log R1ᵀR2) is the SLERP shown; 'θ = 180°' only there
  const slerpRows = ownMatrix(expected);
  const manifoldOff = Math.max(...d.at.manifold.map((x, i) => Math.abs(x - slerpRows[Math.floor(i / 3)]![i % 3]!)));
  if (d.at.manifoldIs === 'same') expect(manifoldOff, label).toBeLessThanOrEqual(1e-7);
  if (d.at.manifoldIs === 'halfTurn') expect(Math.abs(thetaDeg - 180), label).toBeLessThanOrEqual(1e-6);
  expect(d.at.manifoldIs === 'long', label).toBe(way === 'long');
  // the Euler lerp interpolates the angles as typed
  const eulerDeg = s.fromDeg.map((a, i) => (1 - s.t) * a + s.t * s.toDeg[i]!);
  expect(Math.max(...eulerDeg.map((x, i) => Math.abs(x - d.at.eulerDeg[i]!))), label).toBeLessThanOrEqual(1e-9);
  expect(turnDeg(ownQuat(eulerDeg, s.convention), d.at.q.euler!), label).toBeLessThanOrEqual(1e-6);
  // 'Angle from R1' of each method, recomputed from its rotation
  for (const m of METHODS) {
    const q = d.at.q[m];
    expect(d.at.angleDeg[m] === null, `${label} ${m}`).toBe(q === null);
    if (q !== null)
      expect(Math.abs(d.at.angleDeg[m]! - turnDeg(q1, q as unknown as Q)), `${label} ${m}`).toBeLessThanOrEqual(1e-6);
  }
  // 'Turn in all': every path goes from R1 to R2, so it turns at least θ (the matrix lerp's jump included)
  for (const m of METHODS) expect(d.curves.totalTurnDeg[m], `${label} ${m}`).toBeGreaterThanOrEqual(thetaDeg - 1e-6);
  // ends.canonicalDeg: shown beside exactly when the typed angles are outside the sliders' ranges, the same orientation
  for (const [end, typed, q] of [
    ['from', s.fromDeg, q1],
    ['to', s.toDeg, q2],
  ] as const) {
    const canonical = d.ends.canonicalDeg[end];
    expect(canonical === null, `${label} ${end}`).toBe(inSliderRanges(typed, s.convention));
    if (canonical !== null) {
      expect(
        inSliderRanges(
          canonical.map((x) => Math.round(x * 1e9) / 1e9),
          s.convention,
        ),
        `${label} ${end}`,
      ).toBe(true);
      expect(turnDeg(ownQuat(canonical, s.convention), q), `${label} ${end}`).toBeLessThanOrEqual(1e-6);
    }
  }
}

describe('interpolation claims: the table', () => {
  it('names every predicate with its tolerance, and each message once', () => {
    const keys = CLAIMS.flatMap((c) => c.messages);
    expect(new Set(keys).size).toBe(keys.length);
    for (const c of CLAIMS) expect(c.tolerance.length, c.predicate).toBeGreaterThan(0);
  });
});

describe('interpolation claims at their boundary states', () => {
  it('the issue’s states (item 1): angles beyond ±180° and the middle range kept as typed, their canonical form beside', () => {
    for (const query of [
      'conv=ZYX&from=10,80,-30&to=-170,95,60',
      'from=0,100,0&to=400,0,0',
      'conv=zxz&from=0,-30,0&to=720,200,-400&t=0.3',
    ]) {
      const s = state(query);
      expect(serialize(s).toString(), query).toContain(
        query
          .split('&')
          .filter((p) => !p.startsWith('conv'))
          .map((p) => p.replace(/,/g, '%2C'))
          .join('&'),
      );
      checkClaims(s);
    }
  });

  it('q2’s sign follows the typed angles: to = (0, 0, 250) is the long way unchecked (item 1; before, 250° was read as −110° and nothing changed)', () => {
    const s = state('conv=ZYX&from=0,0,0&to=0,0,250&shortest=0');
    const d = derive(s);
    expect(d.ends.q2[3]).toBeCloseTo(Math.cos(125 * DEG), 15); // w < 0
    expect(d.ends.way).toBe('long');
    expect(d.curves.totalTurnDeg.slerp).toBeCloseTo(250, 6);
    expect(d.curves.totalTurnDeg.euler).toBeCloseTo(250, 6);
    expect(derive({ ...s, shortest: true }).curves.totalTurnDeg.slerp).toBeCloseTo(110, 6);
    checkClaims(s);
    checkClaims({ ...s, shortest: true });
  });

  it('the matrix lerp through det = 0 (a 180° pair, zxz): its turn in all is the 180° jump at t = ½ (item 10; it said 0.0°)', () => {
    const s = state('conv=zxz&from=40,0,-10&to=90,180,45&t=0.25');
    const d = derive(s);
    const q1 = ownQuat(s.fromDeg, s.convention),
      q2 = ownQuat(s.toDeg, s.convention);
    expect(turnDeg(q1, q2)).toBeCloseTo(180, 9);
    // its polar rotation is R1 before t = ½ and R2 after: the whole turn is one jump
    expect(turnDeg(d.at.q.matrix as unknown as Q, q1)).toBeLessThanOrEqual(1e-6);
    expect(turnDeg(derive({ ...s, t: 0.75 }).at.q.matrix as unknown as Q, q2)).toBeLessThanOrEqual(1e-6);
    expect(derive({ ...s, t: 0.5 }).at.q.matrix).toBeNull();
    expect(d.curves.totalTurnDeg.matrix).toBeCloseTo(180, 6);
    expect(d.curves.jump.matrix).toEqual({
      fromT: 0.49,
      toT: 0.51,
      turnDeg: expect.closeTo(180, 6) as unknown as number,
    });
    for (const m of ['euler', 'lerp', 'slerp'] as const) expect(d.curves.jump[m], m).toBeNull();
    for (const t of [0, 0.25, 0.49, 0.5, 0.51, 1]) checkClaims({ ...s, t });
  });

  it('a jump is said only across undefined samples, and only when it turns (a 179.99° pair turns fast but has no gap)', () => {
    const near = derive(state('from=0,0,0&to=179.99,0,0'));
    expect(near.curves.jump.matrix).toBeNull();
    expect(near.curves.totalTurnDeg.matrix).toBeGreaterThan(179.99 - 1e-6);
    for (const q of ['from=0,0,0&to=180,0,0', 'from=10,20,30&to=10,20,30']) {
      const d = derive(state(q));
      for (const m of METHODS)
        if (d.curves.jump[m]) expect(d.curves.jump[m]!.turnDeg, `${q} ${m}`).toBeGreaterThan(JUMP_DEG);
    }
  });

  it('q1 · q2 just each side of 0 (θ = 180° ∓ 10⁻⁶°): one way or two, checked and not', () => {
    for (const toDeg of [180 - 1e-6, 180, 180 + 1e-6]) {
      for (const shortest of [true, false]) {
        for (const t of [0, 0.5, 1])
          checkClaims({ convention: 'XYZ', fromDeg: [0, 0, 0], toDeg: [toDeg, 0, 0], t, shortest });
      }
    }
    const below = derive({ convention: 'XYZ', fromDeg: [0, 0, 0], toDeg: [180 - 1e-6, 0, 0], t: 0.5, shortest: false });
    const above = derive({ convention: 'XYZ', fromDeg: [0, 0, 0], toDeg: [180 + 1e-6, 0, 0], t: 0.5, shortest: false });
    expect(below.ends.shortAlready).toBe(true);
    expect(above.ends.shortAlready).toBe(false);
    expect(above.ends.way).toBe('long');
  });

  it('opposite keys (the preset, the long way) and nearly opposite; identical keys (Ω = 0)', () => {
    for (const t of [0, 0.25, 0.5, 0.75, 1]) {
      checkClaims({ convention: 'XYZ', fromDeg: [179, 30, 20], toDeg: [-179, 30, 20], t, shortest: false });
      checkClaims({ convention: 'XYZ', fromDeg: [179, 30, 20], toDeg: [-179, 30, 20], t, shortest: true });
      checkClaims({ convention: 'XYZ', fromDeg: [30, 40, 50], toDeg: [30, 40, 50], t, shortest: true });
      checkClaims({ convention: 'XYZ', fromDeg: [30, 40, 50], toDeg: [30, 40, 50 + 1e-7], t, shortest: true });
      checkClaims({ convention: 'XYZ', fromDeg: [0, 0, 0], toDeg: [360, 0, 0], t, shortest: false }); // q2 = −q1: the same rotation, a whole turn the long way
    }
    const same = derive({ convention: 'XYZ', fromDeg: [30, 40, 50], toDeg: [30, 40, 50], t: 0.5, shortest: true });
    expect(same.ends.omegaZero).toBe(true);
    expect(same.at.isRotation).toBe(true); // 'and all along when they are equal'
    expect(
      derive({ convention: 'XYZ', fromDeg: [30, 40, 50], toDeg: [30, 40, 50 + 1e-7], t: 0.5, shortest: true }).ends
        .omegaZero,
    ).toBe(false);
    const whole = derive({ convention: 'XYZ', fromDeg: [0, 0, 0], toDeg: [360, 0, 0], t: 0.5, shortest: false });
    expect(whole.ends.way).toBe('long');
    expect(whole.curves.totalTurnDeg.slerp).toBeCloseTo(360, 6);
    expect(whole.curves.totalTurnDeg.euler).toBeCloseTo(360, 6);
  });

  it('the TeX caveat’s case (item 15): at shortest = 0 log’s θ is 2° while the SLERP shown turns 2Ω = 358°', () => {
    const d = derive(state('from=179,30,20&to=-179,30,20&shortest=0'));
    expect(d.at.manifoldIs).toBe('long');
    expect(d.ends.log.angle / DEG).toBeCloseTo(2, 9);
    expect((2 * d.ends.omegaRad) / DEG).toBeCloseTo(358, 9);
  });

  it('random states over all 24 conventions, angles up to ±400°, t at 0, 1 and between: every claim as recomputed', () => {
    const deg = fc.double({ min: -400, max: 400, noNaN: true });
    const tArb = fc.oneof(fc.constant(0), fc.constant(1), fc.constant(0.5), fc.double({ min: 0, max: 1, noNaN: true }));
    fc.assert(
      fc.property(
        fc.constantFrom(...euler.CONVENTIONS),
        fc.tuple(deg, deg, deg),
        fc.tuple(deg, deg, deg),
        tArb,
        fc.boolean(),
        (convention: EulerConvention, fromDeg, toDeg, t, shortest) => {
          checkClaims({ convention, fromDeg, toDeg, t, shortest });
        },
      ),
      { numRuns: 100 },
    );
  }, 60_000); // a derive samples 101 t's: 100 states take a second or two, more on a shared machine

  it('three.js agrees with the test’s own quaternions (intrinsic XYZ, ZYX)', () => {
    for (const order of ['XYZ', 'ZYX'] as const) {
      const deg = [30, -100, 250];
      const byAxis = [...'XYZ'].map((axis) => deg[order.indexOf(axis)]! * DEG) as [number, number, number]; // three.js takes the angles by axis
      const three = new THREE.Quaternion().setFromEuler(new THREE.Euler(...byAxis, order)).toArray() as unknown as Quat;
      expect(Math.max(...three.map((x, i) => Math.abs(x - ownQuat(deg, order)[i]!)))).toBeLessThanOrEqual(1e-15);
    }
  });
});

describe('interpolation: the angular speed at the digits shown', () => {
  // M(t) = (1 − t) I + t Rz(θ) turns by φ(t) = atan2(t sin θ, 1 − t + t cos θ): at t = ½, φ′ = 2 sin θ / (1 + cos θ) rad per t
  it.each([90, 150, 179, 179.9])(
    'the matrix lerp to %s° about x, at t = ½, within 0.05 °/t of the closed form',
    (deg) => {
      const exactDeg = (2 * Math.sin(deg * DEG)) / (1 + Math.cos(deg * DEG)) / DEG;
      const shown = derive(state(`conv=XYZ&from=0,0,0&to=${deg},0,0&t=0.5`)).at.speedDeg.matrix!;
      expect(Math.abs(shown - exactDeg)).toBeLessThan(0.05); // the table shows 1 decimal (131312.2 °/t at 179.9°)
    },
  );
});
