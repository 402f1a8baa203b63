/**
 * The rotation exercises beyond the contract's table (issue 12): Euler angles to a matrix in any of
 * the 24 conventions, a matrix back to angles at gimbal lock, Rodrigues' matrix, q v q*, the
 * quaternion's matrix and the lecture's LERP, normalized. Their order on the page: order.ts.
 */
import { DEG, euler, mat3, quat, vec3, type EulerConvention, type Quat, type Vec3 } from '../math';
import {
  AXES,
  angleDeg,
  chunk,
  eulerDeg,
  isProper,
  niceQuat,
  nonZeroVec,
  reversedConv,
  rows,
  toDeg,
  toRad,
  type Definition,
  type Params,
} from './catalog';
import type { Random } from './random';

/** The middle angle's lock value, drawn: ±90° (Tait-Bryan) or 0°, 180° (proper Euler). */
const lockDeg = (r: Random, conv: EulerConvention) => r.pick(isProper(conv) ? [0, 180] : [-90, 90]);
/** At the lock R depends on φ = α + s γ only: s = +1 or −1 (euler.lockedCombination). */
export const lockSign = (conv: EulerConvention, betaDeg: number): 1 | -1 =>
  euler.lockedCombination([0, betaDeg * DEG, 0], conv)!;
/** An angle within (−180°, 180°]. */
export const wrap180 = (deg: number) => {
  const r = ((((deg + 180) % 360) + 360) % 360) - 180;
  return r === -180 ? 180 : r + 0;
};

const matrix = (p: Params, key = 'R') => mat3.fromRows(chunk(p[key] as number[], 3));
/** The middle angle of a matrix at the lock, in degrees, as the engine reads it. */
const beta = (p: Params) => Math.round(euler.fromMat3(matrix(p), p.conv as EulerConvention)[1] / DEG);
/** The unit quaternion a given q stands for (q itself when it is unit). */
export const unitOf = (q: readonly number[]): Quat => quat.normalize(q as unknown as Quat);
/** q2 as the shortest path takes it: −q2 when q1 · q2 < 0 (the lecture's `if dot(q1, q2) < 0: q2 = −q2`). */
export const nearSide = (q1: Quat, q2: Quat): Quat => (quat.dot(q1, q2) < 0 ? quat.negate(q2) : q2);
export const lerp4 = (a: Quat, b: Quat, t: number): number[] => a.map((x, i) => (1 - t) * x + t * b[i]!);

/**
 * A quaternion with small integer components, not unit, turning by neither 0 nor 180°: (1, 1, 1, 1), (1, 0, 0, 1), …
 */
function integerQuat(r: Random): Quat {
  for (;;) {
    const q: Quat = [r.int(-2, 2), r.int(-2, 2), r.int(-2, 2), r.pick([-2, -1, 1, 2])];
    if (Math.abs(q[0]) + Math.abs(q[1]) + Math.abs(q[2]) > 0) return q; // w ≠ 0 and s ≠ 0: ‖q‖² ≥ 2
  }
}

