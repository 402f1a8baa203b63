import { describe, expect, it } from 'vitest';
import { check, DEFINITIONS, EXERCISES, generate, ORDER, type Instance } from '../../src/exercises';
import { DEFINITIONS as CONTRACT } from '../../src/exercises/catalog';
import { BEYOND_CONTRACT } from '../../src/exercises/beyond-contract';
import { SYMBOLIC_DEFINITIONS } from '../../src/exercises/symbolic';
import { same } from '../../src/exercises/answers';

const SEEDS = Array.from({ length: 200 }, (_, i) => i + 1);
const CONTRACT_IDS = [
  'rotate-about-point',
  'rotate-about-barycenter',
  'inverse-srt',
  'euler-to-quat',
  'matrix-to-euler',
  'quat-to-axis-angle',
  'quat-product',
  'rodrigues',
  'rotation-between',
  'slerp',
  'view-matrix',
  'normal-matrix',
  'arcball-project',
  'gimbal-lock',
];

describe('the exercises engine (contract: exercises-api.md)', () => {
  it('offers every id of the contract with its kind', () => {
    expect(EXERCISES.map((e) => e.id)).toEqual(expect.arrayContaining(CONTRACT_IDS));
    expect(Object.fromEntries(EXERCISES.map((e) => [e.id, e.kind]))).toMatchObject({
      'rotate-about-point': 'mat4',
      'inverse-srt': 'mat4',
      'euler-to-quat': 'quat',
      'matrix-to-euler': 'euler',
      'quat-to-axis-angle': 'axisAngle',
      rodrigues: 'vec3',
      'normal-matrix': 'mat3',
      'gimbal-lock': 'number',
    });
  });
  it('lists every defined exercise once, in the lecture’s order', () => {
    const defined = [...CONTRACT, ...BEYOND_CONTRACT, ...SYMBOLIC_DEFINITIONS].map((d) => d.id);
    expect(new Set(defined).size).toBe(defined.length);
    expect(defined.filter((id) => !ORDER.includes(id))).toEqual([]);
    expect(EXERCISES.map((e) => e.id)).toEqual(ORDER.filter((id) => defined.includes(id)));
  });
  it('an unknown id throws a RangeError that lists the ids', () => {
    expect(() => generate('nope', 1)).toThrow(RangeError);
    expect(() => generate('nope', 1)).toThrow(/rotate-about-point/);
  });

  describe.each(EXERCISES.map((e) => e.id))('%s, seeds 1…200', (id) => {
    const instances = SEEDS.map((seed) => generate(id, seed));
    it('generate is deterministic, and its answer checks as correct', () => {
      for (const instance of instances) {
        expect(generate(id, instance.seed)).toEqual(instance);
        expect(check(instance, instance.answer)).toMatchObject({ correct: true });
      }
    });
    it('each likely mistake, built from the right answer, is named (or, where it coincides with the right one, passes)', () => {
      const d = DEFINITIONS.find((x) => x.id === id)!;
      let named = 0;
      for (const instance of instances) {
        for (const [mistake, wrong] of d.mistakes(instance.params)) {
          const verdict = check(instance, wrong);
          if (verdict.correct) continue; // e.g. a rotation by 180°: its passive form is itself
          // named as this mistake, or as one listed before it that gives the very same answer here
          const alike = d
            .mistakes(instance.params)
            .filter(([, other]) => same(d.kind, other, wrong, d.conv?.(instance.params)))
            .map(([m]) => m);
          expect(alike).toContain(verdict.mistake);
          expect(alike[0]).toBe(verdict.mistake);
          if (verdict.mistake === mistake) named++;
        }
      }
      // an expression's mistakes are found by evaluating it: tests/unit/exercises-symbolic.test.ts
      if (d.kind !== 'expression') expect(named).toBeGreaterThan(0);
    });
    it('malformed shapes and non-finite numbers are refused as malformed, never thrown', () => {
      const instance = instances[0]!;
      for (const bad of [
        null,
        undefined,
        'x',
        [],
        [Number.NaN, 0, 0],
        { axis: [0, 0, 0], angleDeg: 10 },
        { axis: [1, 0], angleDeg: 1 },
        Array(16).fill(Infinity),
        Array(9).fill(Number.NaN),
        Number('1e400'),
      ]) {
        expect(check(instance, bad)).toMatchObject({ correct: false, mistake: 'malformed' });
      }
    });
  });

  it('equivalent forms pass: q ≡ −q; (n, θ) ≡ (−n, −θ) ≡ (n, θ + 360°); another Euler triple of the same rotation', () => {
    for (const seed of SEEDS) {
      const q = generate('euler-to-quat', seed);
      expect(
        check(
          q,
          (q.answer as number[]).map((x) => -x),
        ).correct,
      ).toBe(true);
      const aa = generate('quat-to-axis-angle', seed);
      const { axis, angleDeg } = aa.answer as { axis: number[]; angleDeg: number };
      expect(check(aa, { axis: axis.map((x) => -x), angleDeg: -angleDeg }).correct).toBe(true);
      expect(check(aa, { axis, angleDeg: angleDeg + 360 }).correct).toBe(true);
      const e = generate('matrix-to-euler', seed);
      const [a, b, c] = e.answer as number[];
      expect(check(e, [a! + 180, 180 - b!, c! + 180]).correct).toBe(true); // the other Tait-Bryan branch
    }
  });
  it('four typed decimals pass; a typo does not', () => {
    const instance = generate('rodrigues', 7);
    const typed = (instance.answer as number[]).map((x) => Math.round(x * 1e4) / 1e4);
    expect(check(instance, typed).correct).toBe(true);
    expect(
      check(
        instance,
        typed.map((x, i) => (i === 0 ? x + 0.01 : x)),
      ).correct,
    ).toBe(false);
  });
  it('the mistakes are explained in French too', () => {
    const instance = generate('quat-product', 3) as Instance;
    const p = instance.params as { q1: number[]; q2: number[] };
    const [x1, y1, z1, w1] = p.q2,
      [x2, y2, z2, w2] = p.q1; // q2 q1
    const reversed = [
      w1! * x2! + x1! * w2! + y1! * z2! - z1! * y2!,
      w1! * y2! - x1! * z2! + y1! * w2! + z1! * x2!,
      w1! * z2! + x1! * y2! - y1! * x2! + z1! * w2!,
      w1! * w2! - x1! * x2! - y1! * y2! - z1! * z2!,
    ];
    expect(check(instance, reversed, 'fr')).toMatchObject({
      correct: false,
      mistake: 'reversed-order',
      message: expect.stringMatching(/dans l’autre ordre/),
    });
  });
  it('gimbal lock: every locking middle angle passes (90°, −90°, 270° for Tait-Bryan; 0°, 180° for proper Euler), π/2 is named', () => {
    const tb = SEEDS.map((s) => generate('gimbal-lock', s)).find(
      (i) => (i.params.conv as string).toUpperCase() === 'XYZ',
    )!;
    for (const deg of [90, -90, 270]) expect(check(tb, deg).correct).toBe(true);
    expect(check(tb, 45).correct).toBe(false);
    expect(check(tb, Math.PI / 2).mistake).toBe('degrees-radians');
    const proper = SEEDS.map((s) => generate('gimbal-lock', s)).find(
      (i) => (i.params.conv as string).toUpperCase() === 'ZXZ',
    )!;
    for (const deg of [0, 180, -180]) expect(check(proper, deg).correct).toBe(true);
  });
});
