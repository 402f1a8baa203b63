/**
 * Partial credit (src/exercises/credit.ts): the score and the entries off, against the equivalent right answer nearest
 * to the given one, checked against comparisons written here entry by entry.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { check, DEFINITIONS, generate, offMessage, type AxisAngleAnswer, type Instance } from '../../src/exercises';
import { angleGapDeg } from '../../src/exercises/credit';

const kindOf = (id: string) => DEFINITIONS.find((d) => d.id === id)!.kind;
const NUMERIC = DEFINITIONS.filter((d) => d.kind !== 'expression').map((d) => d.id);
const SIZE = { number: 1, vec3: 3, quat: 4, mat3: 9, mat4: 16, euler: 3, axisAngle: 4, expression: 1 } as const;

/** The answer as a flat list of numbers (axis-angle: axis then angle), and back. */
const flat = (a: unknown): number[] =>
  typeof a === 'number'
    ? [a]
    : Array.isArray(a)
      ? [...(a as number[])]
      : [...(a as AxisAngleAnswer).axis, (a as AxisAngleAnswer).angleDeg];
function unflat(kind: string, v: number[]): unknown {
  if (kind === 'number') return v[0];
  if (kind === 'axisAngle') return { axis: v.slice(0, 3), angleDeg: v[3] };
  return v;
}
/** Entries of `given` off from `right`, written here: within 10⁻³, angles (degrees) within 0.1° modulo 360°. */
const offFrom = (given: number[], right: number[], angleAt: (i: number) => boolean) =>
  given.flatMap((x, i) => {
    const gap = angleAt(i)
      ? Math.abs(((((x - right[i]!) % 360) + 540) % 360) - 180) / 0.1
      : Math.abs(x - right[i]!) / 1e-3;
    return gap > 1 ? [i] : [];
  });

/** How many entries of a right form an answer of zeros has right too (written here: 0 within 10⁻³, or 0° mod 360°). */
const zerosIn = (form: number[], angleAt: (i: number) => boolean) =>
  form.length -
  offFrom(
    form.map(() => 0),
    form,
    angleAt,
  ).length;
/** The score the file's comment defines: (right − free) / (entries − free), at least 0. */
const creditOf = (n: number, off: number, free: number) => (n > free ? Math.max(0, n - off - free) / (n - free) : 0);
const angleAtOf = (kind: string) => (i: number) => kind === 'euler' || (kind === 'axisAngle' && i === 3);

const arbInstance = (ids: readonly string[]) =>
  fc.tuple(fc.constantFrom(...ids), fc.integer({ min: 1, max: 100000 })).map(([id, seed]) => generate(id, seed));
/** A perturbation well past every tolerance (an angle's is about 0.1°), and no angle's turn. */
const arbDelta = fc.double({ min: 0.3, max: 3, noNaN: true }).chain((d) => fc.constantFrom(d, -d));

/** Right answers in another equivalent form: −q, (−n, −θ + 360°), an Euler triple's other branch and a wrap. */
function otherForm(instance: Instance): unknown {
  const kind = kindOf(instance.id);
  const v = flat(instance.answer);
  if (kind === 'quat') return v.map((x) => -x);
  if (kind === 'axisAngle') return { axis: v.slice(0, 3).map((x) => -x), angleDeg: 360 - v[3]! };
  if (kind === 'euler') {
    const conv = instance.params.conv as string;
    const proper = conv[0]!.toUpperCase() === conv[2]!.toUpperCase();
    return [v[0]! + 180 - 360, proper ? -v[1]! : 180 - v[1]!, v[2]! + 180];
  }
  return instance.answer;
}