export const MORE_ROTATIONS: readonly Definition[] = [
  {
    id: 'euler-to-matrix',
    kind: 'mat3',
    make: (r) => {
      const conv = r.pick(euler.CONVENTIONS);
      return { conv, anglesDeg: eulerDeg(r, conv) };
    },
    answer: (p) => rows(mat3.fromEuler(toRad(p.anglesDeg as Vec3), p.conv as EulerConvention)),
    mistakes: (p) => {
      const conv = p.conv as EulerConvention,
        a = p.anglesDeg as Vec3,
        R = mat3.fromEuler(toRad(a), conv);
      return [
        ['reversed-order', rows(mat3.fromEuler(toRad(a), reversedConv(conv)))], // intrinsic read as extrinsic, or the reverse
        ['passive', rows(mat3.transpose(R))],
        ['degrees-radians', rows(mat3.fromEuler(a, conv))],
        // the first Euler slide prints R_x and R_z transposed (a turn by −angle), R_y active
        [
          'slide-euler-matrices',
          rows(mat3.fromEuler(toRad([...conv.toLowerCase()].map((l, k) => (l === 'y' ? a[k]! : -a[k]!))), conv)),
        ],
      ];
    },
  },
  {
    id: 'matrix-to-euler-at-lock',
    kind: 'euler',
    make: (r) => {
      const conv = r.pick(euler.CONVENTIONS),
        beta = lockDeg(r, conv);
      for (;;) {
        const a = r.int(-170, 170),
          c = r.int(-170, 170);
        // φ = α ± γ away from 0: R is then no turn about one axis only
        if (Math.abs(wrap180(a + lockSign(conv, beta) * c)) >= 10)
          return { conv, R: rows(mat3.fromEuler(toRad([a, beta, c]), conv)) };
      }
    },
    // one of the infinitely many: γ = 0, α = φ (every split of φ gives R; `same` compares rotations)
    answer: (p) => {
      const conv = p.conv as EulerConvention,
        [a, b, c] = toDeg(euler.fromMat3(matrix(p), conv));
      return [wrap180(a + lockSign(conv, b) * c), b, 0];
    },
    conv: (p) => p.conv as EulerConvention,
    mistakes: (p) => {
      const conv = p.conv as EulerConvention,
        R = matrix(p);
      const reversed = toDeg(euler.fromMat3(R, reversedConv(conv)));
      // a proper Euler lock turns about the outer axis (β = 0°), both orders reading it alike, or is a half
      // turn (β = 180°), its own inverse: those locks are the point, and these slips do not exist there
      return [
        ...(isProper(conv) && beta(p) === 180
          ? []
          : [['passive', toDeg(euler.fromMat3(mat3.transpose(R), conv))] as const]),
        ...(isProper(conv) ? [] : [['reversed-order', reversed] as const]),
        ['degrees-radians', [...euler.fromMat3(R, conv)]],
      ];
    },
  },
  {
    id: 'axis-angle-to-matrix',
    kind: 'mat3',
    make: (r) => ({ axis: [...r.pick(AXES)], angleDeg: angleDeg(r) }),
    answer: (p) => rows(mat3.fromAxisAngle(p.axis as Vec3, (p.angleDeg as number) * DEG)),
    mistakes: (p) => {
      const n = p.axis as Vec3,
        theta = (p.angleDeg as number) * DEG,
        K = mat3.skew(n);
      return [
        // the slides' formula (“Axe Angle en Matrice”, then the summary): K² where n nᵀ is meant
        [
          'slide-k-squared',
          rows(
            mat3.weightedSum([
              [Math.cos(theta), mat3.identity()],
              [Math.sin(theta), K],
              [1 - Math.cos(theta), mat3.multiply(K, K)],
            ]),
          ),
        ],
        ['transposed', rows(mat3.fromAxisAngle(n, -theta))],
        ['degrees-radians', rows(mat3.fromAxisAngle(n, p.angleDeg as number))],
      ];
    },
  },
  {
    id: 'quat-rotate-vector',
    kind: 'vec3',
    make: (r) => {
      const q = r.next() < 1 / 3 ? integerQuat(r) : niceQuat(r);
      const n = vec3.normalize([q[0], q[1], q[2]]);
      for (;;) {
        const v = nonZeroVec(r);
        if (vec3.length(vec3.cross(n, vec3.normalize(v))) > 0.5) return { q: [...q], v };
      }
    },
    answer: (p) => [...quat.rotate(unitOf(p.q as number[]), p.v as Vec3)],
    mistakes: (p) => {
      const q = p.q as number[],
        v = p.v as Vec3,
        u = unitOf(q),
        length2 = quat.dot(q as unknown as Quat, q as unknown as Quat);
      return [
        ['passive', [...quat.rotate(quat.conjugate(u), v)]],
        ...(Math.abs(length2 - 1) > 1e-9 ? [['not-normalized', vec3.scale(quat.rotate(u, v), length2)] as const] : []), // q v q* with q itself
      ];
    },
  },
  {
    id: 'quat-to-matrix',
    kind: 'mat3',
    make: (r) => ({ q: [...niceQuat(r)] }),
    answer: (p) => rows(mat3.fromQuat(p.q as Quat)),
    mistakes: (p) => [['transposed', rows(mat3.transpose(mat3.fromQuat(p.q as Quat)))]],
  },
  {
    id: 'nlerp',
    kind: 'quat',
    make: (r) => {
      for (;;) {
        const q1 = niceQuat(r),
          q2 = niceQuat(r),
          d = Math.abs(quat.dot(q1, q2));
        // the long way must differ from the short one, and the two ends from each other
        if (d > 0.2 && d < 0.95)
          return {
            q1: [...q1],
            q2: [...(r.next() < 0.5 ? q2 : quat.negate(q2))],
            t: r.pick([0.2, 0.25, 0.3, 0.4, 0.6, 0.7, 0.75, 0.8]),
          };
      }
    },
    answer: (p) => [...quat.nlerp(p.q1 as Quat, p.q2 as Quat, p.t as number)],
    mistakes: (p) => {
      const q1 = p.q1 as Quat,
        q2 = p.q2 as Quat,
        t = p.t as number,
        near = nearSide(q1, q2);
      return [
        ['long-path', [...quat.nlerp(q1, quat.negate(near), t, false)]], // the sign rule forgotten, or applied the wrong way
        ['not-normalized', lerp4(q1, near, t)], // the raw LERP
        ['swapped-t', [...quat.nlerp(q1, q2, 1 - t)]],
      ];
    },
  },
];
