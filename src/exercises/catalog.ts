/**
 * Every exercise: how its parameters are drawn (nice: whole degrees, small integers, never
 * degenerate unless that is the point), its right answer from src/math, and the wrong answers a
 * student is likely to give, each built from the right one and named.
 */
import {
  arcball,
  axisAngle,
  camera,
  DEG,
  euler,
  mat3,
  mat4,
  quat,
  vec3,
  type EulerConvention,
  type Mat3,
  type Quat,
  type Vec3,
} from '../math';
import { GENERIC, same, TOLERANCE } from './answers';
import type { Random } from './random';
import type { Answer, AnswerKind, AxisAngleAnswer, Instance, Lang, Mistake } from './types';

export type Params = Record<string, unknown>;

export interface Definition {
  readonly id: string;
  readonly kind: AnswerKind;
  /** A `number` answer that is an angle, in degrees (its field takes `°`, `rad` and `pi/2 rad` as the others do). */
  readonly angle?: true;
  make(random: Random): Params;
  answer(params: Params): Answer;
  /** Likely wrong answers, most specific first: the first that matches names the mistake. */
  mistakes(params: Params): readonly (readonly [Mistake, Answer])[];
  /** The convention an Euler answer is read in. */
  conv?(params: Params): EulerConvention;
  /** For exercises with several right answers that are not one equivalence class (a locking angle). */
  accepts?(params: Params, answer: Answer): boolean;
  /** An instance where a listed mistake gives the right answer is meant (drawParams keeps it). */
  readonly coincidenceIsThePoint?: boolean;
  /**
   * A mistake's sentence for this exercise, where the general one would not fit its answer (a vector, not a matrix).
   */
  explain?: Partial<Record<Mistake, Readonly<Record<Lang, string>>>>;
  /** The whole verdict, for answers not compared by value (an expression, evaluated at instances). */
  judge?(instance: Instance, answer: Answer): Judgement;
}

export type Judgement =
  | { readonly correct: true }
  | { readonly correct: false; readonly mistake?: Mistake; readonly message?: (lang: Lang) => string };

export const rows = (m: Mat3 | ReturnType<typeof mat4.identity>): number[] => [...m];
export const TAIT_BRYAN = euler.CONVENTIONS.filter((c) => new Set(c.toUpperCase()).size === 3);
/** Unit axes with small integer coordinates: (1, 2, 2)/3 is nicer to type than a random direction. */
export const AXES: readonly Vec3[] = (
  [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 2, 2],
    [2, 1, 2],
    [2, -2, 1],
    [1, -2, 2],
    [0, 3, 4],
    [4, 0, 3],
    [3, 4, 0],
  ] as Vec3[]
).map((v) => vec3.normalize(v));
export const smallVec = (r: Random, min = -3, max = 3): Vec3 => [r.int(min, max), r.int(min, max), r.int(min, max)];
export const nonZeroVec = (r: Random): Vec3 => {
  for (;;) {
    const v = smallVec(r);
    if (vec3.length(v) > 0) return v;
  }
};
export const angleDeg = (r: Random) => r.pick([-1, 1]) * r.int(10, 170);
export const niceQuat = (r: Random): Quat => quat.fromAxisAngle(r.pick(AXES), angleDeg(r) * DEG);

/**
 * Unit quaternions with one-decimal components (x² + y² + z² + w² = n² over n²): typed exactly, so a
 * product or a dot product of them is exact too, and their rotation matrices have two-decimal entries.
 */
const RATIONAL: readonly (readonly [number, number, number, number, number])[] = [
  [1, 1, 1, 1, 2],
  [0, 0, 3, 4, 5],
  [1, 2, 2, 4, 5],
  [1, 1, 7, 7, 10],
  [1, 3, 3, 9, 10],
  [1, 5, 5, 7, 10],
];

/** A rational unit quaternion: one of RATIONAL's, its components permuted and signed at random. */
export function rationalQuat(r: Random): Quat {
  const [a, b, c, d, n] = r.pick(RATIONAL);
  const rest = [a, b, c, d];
  const out: number[] = [];
  while (rest.length > 0) out.push(rest.splice(r.int(0, rest.length - 1), 1)[0]! * r.pick([-1, 1]));
  return out.map((x) => x / n + 0) as unknown as Quat; // + 0: no −0
}

/**
 * A rotation a statement prints exactly (entries of at most 2 decimals, from a rational quaternion),
 * so that a student computing from the printed R finds the engine's numbers, even after a 1/s = 4;
 * neither a half turn (Rᵀ = R: the passive form would be right) nor nearly I.
 */
