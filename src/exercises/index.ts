/**
 * The exercises of the /exercises/ page (contract: exercises-api.md): `generate(id, seed)` is
 * deterministic; `check(instance, answer)` says correct up to equivalence and a tolerance, or
 * names the mistake; it never throws. Its result also gives the partial credit (credit.ts: `score`
 * in [0, 1], `entries`, the entries `off`, and `offMessage` where no mistake is named).
 */
import { GENERIC, onlyLengthWrong, onlyTranslationWrong, same, TOLERANCE, wellFormed } from './answers';
import { DEFINITIONS as CONTRACT, drawParams, isRight, type Definition } from './catalog';
import { BEYOND_CONTRACT } from './beyond-contract';
import { ORDER } from './order';
import { SYMBOLIC_DEFINITIONS } from './symbolic';
import { correctMessage, message, offMessage } from './messages';
import { partialCredit } from './credit';
import { seeded } from './random';
import type { Answer, AnswerKind, AxisAngleAnswer, Instance, Lang, Verdict } from './types';

export type { Answer, AnswerKind, AxisAngleAnswer, Instance, Lang, Mistake, Verdict } from './types';
export { TOLERANCE } from './answers';
export { ANGLE_TOLERANCE_DEG, partialCredit, type Credit } from './credit';
export { offMessage } from './messages';
export { ORDER } from './order';
export { toleranceNote } from './messages';
export { exampleInstance, expressionProblem } from './symbolic';

/** Every definition, in ORDER (for the tests and the page's texts). */
export const DEFINITIONS: readonly Definition[] = ORDER.flatMap((id) =>
  [...CONTRACT, ...BEYOND_CONTRACT, ...SYMBOLIC_DEFINITIONS].filter((d) => d.id === id),
);

/** Every exercise: its id, its answer's kind, and `angle` for a number that is an angle in degrees. */
export const EXERCISES: readonly { readonly id: string; readonly kind: AnswerKind; readonly angle?: true }[] =
  DEFINITIONS.map(({ id, kind, angle }) => ({ id, kind, ...(angle && { angle }) }));

function definition(id: string): Definition {
  const found = DEFINITIONS.find((d) => d.id === id);
  if (!found)
    throw new RangeError(
      `Unknown exercise “${String(id).slice(0, 40)}”: expected one of ${DEFINITIONS.map((d) => d.id).join(', ')}.`,
    );
  return found;
}

/**
 * The same id and seed always give the same instance, never one whose likely mistake is right. @throws RangeError for
 * an unknown id.
 */
export function generate(id: string, seed: number): Instance {
  const d = definition(id);
  // the id mixed in: a sheet's exercises at one seed draw different numbers
  const params = drawParams(d, seeded(seed ^ idHash(id)));
  return { id, seed, params, answer: d.answer(params) };
}

/** FNV-1a of the id: each exercise its own stream of numbers for the same seed. */
function idHash(id: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < id.length; i++) h = Math.imul(h ^ id.charCodeAt(i), 0x01000193);
  return h >>> 0;
}

type Judged = Pick<Verdict, 'correct' | 'mistake' | 'message'>;

/**
 * The verdict, with its partial credit (credit.ts): the score and the entries off, counted against the equivalent right
 * answer nearest to the given one, and said in words where no mistake was named.
 */
export function check(instance: Instance, answer: unknown, lang: Lang = 'en'): Verdict {
  const judged = judge(instance, answer, lang);
  const found = DEFINITIONS.find((d) => d.id === instance?.id);
  if (!found || judged.mistake === 'malformed')
    return { ...judged, score: 0, entries: found ? entryCount(found.kind) : 1, free: 0, off: [] };
  const conv = found.conv?.(instance.params);
  const credit = partialCredit(found.kind, answer as Answer, found.answer(instance.params), judged.correct, conv);
  const said = !judged.correct && !judged.mistake && credit.entries > 1;
  return { ...judged, ...credit, ...(said && { offMessage: offMessage(found.kind, credit.off, lang) }) };
}

function entryCount(kind: AnswerKind): number {
  return { number: 1, vec3: 3, quat: 4, mat3: 9, mat4: 16, euler: 3, axisAngle: 4, expression: 1 }[kind];
}

function judge(instance: Instance, answer: unknown, lang: Lang): Judged {
  const found = DEFINITIONS.find((d) => d.id === instance?.id);
  if (!found || !wellFormed(found.kind, answer)) {
    const zeroAxis =
      found?.kind === 'axisAngle' &&
      wellFormed('vec3', (answer as AxisAngleAnswer | null)?.axis) &&
      Math.hypot(...(answer as AxisAngleAnswer).axis) <= 1e-9;
    return { correct: false, mistake: 'malformed', message: message(zeroAxis ? 'zero-axis' : 'malformed', lang) };
  }
  const given = answer as Answer;
  try {
    if (found.judge) {
      const verdict = found.judge(instance, given);
      if (verdict.correct) return { correct: true, message: correctMessage(found.kind, lang) };
      return {
        correct: false,
        ...(verdict.mistake && { mistake: verdict.mistake }),
        message: verdict.message?.(lang) ?? message(verdict.mistake ?? 'wrong', lang),
      };
    }
    const conv = found.conv?.(instance.params);
    // an axis-angle's axis is asked unit: the right rotation with a longer axis is named, not passed
    if (found.kind === 'axisAngle' && Math.abs(Math.hypot(...(given as AxisAngleAnswer).axis) - 1) > TOLERANCE) {
      const rotation = same(found.kind, given, found.answer(instance.params), conv);
      return rotation
        ? { correct: false, mistake: 'not-normalized', message: message('not-normalized', lang) }
        : { correct: false, message: message('wrong', lang) };
    }
    if (isRight(found, instance.params, given)) return { correct: true, message: correctMessage(found.kind, lang) };
    for (const [mistake, wrong] of found.mistakes(instance.params)) {
      if (same(found.kind, given, wrong, conv))
        return { correct: false, mistake, message: found.explain?.[mistake]?.[lang] ?? message(mistake, lang) };
    }
    for (const g of GENERIC) {
      if (g.kind === found.kind && same(found.kind, g.read(given), found.answer(instance.params), conv))
        return { correct: false, mistake: g.mistake, message: message(g.mistake, lang) };
    }
    if (onlyLengthWrong(found.kind, given, found.answer(instance.params)))
      return { correct: false, mistake: 'not-normalized', message: message('not-normalized', lang) };
    if (onlyTranslationWrong(found.kind, given, found.answer(instance.params)))
      return { correct: false, mistake: 'translation-sign', message: message('translation-sign', lang) };
  } catch {
    // an answer the math refuses (e.g. an axis of zero length) is not of the right shape
    return { correct: false, mistake: 'malformed', message: message('malformed', lang) };
  }
  return { correct: false, message: message('wrong', lang) };
}
