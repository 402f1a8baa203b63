/**
 * Euler angles in 24 conventions (scipy's names): three axis letters, upper case = intrinsic
 * (rotating axes), lower case = extrinsic (fixed axes). `'XYZ'` is `R = Rx(a0) Ry(a1) Rz(a2)`,
 * `'xyz'` is `R = Rz(a2) Ry(a1) Rx(a0)`; `angles[i]` turns about the i-th letter. An extrinsic
 * convention equals the intrinsic one with letters and angles reversed: `'xyz'(a, b, c) = 'ZYX'(c, b, a)`.
 * Angles in radians. Gimbal lock: the middle angle at ±π/2 (Tait-Bryan) or 0, π (proper Euler).
 * @module
 */
import type { EulerConvention, Mat3, Quat, Vec3 } from './types';
import { fail, isFiniteTuple, show } from './fail';
import { conventionInfo } from './convention';
import * as mat3 from './mat3';
import * as quat from './quat';

export { parseConvention, CONVENTIONS, TAIT_BRYAN, PROPER_EULER, conventionInfo } from './convention';

const TWO_PI = 2 * Math.PI;
const AXIS_ROTATIONS = [mat3.rotationX, mat3.rotationY, mat3.rotationZ];

/**
 * Gimbal lock for fromQuat: ‖(c, d)‖ ≤ LOCK_ROUNDING ‖(a, b)‖ (or the reverse). A rotation built at
 * the lock and converted back (mat3.fromEuler, quat.fromMat3) leaves that pair at about 10⁻¹⁶, a few
 * roundings; 10⁻¹⁴ keeps a margin for products of a few matrices, and dropping the pair then moves
 * the rebuilt matrix by at most about 2·10⁻¹⁴.
 */
const LOCK_ROUNDING = 1e-14;

/** An angle in (−π, π]: the result of a difference or sum of two atan2 needs at most one turn. */
function wrap(angle: number): number {
  if (angle > Math.PI) return angle - TWO_PI;
  if (angle <= -Math.PI) return angle + TWO_PI;
  return angle;
}

/**
 * Euler angles of a unit quaternion, by the direct method of Bernardes & Viollet (2022, "Quaternion
 * to Euler angles conversion: a direct, general and computationally efficient method"), the one
 * scipy uses. The middle angle comes from `2 atan2(‖(c, d)‖, ‖(a, b)‖)` and the outer two from the
 * half sum and half difference `atan2(b, a) ± atan2(d, c)`, where (a, b, c, d) is the quaternion
 * permuted (and for Tait-Bryan, turned by 45°) for the sequence. No threshold: near gimbal lock the
 * half difference loses digits, but the rotation depends on it through a factor that vanishes at
 * the lock, so the angles always rebuild the input. At the lock (one pair of components at rounding
 * level, `LOCK_ROUNDING` times the other: the middle angle within 2·10⁻¹⁴ rad of 0 or π before the
 * Tait-Bryan shift) the split of the turn between the outer angles is rounding noise, so it is not
 * used: the middle angle is exactly at the lock, the whole turn goes into the first angle and the
 * last is 0 (scipy's rule), which rebuilds the input to rounding.
 *
 * Ranges: Tait-Bryan `angles[1] ∈ [−π/2, π/2]`, proper Euler `angles[1] ∈ [0, π]`, the others in `(−π, π]`.
 * @throws RangeError for an unknown convention or a zero or non-finite quaternion.
 */