export function exactRotation(r: Random): Mat3 {
  for (;;) {
    const q = rationalQuat(r);
    if (Math.abs(q[3]) >= 0.1 && Math.abs(q[3]) <= 0.95)
      return mat3.fromRows(
        chunk(
          rows(mat3.fromQuat(q)).map((x) => Math.round(x * 1e6) / 1e6 + 0),
          3,
        ),
      ); // drop 1e-16 noise
  }
}
export const eulerDeg = (r: Random, conv: EulerConvention): Vec3 => {
  const [lo, hi] = euler.middleAngleRange(conv).map((x) => x / DEG) as [number, number];
  return [r.int(-170, 170), r.int(Math.ceil(lo) + 15, Math.floor(hi) - 15), r.int(-170, 170)];
};
export const toRad = (v: readonly number[]): Vec3 => [v[0]! * DEG, v[1]! * DEG, v[2]! * DEG];
export const toDeg = (v: readonly number[]): Vec3 => [v[0]! / DEG, v[1]! / DEG, v[2]! / DEG];
/** The factors multiplied the other way: XYZ = Rx Ry Rz becomes Rz Ry Rx, which is the extrinsic xyz. */
export const reversedConv = (c: EulerConvention): EulerConvention =>
  (c === c.toUpperCase() ? c.toLowerCase() : c.toUpperCase()) as EulerConvention;

/** [A, t; 0 0 0 1] as 16 numbers. */
export const affine = (A: Mat3, t: Vec3): number[] => rows(mat4.compose(t, A));

export function aboutPoint(R: Mat3, p0: Vec3): readonly (readonly [Mistake, Answer])[] {
  const Rp = mat3.transformVector(R, p0);
  const right = affine(R, vec3.sub(p0, Rp));
  return [
    ['translation-sign', affine(R, vec3.sub(Rp, p0))], // T(−p0) R T(p0): also the factors reversed, named by its sign
    ['translation-sign', affine(R, vec3.add(p0, Rp))],
    ['translation-sign', affine(R, p0)],
    ['translation-sign', affine(R, vec3.scale(p0, -1))],
    ['passive', affine(mat3.transpose(R), vec3.sub(p0, mat3.transformVector(mat3.transpose(R), p0)))],
    ['transposed', transpose4(right)],
  ];
}
export const chunk = (values: readonly number[], n: number): number[][] =>
  Array.from({ length: values.length / n }, (_, i) => values.slice(i * n, i * n + n));