describe('partial credit', () => {
  it('a right answer, in any equivalent form, scores 1 with no entry off', () => {
    fc.assert(
      fc.property(arbInstance(NUMERIC), (instance) => {
        for (const answer of [instance.answer, otherForm(instance)]) {
          const v = check(instance, answer);
          expect(v.correct).toBe(true);
          expect(v).toMatchObject({ score: 1, off: [], entries: SIZE[kindOf(instance.id)] });
          expect(v.offMessage).toBeUndefined();
        }
      }),
      { numRuns: 1500 },
    );
  });

  it('one perturbed entry of a right answer (any form: q or −q, either branch) scores (n − 1)/n and names it', () => {
    fc.assert(
      fc.property(arbInstance(NUMERIC), fc.boolean(), fc.nat(), arbDelta, (instance, other, pick, delta) => {
        const kind = kindOf(instance.id);
        const v = flat(other ? otherForm(instance) : instance.answer);
        const free = zerosIn(v, angleAtOf(kind)); // of the form the answer is nearest to: the one perturbed
        // at a lock, α alone (or γ alone) moved is another split of the same rotation: right, not off
        const i = instance.id === 'matrix-to-euler-at-lock' ? 1 : pick % v.length;
        v[i] = v[i]! + delta;
        const verdict = check(instance, unflat(kind, v));
        const n = SIZE[kind];
        expect(verdict.correct).toBe(false);
        expect(verdict.off).toEqual([i]);
        expect(verdict.free).toBe(free);
        expect(verdict.score).toBeCloseTo(creditOf(n, 1, free), 12);
        if (!verdict.mistake && n > 1) expect(verdict.offMessage).toBeTruthy();
      }),
      { numRuns: 2000 },
    );
  });

  it('q against −q: the component off is named in the nearer of the two', () => {
    const quats = DEFINITIONS.filter((d) => d.kind === 'quat').map((d) => d.id);
    fc.assert(
      fc.property(arbInstance(quats), fc.integer({ min: 0, max: 3 }), arbDelta, (instance, i, delta) => {
        const q = flat(instance.answer);
        const given = q.map((x) => -x);
        given[i] = given[i]! + delta;
        // written here: the sign with the most components within 10⁻³
        const bySign = [q, q.map((x) => -x)].map((form) => offFrom(given, form, () => false));
        const nearer = bySign.reduce((a, b) => (b.length < a.length ? b : a));
        const verdict = check(instance, given);
        expect(verdict.off).toEqual(nearer);
        expect(verdict.off).toEqual([i]);
        expect(verdict.offMessage).toBe(`Off: ${'xyzw'[i]}.`);
      }),
      { numRuns: 500 },
    );
  });

  it('a random wrong 3×3 or 4×4: the entries off are those more than 10⁻³ from the right matrix', () => {
    const matrices = DEFINITIONS.filter((d) => d.kind === 'mat3' || d.kind === 'mat4').map((d) => d.id);
    fc.assert(
      fc.property(arbInstance(matrices), fc.array(fc.boolean(), { minLength: 16, maxLength: 16 }), (instance, flip) => {
        const right = flat(instance.answer);
        const given = right.map((x, k) => (flip[k] ? x + 0.5 : x));
        const verdict = check(instance, given);
        const off = offFrom(given, right, () => false);
        if (verdict.correct) return;
        if (verdict.mistake) return; // named: its entries still counted, tested below for the transpose
        expect(verdict.off).toEqual(off.length > 0 ? off : verdict.off);
        const free = zerosIn(right, () => false);
        expect(verdict.score).toBeCloseTo(creditOf(right.length, verdict.off.length, free), 12);
      }),
      { numRuns: 500 },
    );
  });

  it('a transposed rotation is still named “transposed” (not entries off), and scores what its entries give', () => {
    const transposing = DEFINITIONS.filter((d) =>
      d.mistakes(generate(d.id, 1).params).some(([m]) => m === 'transposed'),
    );
    expect(transposing.map((d) => d.kind)).toContain('mat3');
    fc.assert(
      fc.property(arbInstance(transposing.map((d) => d.id)), (instance) => {
        const d = transposing.find((x) => x.id === instance.id)!;
        const [, t] = d.mistakes(instance.params).find(([m]) => m === 'transposed')!;
        const verdict = check(instance, t);
        expect(verdict.mistake).toBe('transposed');
        expect(verdict.offMessage).toBeUndefined();
        const right = flat(instance.answer);
        const off = offFrom(flat(t), right, () => false);
        expect(verdict.off).toEqual(off);
        const free = zerosIn(right, () => false);
        expect(verdict.score).toBeCloseTo(creditOf(right.length, off.length, free), 12);
      }),
      { numRuns: 300 },
    );
  });

  it('an Euler triple at a lock: the student’s α kept, only the wrong γ is off', () => {
    for (let seed = 1; seed <= 200; seed++) {
      const instance = generate('matrix-to-euler-at-lock', seed);
      const [, b, c] = flat(instance.answer);
      const given = [37, b!, c! + 50]; // α any, γ not its split
      const verdict = check(instance, given);
      expect(verdict.correct).toBe(false);
      expect(verdict.off).toHaveLength(1);
      // β is right; it is free where it is 0 (a proper convention's lock); α = 37° never is
      const free = angleGapDeg(b!, 0) <= 0.1 ? 1 : 0;
      expect(verdict.free - free).toBeGreaterThanOrEqual(0); // γ's new split may be 0 too
      expect(verdict.score).toBeCloseTo(creditOf(3, 1, verdict.free), 12);
    }
  });

  it('an axis-angle: (−n, −θ) with the angle off names θ; an angle 360° away is the same entry', () => {
    for (let seed = 1; seed <= 100; seed++) {
      const instance = generate('quat-to-axis-angle', seed);
      const { axis, angleDeg } = instance.answer as AxisAngleAnswer;
      const verdict = check(instance, { axis: axis.map((x) => -x), angleDeg: -angleDeg + 360 + 7 });
      const free = zerosIn([...axis.map((x) => -x), -angleDeg], angleAtOf('axisAngle'));
      expect(verdict).toMatchObject({ correct: false, off: [3], entries: 4, free, offMessage: 'Off: θ.' });
      expect(verdict.score).toBeCloseTo(creditOf(4, 1, free), 12);
    }
    expect(angleGapDeg(359.95, -0.05)).toBeCloseTo(0, 9);
    expect(angleGapDeg(10, 200)).toBeCloseTo(170, 9);
  });

  it('an answer of zeros scores 0 (or 1 where the answer is zeros): the entries it has right are not credited', () => {
    for (const id of NUMERIC)
      for (let seed = 1; seed <= 20; seed++) {
        const instance = generate(id, seed);
        const kind = kindOf(id);
        const zeros = unflat(
          kind,
          flat(instance.answer).map(() => 0),
        );
        const verdict = check(instance, kind === 'axisAngle' ? { axis: [1, 0, 0], angleDeg: 0 } : zeros);
        if (kind === 'axisAngle') continue; // a zero axis is malformed: the axis below
        expect(verdict.score, `${id} ${seed}`).toBe(verdict.correct ? 1 : 0);
      }
    // a 4×4 with its zeros and its last row (0 0 0 1) right, and of its other entries one translation entry only:
    // worth that entry and the last row's 1
    const instance = generate('rotate-about-point', 3);
    const right = flat(instance.answer);
    const kept = [3, 7, 11].find((k) => Math.abs(right[k]!) > 1e-3)!;
    const given = right.map((x, k) => (k === kept || k >= 12 || Math.abs(x) <= 1e-3 ? x : x + 0.5));
    const free = zerosIn(right, () => false);
    const verdict = check(instance, given);
    expect(free).toBeGreaterThanOrEqual(3);
    expect(verdict.score).toBeCloseTo(creditOf(16, verdict.off.length, free), 12);
    expect(verdict.score).toBeCloseTo(2 / (16 - free), 12); // the translation entry and the last row's 1
  });

  it('a malformed answer scores 0; a wrong number 0; an expression 1 or 0', () => {
    const instance = generate('quat-product', 1);
    expect(check(instance, [1, 2])).toMatchObject({ mistake: 'malformed', score: 0, entries: 4, off: [] });
    expect(check(generate('gimbal-lock', 1), 45)).toMatchObject({ score: 0, entries: 1, off: [0] });
    const expr = generate('rotate-about-point-expr', 1);
    expect(check(expr, 'I')).toMatchObject({ correct: false, score: 0, entries: 1 });
  });
});

