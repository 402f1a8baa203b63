/**
 * The contract's 14 texts against the engine: each solution ends on the answer `check` compares
 * with (as the statement's helpers print it), each statement shows every number of its instance, no
 * hint gives the answer away, and the links open the pages at this instance's rotation.
 */
import { describe, expect, it } from 'vitest';
import { generate, type AxisAngleAnswer } from '../../src/exercises';
import { euler, mat3, quat, type EulerConvention, type Quat, type Vec3 } from '../../src/math';
import { CONTRACT_TEXTS } from '../../src/pages/exercises/texts/contract';
import { taitBryanEntries } from '../../src/pages/exercises/texts/contract-euler';
import { tdeg, tmFlat, tn, tt } from '../../src/pages/exercises/texts/format';
import type { Lang } from '../../src/i18n';

const IDS = [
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
const SEEDS = Array.from({ length: 50 }, (_, i) => i + 1);
const LANGS: readonly Lang[] = ['en', 'fr'];
const DEG = Math.PI / 180;

/** The ways the answer may be printed: one string, or alternatives (q or −q), every piece of which must appear. */
function answerForms(id: string, answer: unknown, lang: Lang): string[][] {
  switch (id) {
    case 'rotate-about-point':
    case 'rotate-about-barycenter':
    case 'inverse-srt':
    case 'view-matrix':
    case 'normal-matrix':
      return [[tmFlat(answer as number[], lang)]];
    case 'euler-to-quat':
    case 'quat-product':
    case 'rotation-between':
    case 'slerp': {
      const q = answer as number[];
      return [
        [tt(q, lang)],
        [
          tt(
            q.map((x) => -x),
            lang,
          ),
        ],
      ];
    }
    case 'rodrigues':
    case 'arcball-project':
      return [[tt(answer as number[], lang)]];
    case 'matrix-to-euler':
      return [(answer as number[]).map((x) => tdeg(x, lang))];
    case 'quat-to-axis-angle': {
      const { axis, angleDeg } = answer as AxisAngleAnswer;
      return [[tt(axis, lang), `\\theta = ${tdeg(angleDeg, lang)}`]];
    }
    case 'gimbal-lock':
      return [[`\\beta = ${tdeg(answer as number, lang)}`]];
    default:
      throw new Error(`no form for ${id}`);
  }
}

/** Every number and string of the params, deep. */
function leaves(value: unknown): (number | string)[] {
  if (typeof value === 'number' || typeof value === 'string') return [value];
  if (Array.isArray(value)) return value.flatMap(leaves);
  if (value && typeof value === 'object') return Object.values(value).flatMap(leaves);
  return [];
}

const close = (a: readonly number[], b: readonly number[], tol = 1e-8) => a.every((x, i) => Math.abs(x - b[i]!) < tol);
const numbers = (s: string) => s.split(',').map(Number) as unknown as Vec3;

describe('the contract’s texts', () => {
  it('cover the 14 ids of the contract, and only those', () => {
    expect(Object.keys(CONTRACT_TEXTS).sort()).toEqual([...IDS].sort());
  });

  describe.each(IDS)('%s', (id) => {
    const text = CONTRACT_TEXTS[id]!;
    it('ends its solution on the engine’s answer, to 4 decimals (seeds 1…50)', () => {
      for (const seed of SEEDS) {
        const { params, answer } = generate(id, seed);
        for (const lang of LANGS) {
          const last = text.solution(params, lang).at(-1)!;
          const shown = answerForms(id, answer, lang).some((pieces) => pieces.every((piece) => last.includes(piece)));
          expect(shown, `seed ${seed} ${lang}: “${last}” should show ${JSON.stringify(answer)}`).toBe(true);
        }
      }
    });
    it('shows every number of the instance in its statement, and no hint gives the answer', () => {
      for (const seed of SEEDS) {
        const { params, answer } = generate(id, seed);
        for (const lang of LANGS) {
          const statement = text.statement(params, lang);
          for (const leaf of leaves(params)) {
            const printed = typeof leaf === 'number' ? tn(leaf, lang) : leaf;
            expect(statement, `seed ${seed} ${lang}: ${printed}`).toContain(printed);
          }
          if (id === 'gimbal-lock') continue; // its answer (0° or 90°) is a plain number any hint may contain
          for (const hint of text.hints(params, lang)) {
            for (const pieces of answerForms(id, answer, lang))
              expect(
                pieces.every((piece) => hint.includes(piece)),
                `seed ${seed} ${lang}: ${hint}`,
              ).toBe(false);
          }
        }
      }
    });
  });

  it('reads the Euler angles of a matrix from the entries its solution names, in all 12 Tait-Bryan conventions', () => {
    const angles: Vec3 = [0.7, -0.4, 2.1];
    for (const conv of euler.CONVENTIONS.filter((c) => new Set(c.toUpperCase()).size === 3)) {
      const R = mat3.toRows(mat3.fromEuler(angles, conv));
      const [a, b, c] = angles,
        { sb, sa, ca, sc, cc } = taitBryanEntries(conv);
      const entry = (x: { row: number; col: number; sign: number }) => x.sign * R[x.row]![x.col]!;
      expect([entry(sb), entry(sa), entry(ca), entry(sc), entry(cc)], conv).toEqual(
        [
          Math.sin(b),
          Math.sin(a) * Math.cos(b),
          Math.cos(a) * Math.cos(b),
          Math.sin(c) * Math.cos(b),
          Math.cos(c) * Math.cos(b),
        ].map((x) => expect.closeTo(x, 12)),
      );
    }
  });

  it('opens the transforms and interpolation pages at the instance’s own rotations (Euler angles converted from R and q)', () => {
    for (const seed of SEEDS) {
      for (const id of ['rotate-about-point', 'rotate-about-barycenter', 'inverse-srt']) {
        const { params } = generate(id, seed);
        const { query } = CONTRACT_TEXTS[id]!.concept(params);
        expect(
          close(
            [
              ...mat3.fromEuler(
                numbers(query.euler!).map((x) => x * DEG) as unknown as Vec3,
                query.conv as EulerConvention,
              ),
            ],
            params.R as number[],
          ),
          `${id} ${seed}`,
        ).toBe(true);
      }
      const { params } = generate('slerp', seed);
      const { query } = CONTRACT_TEXTS.slerp!.concept(params);
      const q = (name: string) => quat.fromEuler(numbers(query[name]!).map((x) => x * DEG) as unknown as Vec3, 'XYZ');
      expect(
        quat.equals(q('from'), params.q1 as Quat, 1e-8) &&
          quat.equals(q('to'), params.q2 as Quat, 1e-8) &&
          query.shortest === '1',
        `slerp ${seed}`,
      ).toBe(true);
    }
  });
});