export const DEFINITIONS: readonly Definition[] = [
  {
    id: 'rotate-about-point',
    kind: 'mat4',
    make: (r) => ({ R: rows(exactRotation(r)), p0: nonZeroVec(r) }),
    answer: (p) => {
      const R = mat3.fromRows(chunk(p.R as number[], 3));
      const p0 = p.p0 as Vec3;
      return affine(R, vec3.sub(p0, mat3.transformVector(R, p0)));
    },
    mistakes: (p) => aboutPoint(mat3.fromRows(chunk(p.R as number[], 3)), p.p0 as Vec3),
  },
  {
    id: 'rotate-about-barycenter',
    kind: 'mat4',
    make: (r) => ({ R: rows(exactRotation(r)), points: Array.from({ length: r.int(3, 5) }, () => smallVec(r, -4, 4)) }),
    answer: (p) => {
      const R = mat3.fromRows(chunk(p.R as number[], 3));
      const c = mean(p.points as Vec3[]);
      return affine(R, vec3.sub(c, mat3.transformVector(R, c)));
    },
    mistakes: (p) => aboutPoint(mat3.fromRows(chunk(p.R as number[], 3)), mean(p.points as Vec3[])),
  },
  {
    id: 'inverse-srt',
    kind: 'mat4',
    make: (r) => ({ s: r.pick([0.5, 2, 3, 4, 0.25]), R: rows(exactRotation(r)), t: nonZeroVec(r) }),
    answer: (p) => inverseSrt(p, (R) => mat3.transpose(R), 1),
    mistakes: (p) => {
      const s = p.s as number,
        R = mat3.fromRows(chunk(p.R as number[], 3)),
        t = p.t as Vec3;
      const A = scale3(mat3.transpose(R), 1 / s),
        sA = scale3(mat3.transpose(R), s);
      return [
        ['scale-not-inverted', affine(sA, vec3.scale(mat3.transformVector(sA, t), -1))], // s where 1/s is meant, in both blocks
        ['scale-not-inverted', affine(sA, vec3.scale(mat3.transformVector(A, t), -1))],
        ['translation-not-scaled', affine(A, vec3.scale(mat3.transformVector(mat3.transpose(R), t), -1))], // −Rᵀ t: the 1/s forgotten (first: when Rᵀ t = t it is also −t, and the 1/s is what is missing)
        ['translation-sign', affine(A, vec3.scale(t, -1))],
        ['translation-sign', affine(A, mat3.transformVector(A, t))],
        ['transposed', inverseSrt(p, (M) => M, 1)],
      ];
    },
  },
  {
    id: 'euler-to-quat',
    kind: 'quat',
    make: (r) => {
      const conv = r.pick(TAIT_BRYAN);
      return { conv, anglesDeg: eulerDeg(r, conv) };
    },
    answer: (p) => [...quat.fromEuler(toRad(p.anglesDeg as Vec3), p.conv as EulerConvention)],
    mistakes: (p) => {
      const conv = p.conv as EulerConvention,
        a = p.anglesDeg as Vec3,
        q = quat.fromEuler(toRad(a), conv);
      return [
        ['reversed-order', [...quat.fromEuler(toRad(a), reversedConv(conv))]],
        ['passive', [...quat.conjugate(q)]],
        ['degrees-radians', [...quat.fromEuler(a, conv)]],
      ];
    },
  },
  {
    id: 'matrix-to-euler',
    kind: 'euler',
    make: (r) => {
      const conv = r.pick(TAIT_BRYAN);
      return { conv, R: rows(mat3.fromEuler(toRad(eulerDeg(r, conv)), conv)) };
    },
    answer: (p) => toDeg(euler.fromMat3(mat3.fromRows(chunk(p.R as number[], 3)), p.conv as EulerConvention)),
    conv: (p) => p.conv as EulerConvention,
    mistakes: (p) => {
      const conv = p.conv as EulerConvention,
        R = mat3.fromRows(chunk(p.R as number[], 3));
      const right = euler.fromMat3(R, conv);
      return [
        ['passive', toDeg(euler.fromMat3(mat3.transpose(R), conv))],
        ['reversed-order', toDeg(euler.fromMat3(R, reversedConv(conv)))],
        ['degrees-radians', [...right]],
      ];
    },
  },
  {
    id: 'quat-to-axis-angle',
    kind: 'axisAngle',
    make: (r) => ({ q: [...niceQuat(r)] }),
    answer: (p) => {
      const { axis, angle } = axisAngle.fromQuat(p.q as Quat);
      return { axis: [...axis], angleDeg: angle / DEG };
    },
    mistakes: (p) => {
      const { axis, angle } = axisAngle.fromQuat(p.q as Quat);
      return [
        ['passive', { axis: [...axis], angleDeg: -angle / DEG }],
        ['degrees-radians', { axis: [...axis], angleDeg: angle }],
        ['not-normalized', { axis: vec3.scale(axis, 2), angleDeg: angle / DEG }],
      ];
    },
  },
  {
    id: 'quat-product',
    kind: 'quat',
    make: (r) => {
      for (;;) {
        const q1 = niceQuat(r),
          q2 = niceQuat(r);
        if (!quat.equals(quat.multiply(q1, q2), quat.multiply(q2, q1), 1e-2)) return { q1: [...q1], q2: [...q2] };
      }
    },
    answer: (p) => [...quat.multiply(p.q1 as Quat, p.q2 as Quat)],
    mistakes: (p) => [['reversed-order', [...quat.multiply(p.q2 as Quat, p.q1 as Quat)]]],
  },
  {
    id: 'rodrigues',
    kind: 'vec3',
    make: (r) => {
      const axis = r.pick(AXES);
      for (;;) {
        const v = nonZeroVec(r);
        if (vec3.length(vec3.cross(axis, v)) > 0.5) return { axis, angleDeg: angleDeg(r), v };
      }
    },
    answer: (p) => [...quat.rotate(quat.fromAxisAngle(p.axis as Vec3, (p.angleDeg as number) * DEG), p.v as Vec3)],
    mistakes: (p) => [
      ['passive', [...quat.rotate(quat.fromAxisAngle(p.axis as Vec3, -(p.angleDeg as number) * DEG), p.v as Vec3)]],
      ['degrees-radians', [...quat.rotate(quat.fromAxisAngle(p.axis as Vec3, p.angleDeg as number), p.v as Vec3)]],
      ['slide-k-squared', kSquaredSlide(p.axis as Vec3, (p.angleDeg as number) * DEG, p.v as Vec3)],
    ],
  },
  {
    id: 'rotation-between',
    kind: 'quat',
    make: (r) => {
      for (;;) {
        const u1 = nonZeroVec(r),
          u2 = nonZeroVec(r);
        const c = vec3.dot(u1, u2) / (vec3.length(u1) * vec3.length(u2));
        if (Math.abs(c) < 0.95) return { u1, u2 };
      }
    },
    answer: (p) => [...quat.rotationBetween(p.u1 as Vec3, p.u2 as Vec3)],
    mistakes: (p) => [['passive', [...quat.rotationBetween(p.u2 as Vec3, p.u1 as Vec3)]]],
  },
  {
    id: 'slerp',
    kind: 'quat',
    make: (r) => {
      for (;;) {
        const q1 = niceQuat(r),
          q2 = niceQuat(r);
        // the long way round must differ: q1·q2 away from 0 and the pair away from equal
        if (Math.abs(quat.dot(q1, q2)) > 0.2 && Math.abs(quat.dot(q1, q2)) < 0.95)
          return {
            q1: [...q1],
            q2: [...(r.next() < 0.5 ? q2 : quat.negate(q2))],
            t: r.pick([0.25, 0.75, 0.3, 0.6, 0.4]),
          }; // not 0.5, where q(t) and q(1 − t) meet
      }
    },
    answer: (p) => [...quat.slerp(p.q1 as Quat, p.q2 as Quat, p.t as number)],
    mistakes: (p) => {
      const q1 = p.q1 as Quat,
        q2 = p.q2 as Quat,
        t = p.t as number;
      const lerp = q1.map((x, i) => (1 - t) * x + t * (quat.dot(q1, q2) < 0 ? -q2[i]! : q2[i]!));
      const far = quat.dot(q1, q2) < 0 ? q2 : quat.negate(q2); // the far side of q2, whichever sign it was given with
      return [
        ['long-path', [...quat.slerp(q1, far, t, false)]],
        ['swapped-t', [...quat.slerp(q1, q2, 1 - t)]],
        ['nlerp', [...quat.nlerp(q1, q2, t)]], // an instance where it passes for SLERP is drawn again (drawParams)
        ['not-normalized', lerp],
      ];
    },
  },
  {
    id: 'view-matrix',
    kind: 'mat4',
    make: (r) => {
      for (;;) {
        const eye = nonZeroVec(r),
          target = smallVec(r, -1, 1);
        const d = vec3.sub(target, eye);
        if (vec3.length(d) > 1 && vec3.length(vec3.cross(vec3.normalize(d), [0, 1, 0])) > 0.3)
          return { eye, target, up: [0, 1, 0] };
      }
    },
    answer: (p) => rows(camera.lookAt(p.eye as Vec3, p.target as Vec3, p.up as Vec3)),
    mistakes: (p) => {
      const view = camera.lookAt(p.eye as Vec3, p.target as Vec3, p.up as Vec3);
      const O = mat3.transpose(mat4.linearPart(view));
      return [
        ['passive', rows(camera.frame(p.eye as Vec3, p.target as Vec3, p.up as Vec3))], // Cam, the inverse
        ['translation-sign', affine(mat4.linearPart(view), mat3.transformVector(mat3.transpose(O), p.eye as Vec3))],
        ['transposed', transpose4(rows(view))],
      ];
    },
  },
  {
    id: 'normal-matrix',
    kind: 'mat3',
    make: (r) => {
      for (;;) {
        const M = mat3.fromRows([
          [r.int(1, 3), r.int(-1, 1), 0],
          [0, r.int(1, 3), r.int(-1, 1)],
          [r.int(-1, 1), 0, r.int(1, 3)],
        ]);
        if (Math.abs(mat3.determinant(M)) >= 1 && !isOrthogonalUpToScale(M)) return { M: rows(M) };
      }
    },
    answer: (p) => rows(mat3.normalMatrix(mat4.fromMat3(mat3.fromRows(chunk(p.M as number[], 3))))),
    mistakes: (p) => {
      const M = mat3.fromRows(chunk(p.M as number[], 3));
      return [
        ['not-inverse-transpose', rows(M)],
        ['not-inverse-transpose', rows(mat3.invert(M))],
        ['not-inverse-transpose', rows(mat3.transpose(M))],
        ['cofactor', rows(mat3.cofactor(M))],
      ];
    },
  },
  {
    id: 'arcball-project',
    kind: 'vec3',
    make: (r) => {
      const d = r.pick([0.3, 0.5, 0.6, 0.8, 0.9, 1.2]);
      const a = r.int(0, 11) * 30 * DEG;
      return { p: [round3(d * Math.cos(a)), round3(d * Math.sin(a))] };
    },
    answer: (p) => [...arcball.project(p.p as [number, number])],
    mistakes: (p) => {
      const [x, y] = p.p as [number, number],
        d = Math.hypot(x, y);
      return d > Math.SQRT1_2 && d < 1 ? [['sphere-only', [x, y, Math.sqrt(1 - d * d)]]] : [];
    },
  },
  {
    id: 'gimbal-lock',
    kind: 'number',
    angle: true,
    make: (r) => ({ conv: r.pick(euler.CONVENTIONS) }),
    answer: (p) => (isProper(p.conv as EulerConvention) ? 0 : 90),
    accepts: (p, answer) => euler.isGimbalLock([0, (answer as number) * DEG, 0], p.conv as EulerConvention, 1e-3 * DEG),
    mistakes: (p) =>
      isProper(p.conv as EulerConvention)
        ? [['degrees-radians', Math.PI]]
        : [
            ['degrees-radians', Math.PI / 2],
            ['degrees-radians', -Math.PI / 2],
          ],
  },
];

