/**
 * Issue 21, item 14: the feedback names what was done. NLERP given for SLERP is named 'nlerp' (and
 * every instance is one where NLERP differs from SLERP beyond the tolerance); the inverse of
 * [sR, t; 0 1] with the 1/s forgotten on its translation is named so, not "check its sign"; a right
 * answer says its verdict word once. The expected values are computed here, from the lecture's formulas.
 */
import { describe, expect, it } from 'vitest';
import { check, generate, TOLERANCE } from '../../src/exercises';
import { verdictText } from '../../src/pages/exercises/state';
import { translator } from '../../src/i18n';
import { messages } from '../../src/pages/exercises/messages';

const makeT = (lang: 'en' | 'fr') => translator(lang, messages);

const SEEDS = Array.from({ length: 200 }, (_, k) => k + 1);
type Q = [number, number, number, number];
const dot = (a: readonly number[], b: readonly number[]) => a.reduce((s, x, i) => s + x * b[i]!, 0);
const unit = (a: readonly number[]) => a.map((x) => x / Math.hypot(...a));
/** The lecture's SLERP, q2 turned to q1's side first. */
function slerp(q1: Q, q2: Q, t: number): number[] {
  const s = dot(q1, q2) < 0 ? -1 : 1;
  const omega = Math.acos(Math.min(1, Math.abs(dot(q1, q2))));
  return q1.map((x, i) => (Math.sin((1 - t) * omega) * x + Math.sin(t * omega) * s * q2[i]!) / Math.sin(omega));
}
function nlerp(q1: Q, q2: Q, t: number): number[] {
  const s = dot(q1, q2) < 0 ? -1 : 1;
  return unit(q1.map((x, i) => (1 - t) * x + t * s * q2[i]!));
}
const apart = (a: readonly number[], b: readonly number[]) =>
  Math.min(Math.max(...a.map((x, i) => Math.abs(x - b[i]!))), Math.max(...a.map((x, i) => Math.abs(x + b[i]!))));

describe('slerp exercise: an NLERP answer is named', () => {
  it.each(SEEDS)(
    'seed %i: NLERP differs from SLERP beyond the tolerance, and is told “NLERP, not SLERP” (EN, FR)',
    (seed) => {
      const instance = generate('slerp', seed);
      const { q1, q2, t } = instance.params as { q1: Q; q2: Q; t: number };
      const answer = nlerp(q1, q2, t);
      expect(apart(answer, slerp(q1, q2, t))).toBeGreaterThan(TOLERANCE);
      expect(apart(instance.answer as number[], slerp(q1, q2, t))).toBeLessThan(1e-12);
      const en = check(instance, answer, 'en'),
        fr = check(instance, answer, 'fr');
      expect(en.correct).toBe(false);
      expect(en.mistake).toBe('nlerp');
      expect(en.message).toMatch(/^This is NLERP .*not SLERP: the two agree only at t = 0, ½ and 1/);
      expect(fr.message).toMatch(/^C’est la NLERP .*pas la SLERP : elles ne coïncident qu’en t = 0, ½ et 1/);
    },
  );
  it('the raw LERP is still “not normalized”, and SLERP itself is right', () => {
    const instance = generate('slerp', 3);
    const { q1, q2, t } = instance.params as { q1: Q; q2: Q; t: number };
    const s = dot(q1, q2) < 0 ? -1 : 1;
    expect(
      check(
        instance,
        q1.map((x, i) => (1 - t) * x + t * s * q2[i]!),
      ).mistake,
    ).toBe('not-normalized');
    expect(check(instance, slerp(q1, q2, t)).correct).toBe(true);
  });
});

describe('inverse-srt: the 1/s forgotten on the translation is named', () => {
  it.each(SEEDS)('seed %i: [(1/s) Rᵀ, −Rᵀ t; 0 1] is “the translation lacks its 1/s”, not “check its sign”', (seed) => {
    const instance = generate('inverse-srt', seed);
    const { s, R, t } = instance.params as { s: number; R: number[]; t: number[] };
    const Rt = (r: number, c: number) => R[3 * c + r]!; // Rᵀ[r][c]
    const linear = [0, 1, 2].map((r) => [0, 1, 2].map((c) => Rt(r, c) / s));
    const rotatedT = [0, 1, 2].map((r) =>
      dot(
        [0, 1, 2].map((c) => Rt(r, c)),
        t,
      ),
    );
    const forgotten = [
      ...linear[0]!,
      -rotatedT[0]!,
      ...linear[1]!,
      -rotatedT[1]!,
      ...linear[2]!,
      -rotatedT[2]!,
      0,
      0,
      0,
      1,
    ];
    const right = [
      ...linear[0]!,
      -rotatedT[0]! / s,
      ...linear[1]!,
      -rotatedT[1]! / s,
      ...linear[2]!,
      -rotatedT[2]! / s,
      0,
      0,
      0,
      1,
    ];
    expect(check(instance, right).correct).toBe(true);
    const en = check(instance, forgotten, 'en'),
      fr = check(instance, forgotten, 'fr');
    expect(en.mistake).toBe('translation-not-scaled');
    expect(en.message).toContain('the translation lacks its 1/s');
    expect(en.message).not.toContain('sign');
    expect(fr.message).toContain('il manque le 1/s dans la translation');
  });
  it("the expression exercise names it too: [(1/s)*R', -R'*t; 0, 1]", () => {
    expect(check(generate('inverse-srt-expr', 1), "[(1/s)*R', -R'*t; 0, 1]").mistake).toBe('translation-not-scaled');
  });
});

describe('a right answer says its verdict once', () => {
  for (const lang of ['en', 'fr'] as const) {
    it.each(['slerp', 'inverse-srt', 'matrix-to-euler', 'gimbal-lock', 'quat-to-axis-angle'])(
      `${lang}, %s: “✓ ${lang === 'fr' ? 'Juste' : 'Correct'}.” then the tolerance, no word twice`,
      (id) => {
        const instance = generate(id, 1);
        const text = verdictText(check(instance, instance.answer, lang), makeT(lang));
        expect(text).toMatch(lang === 'fr' ? /^✓ Juste\. Vérifié|^✓ Juste\. Chaque/ : /^✓ Correct\. Checked/);
        expect(text).not.toMatch(/(\p{L}+)\.\s+\1\./u);
      },
    );
    it(`${lang}: a wrong answer reads “✗ ${lang === 'fr' ? 'Pas encore' : 'Not yet'}.” then the reason`, () => {
      const instance = generate('quat-product', 1);
      const text = verdictText(check(instance, [0, 0, 0, 1], lang), makeT(lang));
      expect(text).toMatch(lang === 'fr' ? /^✗ Pas encore\. Ce n’est pas/ : /^✗ Not yet\. Not the right answer/);
    });
  }
});