export function fromQuat(quaternion: Quat, convention: EulerConvention): Vec3 {
  const info = conventionInfo(convention);
  // Only ratios of components are used (atan2), so a q of about unit length needs no normalization;
  // quat.normalize rescales the others and throws its message for a zero or non-finite q.
  const n2 = quaternion[0] ** 2 + quaternion[1] ** 2 + quaternion[2] ** 2 + quaternion[3] ** 2;
  const q = n2 > 1e-100 && n2 < 1e100 ? quaternion : quat.normalize(quaternion);
  // The method is written for extrinsic sequences; an intrinsic one is the reversed extrinsic one.
  const [i, j, k] = info.extrinsicAxes;
  const sign = info.parity;
  const w = q[3],
    qi = q[i]!,
    qj = q[j]!,
    qk = q[k]! * sign;
  const proper = info.properEuler;
  const a = proper ? w : w - qj,
    b = proper ? qi : qi + qk,
    c = proper ? qj : qj + w,
    d = proper ? qk : qk - qi;
  const ab2 = a * a + b * b,
    cd2 = c * c + d * d;
  const halfSum = Math.atan2(b, a),
    halfDiff = Math.atan2(d, c);
  const lockedAtZero = cd2 <= LOCK_ROUNDING ** 2 * ab2,
    lockedAtPi = ab2 <= LOCK_ROUNDING ** 2 * cd2;
  let middle: number, first: number, third: number; // in the extrinsic order of application
  if (lockedAtZero || lockedAtPi) {
    // Middle = 0: only first + third = 2·halfSum is defined; middle = π: only third − first = 2·halfDiff.
    // Put it all into the angle that comes first in the caller's convention.
    middle = lockedAtZero ? 0 : Math.PI;
    if (info.intrinsic) {
      first = 0;
      third = lockedAtZero ? 2 * halfSum : 2 * halfDiff;
    } else {
      third = 0;
      first = lockedAtZero ? 2 * halfSum : -2 * halfDiff;
    }
  } else {
    // 2 atan2(‖(c, d)‖, ‖(a, b)‖), written with one square root
    middle = Math.atan2(2 * Math.sqrt(ab2 * cd2), ab2 - cd2);
    first = halfSum - halfDiff;
    third = halfSum + halfDiff;
  }
  if (!info.properEuler) {
    third *= sign;
    middle -= Math.PI / 2;
  }
  const angles: Vec3 = info.intrinsic ? [third, middle, first] : [first, middle, third];
  // + 0: the locked last angle is 0, not the −0 that an odd parity's sign makes of it (shown "−0").
  return [wrap(angles[0]), angles[1], wrap(angles[2]) + 0];
}

/**
 * Euler angles of a rotation matrix, exact at and near gimbal lock. Far from the lock (the middle angle's sine
 * (Tait-Bryan) or cosine (proper Euler) at most `DIRECT_LIMIT` in size), read off the matrix as in the lecture:
 * one `asin` or `acos` and two `atan2` of its entries, whose errors grow as 1 / cos of the middle angle (Tait-Bryan)
 * or 1 / sin (proper Euler), at most 1 / 0.14 there. Nearer, `fromQuat(quat.fromMat3(m))`, which keeps every digit
 * up to the lock and applies its rule there.
 * @throws RangeError for an unknown convention or a matrix with non-finite entries.
 */
export function fromMat3(m: Mat3, convention: EulerConvention): Vec3 {
  const info = conventionInfo(convention);
  const axes = info.productAxes,
    sigma = info.productParity;
  const i = axes[0],
    j = axes[1],
    k = axes[2];
  const rii = m[4 * i]!,
    rij = m[3 * i + j]!,
    rik = m[3 * i + k]!;
  let alpha: number, beta: number, gamma: number; // R = R(i, α) R(j, β) R(·, γ): see ConventionInfo.productAxes
  if (info.properEuler) {
    beta = Math.acos(rii);
    alpha = Math.atan2(m[3 * j + i]!, -sigma * m[3 * k + i]!);
    gamma = Math.atan2(rij, sigma * rik);
  } else {
    beta = Math.asin(sigma * rik);
    alpha = Math.atan2(-sigma * m[3 * j + k]!, m[4 * k]!);
    gamma = Math.atan2(-sigma * rij, rii);
  }
  const direct = Math.abs(info.properEuler ? rii : rik) <= DIRECT_LIMIT;
  if (!direct || !isFiniteSum(m)) return fromQuat(quat.fromMat3(m), convention);
  return info.intrinsic ? [wrap(alpha), beta, wrap(gamma) + 0] : [wrap(gamma), beta, wrap(alpha) + 0];
}

