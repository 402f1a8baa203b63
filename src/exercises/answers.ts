/**
 * An answer's shape and its comparison up to equivalence, by kind: q ≡ −q; an axis-angle or an
 * Euler triple by the rotation it gives (so (n, θ) ≡ (−n, −θ) ≡ (n, θ + 360°), and every triple of
 * the same rotation, at gimbal lock too); numbers and matrices entry by entry within TOLERANCE.
 */
import { DEG, mat3, quat, type EulerConvention, type Quat, type Vec3 } from '../math';
import type { Answer, AnswerKind, AxisAngleAnswer, Mistake } from './types';

/** Stated on the page: 4 typed decimals pass. */
export const TOLERANCE = 1e-3;
/** src/math's radians per degree, still read here by older callers. */
export { DEG };

const finite = (values: readonly unknown[]): values is number[] =>
  values.every((x) => typeof x === 'number' && Number.isFinite(x));
const LENGTH: Partial<Record<AnswerKind, number>> = { vec3: 3, quat: 4, mat3: 9, mat4: 16, euler: 3 };

/** The answer has the kind's shape with finite numbers (an axis-angle's axis not zero). */
export function wellFormed(kind: AnswerKind, answer: unknown): boolean {
  if (kind === 'number') return typeof answer === 'number' && Number.isFinite(answer);
  if (kind === 'expression') return typeof answer === 'string' && answer.trim().length > 0;
  if (kind === 'axisAngle') {
    const a = answer as AxisAngleAnswer | null;
    return (
      typeof a === 'object' &&
      a !== null &&
      Array.isArray(a.axis) &&
      a.axis.length === 3 &&
      finite(a.axis) &&
      finite([a.angleDeg]) &&
      Math.hypot(...a.axis) > 1e-9
    );
  }
  return Array.isArray(answer) && answer.length === LENGTH[kind] && finite(answer);
}

const maxDiff = (a: readonly number[], b: readonly number[]) => Math.max(...a.map((x, i) => Math.abs(x - b[i]!)));

/** The rotation an answer stands for, as a unit quaternion (axis-angle and Euler kinds). */
export function rotationOf(kind: 'axisAngle' | 'euler', answer: Answer, conv?: EulerConvention): Quat {
  if (kind === 'axisAngle') {
    const { axis, angleDeg } = answer as AxisAngleAnswer;
    return quat.fromAxisAngle(axis as unknown as Vec3, angleDeg * DEG);
  }
  const [a, b, c] = answer as readonly number[];
  return quat.fromMat3(mat3.fromEuler([a! * DEG, b! * DEG, c! * DEG], conv!));
}

/** Equal up to the kind's equivalence (both answers well formed). */
export function same(kind: AnswerKind, a: Answer, b: Answer, conv?: EulerConvention): boolean {
  switch (kind) {
    case 'number':
      return Math.abs((a as number) - (b as number)) <= TOLERANCE;
    case 'quat': {
      const p = a as readonly number[],
        q = b as readonly number[];
      return (
        Math.min(
          maxDiff(p, q),
          maxDiff(
            p,
            q.map((x) => -x),
          ),
        ) <= TOLERANCE
      );
    }
    case 'axisAngle':
    case 'euler': {
      const p = rotationOf(kind, a, conv),
        q = rotationOf(kind, b, conv);
      return (
        Math.min(
          maxDiff(p, q),
          maxDiff(
            p,
            q.map((x) => -x),
          ),
        ) <= TOLERANCE
      );
    }
    case 'expression':
      return a === b;
    default:
      return maxDiff(a as readonly number[], b as readonly number[]) <= TOLERANCE;
  }
}

/** The same direction as `unit` but another length (a unit value was asked): 'not-normalized'. */
export function onlyLengthWrong(kind: AnswerKind, answer: Answer, unit: Answer): boolean {
  if (kind !== 'quat' && kind !== 'vec3') return false;
  const v = answer as readonly number[];
  const length = Math.hypot(...v);
  if (length < 1e-9 || Math.abs(length - 1) <= TOLERANCE) return false;
  return same(
    kind,
    v.map((x) => x / length),
    unit,
  );
}

/** A 4×4 with the right linear block and last row but another translation: 'translation-sign'. */
export function onlyTranslationWrong(kind: AnswerKind, answer: Answer, right: Answer): boolean {
  if (kind !== 'mat4') return false;
  const a = answer as readonly number[],
    b = right as readonly number[];
  const keep = [0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15];
  return keep.every((k) => Math.abs(a[k]! - b[k]!) <= TOLERANCE);
}

/**
 * Slips any exercise of a kind may show, beyond its own list: `wrong` is the slip made on the right
 * answer; `read` undoes it on a given answer, so that every form of it is recognized (any split of
 * the angles at a gimbal lock, typed in radians).
 */
export const GENERIC: readonly {
  readonly mistake: Mistake;
  readonly kind: AnswerKind;
  wrong(right: Answer): Answer;
  read(given: Answer): Answer;
}[] = [
  // the lecture and three.js write q = (x, y, z, w); some texts and libraries put w first
  {
    mistake: 'scalar-first',
    kind: 'quat',
    wrong: (q) => {
      const [x, y, z, w] = q as readonly number[];
      return [w!, x!, y!, z!];
    },
    read: (q) => {
      const [w, x, y, z] = q as readonly number[];
      return [x!, y!, z!, w!];
    },
  },
  {
    mistake: 'degrees-radians',
    kind: 'euler',
    wrong: (a) => (a as readonly number[]).map((x) => x * DEG),
    read: (a) => (a as readonly number[]).map((x) => x / DEG),
  },
];