describe('offMessage', () => {
  it('says the entries off by row for a matrix, by name otherwise, in EN and FR', () => {
    expect(offMessage('mat3', [3, 5], 'en')).toBe('Row 2: entries 1 and 3 are off.');
    expect(offMessage('mat3', [3, 5], 'fr')).toBe('Ligne 2 : coefficients 1 et 3 faux.');
    expect(offMessage('mat4', [0, 6, 14], 'en')).toBe(
      'Row 1: entry 1 is off; row 2: entry 3 is off; row 4: entry 3 is off.',
    );
    expect(offMessage('mat4', [0, 1, 2], 'fr')).toBe('Ligne 1 : coefficients 1, 2 et 3 faux.');
    expect(offMessage('quat', [0, 3], 'en')).toBe('Off: x and w.');
    expect(offMessage('euler', [1], 'fr')).toBe('Faux : β.');
    expect(offMessage('axisAngle', [0, 3], 'en')).toBe('Off: nₓ and θ.');
    expect(offMessage('mat3', [0, 1, 2, 4], 'en')).toBe('Row 1: every entry is off; row 2: entry 2 is off.');
    expect(offMessage('mat3', [0, 1, 2, 3, 4, 5, 6, 7, 8], 'fr')).toBe('Tous les coefficients sont faux.');
    expect(offMessage('quat', [0, 1, 2, 3], 'en')).toBe('Every entry is off.');
    expect(offMessage('vec3', [0, 1, 2], 'fr')).toBe('Tout est faux.');
  });
});
