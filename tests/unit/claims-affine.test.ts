/**
 * The affine page's claims (CLAIMS in its state.ts) at their boundary states, each checked against a
 * computation of this test's own: keys built as M = Ra · S · Rb (Ra, Rb rotations from three.js, S
 * diagonal), so that rank, sign, ties, R = Ra Rb and D = Rbᵀ S Rb are known by construction; the
 * iteration rerun here with three.js's inverse; dets of the naive lerp and of det D(t) computed here.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { mat4, type Mat3, type Mat4 } from '../../src/math';
import { CLAIMS, DEFAULT_STATE, derive, polarOf, type State } from '../../src/pages/affine/state';
import { messages } from '../../src/pages/affine/messages';
import { translator } from '../../src/i18n';
import './helpers'; // the fixed fast-check seed (FC_SEED to explore others)

// ---- a few lines of 3×3 algebra of the test's own (row-major arrays), and three.js for rotations
type M3 = number[];
const mul = (a: readonly number[], b: readonly number[]): M3 =>
  [0, 1, 2].flatMap((r) =>
    [0, 1, 2].map((c) => a[3 * r]! * b[c]! + a[3 * r + 1]! * b[3 + c]! + a[3 * r + 2]! * b[6 + c]!),
  );
const tr = (a: readonly number[]): M3 => [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => a[3 * c + r]!));
const det = (a: readonly number[]) =>
  new THREE.Matrix3()
    .set(...(a as [number, number, number, number, number, number, number, number, number]))
    .determinant();
const diag = (s: readonly number[]): M3 => [s[0]!, 0, 0, 0, s[1]!, 0, 0, 0, s[2]!];
const dist = (a: readonly number[], b: readonly number[]) => Math.max(...a.map((x, i) => Math.abs(x - b[i]!)));
const frob = (a: readonly number[], b: readonly number[]) => Math.hypot(...a.map((x, i) => x - b[i]!));
/** A rotation from three.js: about `axis` by `angle`. */
function rot(axis: readonly number[], angle: number): M3 {
  const e = new THREE.Matrix4().makeRotationAxis(new THREE.Vector3(...axis).normalize(), angle).elements; // column-major
  return [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
}
const key = (L: readonly number[], p: readonly number[] = [0, 0, 0]): Mat4 =>
  mat4.fromRows([
    [L[0]!, L[1]!, L[2]!, p[0]!],
    [L[3]!, L[4]!, L[5]!, p[1]!],
    [L[6]!, L[7]!, L[8]!, p[2]!],
    [0, 0, 0, 1],
  ]);
const RA = rot([1, 2, -0.5], 0.9),
  RB = rot([-0.3, 0.4, 1], 2.1);
/** M = Ra · diag(s) · Rb: its σ are |sᵢ|, det M = s₁s₂s₃, R = Ra Rb when the smallest |s| carries any minus sign. */
const built = (s: readonly number[], ra: M3 = RA, rb: M3 = RB) => mul(mul(ra, diag(s)), rb);

/** The lecture's iteration rerun here: three.js's inverse, every iterate until two agree to 1e-15 (at most 60). */
function iterate(M: readonly number[]): M3[] {
  const out: M3[] = [[...M]];
  for (let i = 0; i < 60; i++) {
    const r = out.at(-1)!;
    const inv = new THREE.Matrix3()
      .set(...(r as [number, number, number, number, number, number, number, number, number]))
      .invert().elements; // column-major: its transpose read row-major
    const next = r.map((x, j) => 0.5 * (x + inv[j]!));
    out.push(next);
    if (dist(next, r) <= 1e-15) break;
  }
  return out;
}

const en = translator('en', messages),
  fr = translator('fr', messages);

describe('affine CLAIMS: the table', () => {
  it('lists every predicate behind a conditional sentence, each with its tolerance, every message in both languages', () => {
    for (const c of CLAIMS) {
      expect(c.tolerance.length).toBeGreaterThan(10);
      for (const m of c.messages) {
        expect(en(m)).not.toBe(m);
        expect(fr(m)).not.toBe(m);
      }
    }
    const named = CLAIMS.map((c) => c.predicate).join(' ');
    for (const p of [
      'polar.rank',
      'polar.unique',
      'polar.tie',
      'polar.agrees',
      'polar.phases',
      'polar.converged',
      'keysPositive',
      'detPath',
      'stepsRise',
      'verdict',
      'flipped',
      'shortcutNear180',
    ])
      expect(named).toContain(p);
  });
});

describe('affine CLAIMS: is R unique? (item 8: rank 2 yes, rank ≤ 1 no)', () => {
  it('rank 3, det > 0: R = Ra Rb, unique, and mat3.polar agrees', () => {
    const p = polarOf(built([2, 1, 0.5]) as unknown as Mat3);
    expect(p).toMatchObject({ rank: 3, kind: 'positive', reading: 'positive', unique: true, agrees: true });
    expect(dist(p.R, mul(RA, RB))).toBeLessThanOrEqual(1e-12);
  });

  it('singular, rank 2 (a flat key): R is unique, the one built on v₁, v₂, v₁ × v₂; the old sentence said "no longer unique"', () => {
    for (const s of [
      [2, 1, 0],
      [1, 1e-6, 0],
      [3, 3, 0],
      [1, 1, -0],
    ]) {
      const M = built(s);
      const p = polarOf(M as unknown as Mat3);
      expect(p).toMatchObject({
        rank: 2,
        kind: 'singular',
        reading: 'rank2',
        unique: true,
        iterationStart: 'singular',
      });
      // the only rotation with R vᵢ = M vᵢ / σᵢ (i = 1, 2) and det 1 maps v₁ × v₂ to w₁ × w₂: Ra Rb here
      expect(dist(p.R, mul(RA, RB))).toBeLessThanOrEqual(1e-9);
      expect(dist(mul(p.R, p.D), M)).toBeLessThanOrEqual(1e-12);
      expect(en('affine.polarRank2Warning')).toMatch(/so is R/);
      expect(en('affine.polarRank2Warning')).not.toMatch(/no longer unique/);
    }
  });

  it('rank 1 (a key onto a line): R is not unique: turned about the line by any angle it still gives M = R D', () => {
    const M = built([2, 0, 0]);
    const p = polarOf(M as unknown as Mat3);
    expect(p).toMatchObject({ rank: 1, reading: 'rank1', unique: false });
    const line = [RA[0]!, RA[3]!, RA[6]!]; // M's image: Ra's first column
    for (const angle of [0.3, 1.7, Math.PI]) {
      const other = mul(rot(line, angle), p.R);
      expect(dist(mul(other, p.D), M)).toBeLessThanOrEqual(1e-12);
      expect(dist(other, p.R)).toBeGreaterThan(0.1);
      expect(det(other)).toBeCloseTo(1, 12);
    }
    // the sentence on mat3.polar names what it is: the same R or another one, both valid
    expect(p.agrees).toBe(p.svdAgrees <= 1e-9);
  });

  it('rank 0 (M = 0): every rotation works, D = 0', () => {
    const p = polarOf([0, 0, 0, 0, 0, 0, 0, 0, 0] as unknown as Mat3);
    expect(p).toMatchObject({ rank: 0, reading: 'rank0', unique: false });
    expect(p.D.every((x) => x === 0)).toBe(true);
  });

  it('det just each side of 0 (±10⁻⁶, ±10⁻¹⁰): rank 3, the sign from the construction, R = Ra Rb unique', () => {
    for (const e of [1e-6, -1e-6, 1e-10, -1e-10]) {
      const p = polarOf(built([1, 0.8, e]) as unknown as Mat3);
      expect(p.rank).toBe(3);
      expect(p.kind).toBe(e > 0 ? 'positive' : 'negative');
      expect(p.unique).toBe(true);
      expect(dist(p.R, mul(RA, RB))).toBeLessThanOrEqual(1e-9);
      expect(p.agrees).toBe(true);
    }
  });

  it('det < 0 with the smallest σ alone: unique, the nearest rotation; with σ₂ = σ₃: a tie, infinitely many equally near', () => {
    const alone = polarOf(built([2, 1, -0.5]) as unknown as Mat3);
    expect(alone).toMatchObject({ kind: 'negative', reading: 'negative', tie: false, unique: true, agrees: true });
    expect(dist(alone.R, mul(RA, RB))).toBeLessThanOrEqual(1e-12);
    for (const s of [
      [2, 1, -1],
      [-1, 1, 1],
    ]) {
      const M = built(s);
      const p = polarOf(M as unknown as Mat3);
      expect(p).toMatchObject({ kind: 'negative', reading: 'negativeTie', tie: true, unique: false });
      // flip any direction n of the tied plane: R_φ = Ra (I − 2nnᵀ) diag(1, 1, −1) Rb, all rotations, all as near M
      const near = [0, 0.7, 2].map((phi) => {
        const n = s[0] === -1 ? [Math.cos(phi), 0, Math.sin(phi)] : [0, Math.cos(phi), Math.sin(phi)];
        const H = [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => (r === c ? 1 : 0) - 2 * n[r]! * n[c]!));
        const flip = s[0] === -1 ? diag([-1, 1, 1]) : diag([1, 1, -1]);
        const R = mul(mul(RA, mul(H, flip)), RB);
        expect(det(R)).toBeCloseTo(1, 12);
        return { R, far: frob(M, R) };
      });
      expect(near[1]!.far).toBeCloseTo(near[0]!.far, 12);
      expect(near[2]!.far).toBeCloseTo(near[0]!.far, 12);
      expect(dist(near[0]!.R, near[1]!.R)).toBeGreaterThan(0.1);
      expect(frob(M, p.R)).toBeCloseTo(near[0]!.far, 9);
      expect(dist(mul(p.R, p.D), M)).toBeLessThanOrEqual(1e-12);
    }
  });

  it('fast-check: rank, uniqueness and agreement match the construction for random rotations and σ patterns', () => {
    const unit = fc
      .tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
      )
      .filter((a) => Math.hypot(...a) > 0.1);
    const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
    const size = fc.double({ min: 1e-3, max: 10, noNaN: true });
    fc.assert(
      fc.property(
        unit,
        angle,
        unit,
        angle,
        size,
        size,
        size,
        fc.integer({ min: 0, max: 3 }),
        fc.boolean(),
        (a1, t1, a2, t2, x, y, z, zeros, negative) => {
          const s = [x, y, z].sort((u, v) => v - u).map((v, i) => (i >= 3 - zeros ? 0 : v));
          if (negative && zeros === 0) s[2] = -s[2]!;
          const ra = rot(a1, t1),
            rb = rot(a2, t2);
          const p = polarOf(built(s, ra, rb) as unknown as Mat3);
          const rank = 3 - zeros;
          expect(p.rank).toBe(rank);
          const tie = rank === 3 && negative && Math.abs(s[1]! + s[2]!) <= 1e-14 * s[0]!;
          expect(p.unique).toBe(rank >= 2 && !tie);
          if (rank >= 2 && !tie && s[1]! - Math.abs(s[2]!) > 1e-6 * s[0]!) {
            expect(dist(p.R, mul(ra, rb))).toBeLessThanOrEqual(1e-8);
            expect(p.agrees).toBe(true);
          }
          // "agrees" is what the shown SVD says: W (with its smallest σ's column flipped when det M < 0) Vᵀ against mat3.polar's R
          const flip = p.kind === 'negative' ? diag([1, 1, -1]) : diag([1, 1, 1]);
          expect(p.agrees).toBe(dist(mul(mul(p.W, flip), tr(p.V)), p.R) <= 1e-9);
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe('affine CLAIMS: what the iteration’s table shows (item 9)', () => {
  it('near-singular key (det 10⁻⁶): step 1 grows the error about 5·10⁵×, then it halves, then squares; the old sentence said it halves from the start', () => {
    const M = built([1, 1, 1e-6]);
    const p = polarOf(M as unknown as Mat3);
    const own = iterate(M).map((r) => dist(r, mul(RA, RB)));
    const shown = p.iteration!.map((row) => row.toLimit);
    expect(shown.length).toBe(own.length);
    shown.forEach((e, i) => expect(Math.abs(e - own[i]!)).toBeLessThanOrEqual(1e-9 * Math.max(1, own[i]!)));
    // the scalar map σ → ½(σ + 1/σ) from σ = 10⁻⁶: the error 1 − 10⁻⁶ becomes ½(10⁶ + 10⁻⁶) − 1
    expect(own[1]! / own[0]!).toBeCloseTo((0.5 * (1e6 + 1e-6) - 1) / (1 - 1e-6), 3);
    expect(p.phases[0]).toMatchObject({ kind: 'grows', from: 1, to: 1 });
    expect(p.phases[0]!.factor).toBeGreaterThan(4e5);
    expect(p.phases[1]).toMatchObject({ kind: 'halves', from: 2 });
    expect(p.phases[1]!.to).toBeGreaterThan(15);
    expect(p.phases.some((ph) => ph.kind === 'squares')).toBe(true);
    expect(p.converged).toBe(true);
  });

  it('each phase says what its rows show, for random keys near and far from orthogonal (checked on this test’s own rerun)', () => {
    const size = fc.double({ min: 1e-4, max: 1e3, noNaN: true });
    fc.assert(
      fc.property(size, size, size, fc.boolean(), (x, y, z, negative) => {
        const s = [x, y, negative ? -z : z];
        const M = built(s);
        const p = polarOf(M as unknown as Mat3);
        if (!p.iteration) return;
        const e = p.iteration.map((row) => row.toLimit);
        const own = iterate(M).map((r) => dist(r, mul(mul(RA, diag([1, 1, negative ? -1 : 1])), RB)));
        // the table's errors are the rerun's, to the rounding of the two inverses (cofactors over det: about ε κ² relative)
        const kappa = Math.max(x, y, z) / Math.min(x, y, z);
        // the rerun stops once it no longer moves: its last row stands for any further row of the table
        const ownAt = (i: number) => own[Math.min(i, own.length - 1)]!;
        e.forEach((v, i) =>
          expect(Math.abs(v - ownAt(i))).toBeLessThanOrEqual(
            Math.max(1e-9, 1e-15 * kappa ** 2) * Math.max(1, ownAt(i)),
          ),
        );
        // the rounding level: ε κ, κ = σ₁/σ₃ = the largest |s| over the smallest, from the construction
        const floor = Math.max(1e-13, (1e-15 * Math.max(x, y, z)) / Math.min(x, y, z));
        expect(Math.abs(p.rounding - floor)).toBeLessThanOrEqual(1e-9 * floor);
        let covered = 0;
        for (const ph of p.phases) {
          for (let i = ph.from; i <= ph.to; i++, covered++) {
            const [a, b] = [e[i - 1]!, e[i]!];
            if (ph.kind === 'grows') expect(b).toBeGreaterThan(a);
            if (ph.kind === 'halves') expect([b / a >= 0.4, b / a <= 0.6]).toEqual([true, true]);
            if (ph.kind === 'faster') expect(b / a).toBeLessThan(0.4);
            if (ph.kind === 'slower') expect([b / a > 0.6, b <= a]).toEqual([true, true]);
            if (ph.kind === 'squares') expect([a <= 0.25, b <= Math.max(2 * a * a, floor)]).toEqual([true, true]);
            if (ph.kind === 'rounding') expect(Math.max(a, b)).toBeLessThanOrEqual(floor);
          }
          // the factor is said for the growth only; an error at exactly 0 (reached at rounding level) has no ratio
          if (ph.kind === 'grows') expect(ph.factor).toBeCloseTo(e[ph.to]! / e[ph.from - 1]!, 12);
        }
        expect(covered).toBe(e.length - 1);
        expect(p.converged).toBe(e.at(-1)! <= floor);
      }),
      { numRuns: 200 },
    );
  });

  it('a key close to a rotation: no growth, it squares from the first step', () => {
    const p = polarOf(built([1.01, 1, 0.99]) as unknown as Mat3);
    expect(p.phases[0]!.kind).toBe('squares');
  });
});

describe('affine CLAIMS: det over t (item 11) and the naive verdict', () => {
  const state = (m1: Mat4, m2: Mat4, t = 0.5): State => ({ ...DEFAULT_STATE, m1, m2, t });
  /** det D(t) from this test's own D = Rbᵀ S Rb: the 7 steps' det (det R(t) = 1). */
  const stepsDet = (s1: readonly number[], s2: readonly number[], t: number) => {
    const D1 = mul(mul(tr(RB), diag(s1)), RB),
      D2 = mul(mul(tr(RB), diag(s2)), RB);
    return det(D1.map((x, i) => (1 - t) * x + t * D2[i]!));
  };

  it('a key with det < 0 (M₂ = diag(1, 1, −1)): the 7 steps’ det goes from 1 at t = 0 to −1 at t = 1 (it said −1 to 1)', () => {
    const d = derive(state(mat4.identity(), key(diag([1, 1, -1]))));
    expect(d.keysPositive).toBe(false);
    expect(d.steps).toMatchObject({ shape: 'crosses' });
    expect(d.steps.start).toBeCloseTo(1, 12);
    expect(d.steps.end).toBeCloseTo(-1, 12);
    expect(en('affine.detStepsSignCrosses', { start: '1.000', end: '−1.000' })).toMatch(
      /goes from 1\.000 at t = 0 to −1\.000 at t = 1 and crosses 0/,
    );
    // and the naive lerp, the other way round: from det < 0 back to det > 0
    const back = derive(state(key(diag([1, 1, -1])), mat4.identity()));
    expect(back.naive).toMatchObject({ shape: 'crosses', start: -1, end: 1 });
  });

  it('both keys det < 0, identical keys, pure rotations, a flat key: start, end and shape from this test’s own dets', () => {
    const cases: { name: string; s1: number[]; s2: number[]; shape: string; positive: boolean }[] = [
      { name: 'both det < 0', s1: [1, 0.9, -0.5], s2: [2, 1, -0.5], shape: 'negative', positive: false },
      { name: 'identical keys', s1: [2, 1, 0.5], s2: [2, 1, 0.5], shape: 'constant', positive: true },
      { name: 'pure rotations (D = I)', s1: [1, 1, 1], s2: [1, 1, 1], shape: 'constant', positive: true },
      { name: 'a flat key (det 0)', s1: [1, 1, 1], s2: [2, 1, 0], shape: 'touches', positive: false },
      { name: 'one key det −10⁻⁶', s1: [1, 1, 1], s2: [1, 1, -1e-6], shape: 'crosses', positive: false },
      { name: 'one key det +10⁻⁶', s1: [1, 1, 1], s2: [1, 1, 1e-6], shape: 'positive', positive: true },
    ];
    for (const c of cases) {
      const d = derive(state(key(built(c.s1, RA, RB)), key(built(c.s2, rot([0, 0, 1], 0.5), RB))));
      expect(d.keysPositive, c.name).toBe(c.positive);
      expect(d.steps.shape, c.name).toBe(c.shape);
      expect(d.steps.start, c.name).toBeCloseTo(stepsDet(c.s1, c.s2, 0), 9);
      expect(d.steps.end, c.name).toBeCloseTo(stepsDet(c.s1, c.s2, 1), 9);
      const own = d.curves.ts.map((t) => stepsDet(c.s1, c.s2, t));
      d.curves.det.steps.forEach((x, i) => expect(x).toBeCloseTo(own[i]!, 9));
    }
  });

  it('keys positive: the 7 steps’ det never below the smaller key’s; "rises above both" only when it does (default: scale and shear)', () => {
    const dflt = derive(DEFAULT_STATE);
    const [k1, k2] = [1, det(mat4.linearPart(DEFAULT_STATE.m2) as unknown as number[])];
    expect(dflt.keysPositive).toBe(true);
    expect(dflt.stepsRise).toBe(Math.max(...dflt.curves.det.steps) > Math.max(k1, k2) * (1 + 1e-9));
    expect(dflt.stepsRise).toBe(true);
    // D₁ = diag(1, 1, 2), D₂ = diag(1, 1, 3): det D(t) = 2 + t, between the keys
    const between = derive(state(key(built([1, 1, 2])), key(built([1, 1, 3]))));
    expect(between.stepsRise).toBe(false);
    expect(Math.min(...between.curves.det.steps)).toBeGreaterThanOrEqual(2 - 1e-12);
  });

  it('pure rotations 180° apart: the naive det touches 0 at t = ½; 90° apart: stays above 0, least at t = ½', () => {
    const half = derive(state(mat4.identity(), key(rot([1, 1, 0], Math.PI))));
    expect(half.naive).toMatchObject({ shape: 'touches', tAtZero: 0.5 });
    expect(det(mat4.linearPart(half.at.M.naive) as unknown as number[])).toBeCloseTo(0, 12);
    const quarter = derive(state(mat4.identity(), key(rot([1, 1, 0], Math.PI / 2))));
    expect(quarter.naive).toMatchObject({ shape: 'positive', tAtMin: 0.5 });
  });

  it('the verdict at t = 0, ½, 1 from this test’s own naive det', () => {
    const m1 = mat4.identity(),
      m2 = key(rot([0, 0, 1], Math.PI * 0.9));
    for (const t of [0, 0.5, 1]) {
      const d = derive(state(m1, m2, t));
      const own = det([0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => (1 - t) * (r === c ? 1 : 0) + t * m2[4 * r + c]!)));
      expect(d.at.det.naive).toBeCloseTo(own, 12);
      expect(d.verdict).toBe(own <= 1e-12 ? 'inside' : own < 0.25 ? 'flat' : 'none');
    }
    expect(derive(state(m1, m2, 0.5)).verdict).toBe('flat');
    expect(derive(state(key(diag([1, 1, -1])), m1, 0)).verdict).toBe('inside');
  });
});

describe('affine CLAIMS: SLERP’s flip and the slide’s shortcut', () => {
  it('flipped iff the shown q₁ · q₂ < 0, each q the rotation of its key (three.js); the shortcut warns only when r < 0.2', () => {
    for (const angle of [0.3, 2.5, Math.PI - 0.05, Math.PI]) {
      const d = derive({ ...DEFAULT_STATE, m1: key(rot([0, 0, 1], -1)), m2: key(rot([0, 1, 1], angle)) });
      const dot = d.k1.q.reduce((acc, x, i) => acc + x * d.k2.q[i]!, 0);
      expect(d.flipped).toBe(dot < 0);
      for (const [k, R] of [
        [d.k1, rot([0, 0, 1], -1)],
        [d.k2, rot([0, 1, 1], angle)],
      ] as const) {
        const e = new THREE.Matrix4().makeRotationFromQuaternion(new THREE.Quaternion(...k.q)).elements;
        expect(dist([e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!], R)).toBeLessThanOrEqual(1e-12);
      }
      const r = Math.sqrt(Math.max(0, 1 + 2 * Math.cos(angle) + 1));
      expect(d.shortcutNear180 !== null).toBe(Math.min(r, Math.sqrt(1 + 2 * Math.cos(1) + 1)) < 0.2);
    }
  });
});

describe('affine French (item 23): one verb for Play, images clés, det as notation', () => {
  it('no calque left in the page’s French strings', () => {
    const all = Object.values(messages.fr).join('\n');
    expect(messages.fr['affine.play']).toBe('Lancer les quatre mouvements');
    expect(all).not.toMatch(/Jouer|manque les clés|rigide seulement|\bcorps\b|(^|[^\p{L}])dét([^\p{L}]|$)/u);
    // every « clé » is an « image clé »
    expect(all.match(/clés?/gi)!.length).toBe(all.match(/images? clés?/gi)!.length);
  });
});
