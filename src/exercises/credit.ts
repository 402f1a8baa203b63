/**
 * Partial credit: which entries of a wrong answer are off, and a score in [0, 1], counted against the equivalent right
 * answer nearest to the student's — equivalence first, then entries. The score is entries right / entries, less the
 * entries an answer of zeros would have right on that same form (`free`: the 0s of a matrix, a 4×4's last row):
 * (right − free) / (entries − free), at least 0, so that typing zeros earns nothing. The entries:
 * - number: 1 entry; vec3: 3; quat: 4, against q or −q; mat3: 9; mat4: 16 (its last row too);
 * - euler: its 3 angles, against every triple of the rotation (both branches; at a gimbal lock, the split of the
 *   locked angles that keeps the student's first or last angle); angles compared modulo 360°;
 * - axisAngle: 4 entries, the axis' 3 components and the angle, against (n, θ) or (−n, −θ), the angle modulo 360°;
 * - expression: 1 entry, the whole formula (right or not).
 * An entry is right within TOLERANCE (10⁻³), an angle within ANGLE_TOLERANCE_DEG. "Nearest" is the form on which the
 * most entries are right, ties broken by the smaller sum of squared differences. A wrong answer never scores 1: when
 * every entry is within its tolerance but the whole is not (the small errors add up), the entry furthest off is off.
 */
import { rotationOf, TOLERANCE } from './answers';
import type { Answer, AnswerKind, AxisAngleAnswer } from './types';
import type { EulerConvention } from '../math';

/**
 * An angle entry (degrees) is right to within 0.1°: about what 10⁻³ on a quaternion's component allows (2 asin 10⁻³ ≈
 * 0.115°).
 */
export const ANGLE_TOLERANCE_DEG = 0.1;

export interface Credit {
  /** (Entries right − free) / (entries − free), in [0, 1]; 1 only when right. */
  readonly score: number;
  /** How many entries the answer has (9 for a 3×3). */
  readonly entries: number;
  /** Of a wrong answer, the entries an answer of zeros would have right too (not credited); 0 for a right one. */
  readonly free: number;
  /**
   * The entries off, as indices into the answer's numbers in order (row-major for a matrix; for an axis-angle 0–2 the
   * axis, 3 the angle), ascending.
   */
  readonly off: readonly number[];
}

/** An answer as its entries, and which of them are angles in degrees (compared modulo 360°). */
function entriesOf(kind: AnswerKind, a: Answer): { values: number[]; angles: boolean } {
  if (kind === 'number') return { values: [a as number], angles: false };
  if (kind === 'axisAngle') {
    const { axis, angleDeg } = a as AxisAngleAnswer;
    return { values: [...axis, angleDeg], angles: false };
  }
  return { values: [...(a as readonly number[])], angles: kind === 'euler' };
}

/** The difference of two angles in degrees, in [0°, 180°]. */
export const angleGapDeg = (a: number, b: number): number => Math.abs(((((a - b) % 360) + 540) % 360) - 180);

/** Each entry's gap to the form's, divided by its tolerance: ≤ 1 is right. */
function gaps(kind: AnswerKind, given: Answer, form: Answer): number[] {
  const g = entriesOf(kind, given).values,
    f = entriesOf(kind, form).values;
  return g.map((x, i) => {
    const angle = kind === 'euler' || (kind === 'axisAngle' && i === 3);
    return angle ? angleGapDeg(x, f[i]!) / ANGLE_TOLERANCE_DEG : Math.abs(x - f[i]!) / TOLERANCE;
  });
}

/** The equivalent right forms a given answer is compared with (see the file's comment). */
export function equivalentForms(kind: AnswerKind, right: Answer, given: Answer, conv?: EulerConvention): Answer[] {
  if (kind === 'quat') return [right, (right as readonly number[]).map((x) => -x)];
  if (kind === 'axisAngle') {
    const { axis, angleDeg } = right as AxisAngleAnswer;
    return [right, { axis: axis.map((x) => -x), angleDeg: -angleDeg }];
  }
  if (kind !== 'euler' || !conv) return [right];
  const [a, b, c] = right as readonly number[];
  const [ga, , gc] = given as readonly number[];
  const branches = [
    [a!, b!, c!],
    [a! + 180, 180 - b!, c! + 180], // Tait-Bryan's other branch
    [a! + 180, -b!, c! + 180], // proper Euler's
  ];
  // at a lock only α ± γ is fixed: the split that keeps the student's α, or γ, as the rotation allows
  const splits = branches.flatMap(([x, y, z]) =>
    [1, -1].flatMap((s) => [
      [ga!, y!, z! + s * (ga! - x!)],
      [x! + s * (gc! - z!), y!, gc!],
    ]),
  );
  const q = rotationOf('euler', right, conv);
  // exactly the rotation (to rounding), not within the check's tolerance: a form 0.3° away would take the credit
  return [...branches, ...splits].filter((form) => {
    const p = rotationOf('euler', form, conv);
    return Math.min(...[1, -1].map((sign) => Math.max(...p.map((x, i) => Math.abs(x - sign * q[i]!))))) <= 1e-9;
  });
}

/**
 * The entries off and the score of `given` against the nearest of the right answer's equivalent forms. `correct` is
 * the check's verdict: a right answer scores 1, a wrong one less (see the file's comment).
 */
export function partialCredit(
  kind: AnswerKind,
  given: Answer,
  right: Answer,
  correct: boolean,
  conv?: EulerConvention,
): Credit {
  if (kind === 'expression') return { score: correct ? 1 : 0, entries: 1, free: 0, off: correct ? [] : [0] };
  const scored = equivalentForms(kind, right, given, conv).map((form) => {
    const g = gaps(kind, given, form);
    return { form, g, right: g.filter((x) => x <= 1).length, spread: g.reduce((s, x) => s + x * x, 0) };
  });
  const n = scored[0]!.g.length;
  if (correct) return { score: 1, entries: n, free: 0, off: [] };
  const best = scored.reduce((a, b) => (b.right > a.right || (b.right === a.right && b.spread < a.spread) ? b : a));
  let off = best.g.flatMap((x, i) => (x > 1 ? [i] : []));
  if (off.length === 0) off = [best.g.indexOf(Math.max(...best.g))];
  const free = gaps(kind, zerosOf(kind, n), best.form).filter((x) => x <= 1).length;
  return { score: n > free ? Math.max(0, n - off.length - free) / (n - free) : 0, entries: n, free, off };
}

/** An answer of zeros of the kind (what typing 0 in every field gives). */
function zerosOf(kind: AnswerKind, n: number): Answer {
  if (kind === 'number') return 0;
  if (kind === 'axisAngle') return { axis: [0, 0, 0], angleDeg: 0 };
  return Array.from({ length: n }, () => 0);
}
