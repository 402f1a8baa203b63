import { describe, expect, it } from 'vitest';
import { check, expressionProblem, generate } from '../../src/exercises';
import { column, compileExpression, matrix } from '../../src/exercises/expression';

const SEEDS = Array.from({ length: 20 }, (_, i) => i + 1);
const verdicts = (id: string, answer: string) => SEEDS.map((seed) => check(generate(id, seed), answer));

describe('expressions: the lecture’s three affine exercises, checked at random instances', () => {
  it.each([
    ['rotate-about-point-expr', ['[R, p0 - R*p0; 0, 1]', '[R, -(R*p0) + p0; 0, 1]']],
    [
      'rotate-about-point-expr',
      [
        '[R, p0 - R p0; 0, 1]',
        '[R, 0; 0, 1] + [0*R, p0 - R*p0; 0, 0]',
        'c = R*p0; [R, p0 - c; 0, 1]',
        '[[1,0,0;0,1,0;0,0,1], p0; 0, 1] * [R, 0; 0, 1] * [[1,0,0;0,1,0;0,0,1], -p0; 0, 1]',
      ],
    ],
    [
      'rotate-about-barycenter-expr',
      ['[R, (p1 + p2 + p3)/N - R*(p1 + p2 + p3)/N; 0, 1]', 'c = (p1+p2+p3)/3; [R, c - R*c; 0, 1]'],
    ],
    [
      'inverse-srt-expr',
      ["[(1/s)*R', -(1/s)*R'*t; 0, 1]", '[R^T/s, -R^T*t/s; 0, 1]', '[transpose(R)/s, -(1/s) transpose(R) t; 0, 1]'],
    ],
  ])('%s accepts equivalent forms', (id, answers) => {
    for (const answer of answers as string[])
      expect(
        verdicts(id, answer).every((v) => v.correct),
        answer,
      ).toBe(true);
  });
  it('the generated answer is correct, and generate is deterministic', () => {
    for (const id of ['rotate-about-point-expr', 'rotate-about-barycenter-expr', 'inverse-srt-expr']) {
      for (const seed of SEEDS) {
        const instance = generate(id, seed);
        expect(generate(id, seed)).toEqual(instance);
        expect(check(instance, instance.answer).correct).toBe(true);
      }
    }
  });
  it.each([
    ['rotate-about-point-expr', '[R, R*p0 - p0; 0, 1]', 'translation-sign'],
    ['rotate-about-point-expr', '[R, p0 + R*p0; 0, 1]', 'translation-sign'],
    ['rotate-about-point-expr', "[R', p0 - R'*p0; 0, 1]", 'passive'],
    ['rotate-about-barycenter-expr', '[R, R*(p1+p2+p3)/N - (p1+p2+p3)/N; 0, 1]', 'translation-sign'],
    ['inverse-srt-expr', "[(1/s)*R', -t; 0, 1]", 'translation-sign'],
    ['inverse-srt-expr', "[(1/s)*R', -(1/s)*R*t; 0, 1]", 'translation-sign'],
    ['inverse-srt-expr', "[s*R', -(1/s)*R'*t; 0, 1]", 'scale-not-inverted'],
    ['inverse-srt-expr', "[s*R', -s*R'*t; 0, 1]", 'scale-not-inverted'],
    ['inverse-srt-expr', "[R', -R'*t; 0, 1]", undefined],
    ['inverse-srt-expr', '[(1/s)*R, -(1/s)*R*t; 0, 1]', 'transposed'],
  ])('%s: %s is wrong (%s)', (id, answer, mistake) => {
    for (const v of verdicts(id, answer)) {
      expect(v.correct).toBe(false);
      expect(v.mistake).toBe(mistake);
    }
  });
  it('names what it cannot evaluate, at the field and in the verdict, never throwing', () => {
    const cases: [string, RegExp][] = [
      ['[R, p0 - ; 0, 1]', /character \d+/],
      ['[R, q0 - R*q0; 0, 1]', /Unknown name “q0”: the expression may use R, p0/],
      ['[R, p0 - R*p0]', /gives a 3×4, but a 4×4/],
      ['[R, p0*R; 0, 1]', /sizes do not match: 3×1 \* 3×3/],
      ['[R, p0; 0, 1, 2]', /same number of blocks: write 0 for a zero block/],
      ['[R, p0; 1, 1]', /blocks of the matrix do not fit/],
      ['eval("1")', /Unknown function “eval”/],
      ['R[1, 2]', /not part of these expressions/],
      ['p0 = 1; [R, p0; 0, 1]', /given by the statement/],
      ['f(x) = x', /not part of these expressions/],
      ['"text"', /not part/],
      ['inv([R, 0; 0, 0])', /singular/],
      ['[R, p0/0; 0, 1]', /division by zero/],
    ];
    for (const [text, message] of cases) {
      expect(expressionProblem('rotate-about-point-expr', text, 'en'), text).toMatch(message);
      const v = check(generate('rotate-about-point-expr', 3), text, 'en');
      expect(v).toMatchObject({ correct: false, mistake: 'malformed' });
      expect(v.message).toMatch(message);
    }
    expect(expressionProblem('rotate-about-point-expr', '[R, p0 - ; 0, 1]', 'fr')).toMatch(
      /illisible vers le caractère/,
    );
    expect(expressionProblem('rotate-about-point-expr', '[R, p0 - R*p0; 0, 1]', 'en')).toBeNull();
    expect(expressionProblem('quat-product', 'anything', 'en')).toBeNull();
    for (const bad of ['', '   ', 42, null, undefined, {}, ['R']])
      expect(check(generate('inverse-srt-expr', 1), bad)).toMatchObject({ correct: false, mistake: 'malformed' });
    expect(() => check(generate('inverse-srt-expr', 1), '('.repeat(5000) + 'R' + ')'.repeat(5000))).not.toThrow();
  });
  it('assembles blocks, a 0 standing for the zero block its place needs', () => {
    const run = compileExpression('[A, b; 0, 1]');
    const scope = new Map([
      ['A', matrix(2, 2, [1, 2, 3, 4])],
      ['b', column([5, 6])],
    ]);
    expect(run(scope, 3, 3)).toEqual({ ok: true, value: matrix(3, 3, [1, 2, 5, 3, 4, 6, 0, 0, 1]) });
    expect(compileExpression('[A, 0; 0, 1] * [1; 1; 1]')(scope, 3, 1)).toEqual({
      ok: true,
      value: matrix(3, 1, [3, 7, 1]),
    });
    expect(compileExpression("b' * b")(scope, 1, 1).ok).toBe(false); // a number, not the 1 × 1 asked
    expect(compileExpression('A^-1 * A')(scope, 2, 2)).toMatchObject({ ok: true });
  });
});
