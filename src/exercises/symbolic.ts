/**
 * The lecture's three affine exercises answered as expressions in the statement's symbols
 * (`[R, p0 - R*p0; 0, 1]`, `[(1/s)*R', -(1/s)*R'*t; 0, 1]`): an expression is right when it gives the
 * numeric exercise's answer at several random instances, and a named mistake when it gives that
 * mistake at all of them (`R*p0 - p0`: the translation's sign).
 */
import type { Vec3 } from '../math';
import { onlyTranslationWrong, same } from './answers';
import {
  DEFINITIONS as CONTRACT,
  drawParams,
  exactRotation,
  rows,
  smallVec,
  type Definition,
  type Judgement,
  type Params,
} from './catalog';
import { column, compileExpression, IDENTITY3, matrix, type Evaluation, type Value } from './expression';
import { seeded, type Random } from './random';
import type { Instance, Lang } from './types';

interface Symbolic {
  readonly id: string;
  /** The numeric exercise whose answer and mistakes the expression must give. */
  readonly numeric: Definition;
  readonly draw: (r: Random) => Params;
  readonly symbols: readonly string[];
  readonly scope: (numeric: Params) => ReadonlyMap<string, Value>;
  readonly canonical: string;
  /** The size of a matrix the expression may not invert (the statement forbids inv of the 4×4). */
  readonly noInverseOf?: number;
}

const numeric = (id: string) => CONTRACT.find((d) => d.id === id)!;
const mat3Value = (values: unknown) => matrix(3, 3, values as number[]);
/** The instances an expression is evaluated at: enough that a wrong one cannot agree by chance. */
const DRAWS = 4;

const SYMBOLIC: readonly Symbolic[] = [
  {
    id: 'rotate-about-point-expr',
    numeric: numeric('rotate-about-point'),
    draw: (r) => numeric('rotate-about-point').make(r),
    symbols: ['R', 'p0', 'I'],
    scope: (p) =>
      new Map([
        ['R', mat3Value(p.R)],
        ['p0', column(p.p0 as Vec3)],
        ['I', IDENTITY3],
      ]),
    canonical: '[R, p0 - R*p0; 0, 1]',
  },
  {
    id: 'rotate-about-barycenter-expr',
    numeric: numeric('rotate-about-barycenter'),
    draw: (r) => ({ R: rows(exactRotation(r)), points: [smallVec(r, -4, 4), smallVec(r, -4, 4), smallVec(r, -4, 4)] }),
    symbols: ['R', 'p1', 'p2', 'p3', 'N', 'I'],
    scope: (p) =>
      new Map<string, Value>([
        ['R', mat3Value(p.R)],
        ...(p.points as Vec3[]).map((q, i) => [`p${i + 1}`, column(q)] as [string, Value]),
        ['N', 3],
        ['I', IDENTITY3],
      ]),
    canonical: '[R, (p1 + p2 + p3)/N - R*(p1 + p2 + p3)/N; 0, 1]',
  },
  {
    id: 'inverse-srt-expr',
    numeric: numeric('inverse-srt'),
    draw: (r) => numeric('inverse-srt').make(r),
    symbols: ['s', 'R', 't', 'I'],
    scope: (p) =>
      new Map<string, Value>([
        ['s', p.s as number],
        ['R', mat3Value(p.R)],
        ['t', column(p.t as Vec3)],
        ['I', IDENTITY3],
      ]),
    canonical: "[(1/s)*R', -(1/s)*R'*t; 0, 1]",
    noInverseOf: 4,
  },
];

/**
 * The same numeric instances for every check of one instance (they depend on its seed only), none where a mistake would
 * pass.
 */
function draws(s: Symbolic, seed: number): Params[] {
  return Array.from({ length: DRAWS }, (_, k) =>
    drawParams({ ...s.numeric, make: s.draw }, seeded(1_000_003 * (k + 1) + seed)),
  );
}

function evaluations(s: Symbolic, seed: number, text: string): { params: Params; result: Evaluation }[] {
  const run = compileExpression(text, s.noInverseOf === undefined ? {} : { noInverseOf: s.noInverseOf });
  return draws(s, seed).map((params) => ({ params, result: run(s.scope(params), 4, 4) }));
}

function judge(s: Symbolic, instance: Instance, text: string): Judgement {
  const results = evaluations(s, instance.seed, text);
  const problem = results.find((e) => !e.result.ok);
  if (problem && !problem.result.ok) return { correct: false, mistake: 'malformed', message: problem.result.message };
  const values = results.map((e) => (e.result.ok ? [...e.result.value.data] : []));
  if (results.every((e, k) => same('mat4', values[k]!, s.numeric.answer(e.params)))) return { correct: true };
  const lists = results.map((e) => s.numeric.mistakes(e.params));
  const named = lists[0]!.findIndex((_, i) => lists.every((list, k) => same('mat4', values[k]!, list[i]![1])));
  if (named >= 0) return { correct: false, mistake: lists[0]![named]![0] };
  return results.every((e, k) => onlyTranslationWrong('mat4', values[k]!, s.numeric.answer(e.params)))
    ? { correct: false, mistake: 'translation-sign' }
    : { correct: false };
}

export const SYMBOLIC_DEFINITIONS: readonly Definition[] = SYMBOLIC.map((s) => ({
  id: s.id,
  kind: 'expression',
  make: () => ({ symbols: [...s.symbols] }),
  answer: () => s.canonical,
  mistakes: () => [],
  judge: (instance: Instance, answer: unknown) => judge(s, instance, answer as string),
}));

/**
 * What is wrong with a typed expression, said at the field; null when it can be checked (or `id` is not an expression
 * exercise).
 */
export function expressionProblem(id: string, text: string, lang: Lang): string | null {
  const s = SYMBOLIC.find((x) => x.id === id);
  if (!s || text.trim() === '') return null;
  const [first] = evaluations(s, 1, text);
  return first!.result.ok ? null : first!.result.message(lang);
}

/** One numeric instance of an expression exercise, for a statement's example or a solution's check. */
export function exampleInstance(id: string, seed: number): Params | null {
  const s = SYMBOLIC.find((x) => x.id === id);
  return s ? draws(s, seed)[0]! : null;
}