/**
 * `euler.fromMat3` reads the angles off the matrix while the middle angle's sine (Tait-Bryan) or cosine (proper
 * Euler) is at most this in size: the middle angle at least 8.1° from the lock, where the direct formulas lose at
 * most a factor 7 on the rounding of the entries (a rebuilt matrix within about 10⁻¹⁵ of its input).
 */
const DIRECT_LIMIT = 0.99;

/** Every entry finite (their sum is, unless it overflows: then the caller's exact path decides). */
function isFiniteSum(m: Mat3): boolean {
  return Number.isFinite(m[0]! + m[1]! + m[2]! + m[3]! + m[4]! + m[5]! + m[6]! + m[7]! + m[8]!);
}

/**
 * The distance in radians from the middle angle to its singular values: ±π/2 (Tait-Bryan) or
 * 0 and π (proper Euler), where the first and third axes coincide.
 */
export function distanceToGimbalLock(angles: Vec3, convention: EulerConvention): number {
  const info = conventionInfo(convention);
  const c = Math.abs(Math.cos(angles[1])),
    s = Math.abs(Math.sin(angles[1]));
  return info.properEuler ? Math.atan2(s, c) : Math.atan2(c, s);
}

/**
 * Gimbal lock: the middle angle within `tolerance` radians of ±π/2 (Tait-Bryan) or of 0 or π (proper
 * Euler). There the first and third axes coincide, the rotation depends only on `a0 ± a2`, and one
 * direction of turn cannot be reached by a small change of the angles.
 */
export function isGimbalLock(angles: Vec3, convention: EulerConvention, tolerance = 1e-6): boolean {
  return distanceToGimbalLock(angles, convention) <= tolerance;
}

/** The lecture's Euler interpolation: each angle linearly, `(1 − t) a + t b`. */
export function lerp(a: Vec3, b: Vec3, t: number): Vec3 {
  const s = 1 - t;
  return [s * a[0] + t * b[0], s * a[1] + t * b[1], s * a[2] + t * b[2]];
}

/**
 * The map (a0, a1, a2) → rotation, linearized: column i is the world-frame axis about which a
 * small change of `angles[i]` turns the object (`dR/da_i Rᵀ = [column i]×`). Its determinant is
 * ±cos a1 (Tait-Bryan) or ±sin a1 (proper Euler): it loses rank at gimbal lock, where two
 * columns coincide and no change of angles turns about the missing direction.
 */
export function jacobian(angles: Vec3, convention: EulerConvention): Mat3 {
  const info = conventionInfo(convention);
  if (!isFiniteTuple(angles, 3)) return fail(`The Euler angles ${show(angles)} must be 3 finite numbers of radians.`);
  // Factors of the product from left to right, as (angle index).
  const order = info.intrinsic ? [0, 1, 2] : [2, 1, 0];
  const columns: Vec3[] = [];
  let prefix = mat3.identity();
  for (const index of order) {
    const axis = info.axes[index]!;
    columns[index] = [prefix[axis]!, prefix[3 + axis]!, prefix[6 + axis]!];
    prefix = mat3.multiply(prefix, AXIS_ROTATIONS[axis]!(angles[index]!));
  }
  const [c0, c1, c2] = columns as [Vec3, Vec3, Vec3];
  return mat3.unsafeFromArray([c0[0], c1[0], c2[0], c0[1], c1[1], c2[1], c0[2], c1[2], c2[2]]);
}

/** The range of the middle angle returned by fromQuat: [−π/2, π/2] (Tait-Bryan) or [0, π] (proper Euler). */
export function middleAngleRange(convention: EulerConvention): readonly [number, number] {
  return conventionInfo(convention).properEuler ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
}

/**
 * At gimbal lock the first and third axes coincide, pointing the same way or opposite ways: then
 * the rotation depends only on `a0 + a2` (returns +1) or `a0 − a2` (returns −1). Off lock: null.
 */
export function lockedCombination(angles: Vec3, convention: EulerConvention, tolerance = 1e-6): 1 | -1 | null {
  if (!isGimbalLock(angles, convention, tolerance)) return null;
  const j = jacobian(angles, convention);
  return j[0]! * j[2]! + j[3]! * j[5]! + j[6]! * j[8]! > 0 ? 1 : -1;
}