/**
 * The slides' K² formula applied to v (“Axe Angle en Matrice” labels n nᵀ as K², the summary repeats it): cos θ v + sin
 * θ K v + (1 − cos θ) K² v, with K² v = n × (n × v).
 */
export function kSquaredSlide(n: Vec3, thetaRad: number, v: Vec3): number[] {
  const Kv = vec3.cross(n, v),
    K2v = vec3.cross(n, Kv);
  return [0, 1, 2].map(
    (i) => Math.cos(thetaRad) * v[i]! + Math.sin(thetaRad) * Kv[i]! + (1 - Math.cos(thetaRad)) * K2v[i]!,
  );
}

/**
 * The answer is right (`check`'s test): accepted, or equal to the right one up to equivalence, an axis-angle's axis
 * unit.
 */
export function isRight(d: Definition, params: Params, given: Answer): boolean {
  if (d.accepts) return d.accepts(params, given);
  if (d.kind === 'axisAngle' && Math.abs(Math.hypot(...(given as AxisAngleAnswer).axis) - 1) > TOLERANCE) return false;
  return same(d.kind, given, d.answer(params), d.conv?.(params));
}

/** A listed (or generic) mistake that would pass as right: the instance teaches nothing about it. */
export function mistakeIsRight(d: Definition, params: Params): boolean {
  const right = d.answer(params);
  return (
    d.mistakes(params).some(([, wrong]) => isRight(d, params, wrong)) ||
    GENERIC.some((g) => g.kind === d.kind && isRight(d, params, g.wrong(right)))
  );
}

/**
 * Redraws allowed before an instance whose mistake coincides with its answer is kept (it never happened over 3000
 * seeds).
 */
const REDRAWS = 50;

/**
 * The parameters of one instance, from the seeded stream: drawn again (from the same stream, so
 * still deterministic) while a likely mistake coincides with the right answer, unless the definition
 * says the coincidence is the point.
 */
export function drawParams(d: Definition, random: Random): Params {
  let params = d.make(random);
  for (let k = 0; k < REDRAWS && !d.coincidenceIsThePoint && mistakeIsRight(d, params); k++) params = d.make(random);
  return params;
}

export function mean(points: readonly Vec3[]): Vec3 {
  return vec3.scale(
    points.reduce((s, p) => vec3.add(s, p), [0, 0, 0] as Vec3),
    1 / points.length,
  );
}
export function scale3(m: Mat3, k: number): Mat3 {
  return mat3.fromRows(
    chunk(
      [...m].map((x) => x * k),
      3,
    ),
  );
}
export function inverseSrt(p: Params, block: (R: Mat3) => Mat3, sign: 1 | -1): number[] {
  const s = p.s as number,
    R = mat3.fromRows(chunk(p.R as number[], 3)),
    t = p.t as Vec3;
  const A = scale3(block(R), 1 / s);
  return affine(A, vec3.scale(mat3.transformVector(A, t), -sign));
}
export function transpose4(m: readonly number[]): number[] {
  return m.map((_, k) => m[(k % 4) * 4 + Math.floor(k / 4)]!);
}
export function isOrthogonalUpToScale(m: Mat3): boolean {
  const g = mat3.multiply(mat3.transpose(m), m);
  return (
    Math.abs(g[1]!) + Math.abs(g[2]!) + Math.abs(g[5]!) < 1e-9 &&
    Math.abs(g[0]! - g[4]!) + Math.abs(g[0]! - g[8]!) < 1e-9
  );
}
export function isProper(c: EulerConvention): boolean {
  return c[0]!.toUpperCase() === c[2]!.toUpperCase();
}
export const round3 = (x: number) => Math.round(x * 1000) / 1000;
