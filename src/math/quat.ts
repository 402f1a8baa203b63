/**
 * Unit quaternions `[x, y, z, w]` = `(n sin(θ/2), cos(θ/2))` for the rotation of angle θ about the
 * unit axis n (lecture, "Focus sur Quaternions"). `q` and `−q` are the same rotation. Angles in
 * radians; a rotation's quaternion has unit norm (functions that need one say so).
 * @module
 */
import type { EulerConvention, Mat3, Quat, Vec3 } from './types';
import { fail, isFiniteTuple, show } from './fail';
import { conventionInfo } from './convention';
import * as vec3 from './vec3';
import { TINY_LENGTH, UPSCALE } from './subnormal-scaling';

/** `(0, 0, 0, 1)`: the rotation by angle 0. */
export function identity(): Quat {
  return [0, 0, 0, 1];
}

/**
 * Hamilton product `a b` (lecture: `q1 q2 = (s1 w2 + s2 w1 + s1 × s2, w1 w2 − s1 · s2)`).
 * As rotations, `a b` applies b first, then a: `R(a b) = R(a) R(b)`.
 */
export function multiply(a: Quat, b: Quat): Quat {
  const ax = a[0],
    ay = a[1],
    az = a[2],
    aw = a[3];
  const bx = b[0],
    by = b[1],
    bz = b[2],
    bw = b[3];
  return [
    ax * bw + aw * bx + ay * bz - az * by,
    ay * bw + aw * by + az * bx - ax * bz,
    az * bw + aw * bz + ax * by - ay * bx,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

/** `q* = (−x, −y, −z, w)`; for a unit q it is the inverse rotation. */
export function conjugate(q: Quat): Quat {
  return [-q[0], -q[1], -q[2], q[3]];
}

/** `−q`: the same rotation, the other end of the 4D sphere (a different path when interpolated). */
export function negate(q: Quat): Quat {
  return [-q[0], -q[1], -q[2], -q[3]];
}

/**
 * `a · b = ax bx + ay by + az bz + aw bw`. For unit quaternions it is `cos Ω`, Ω their angle on the 4D
 * sphere (half the angle of the rotation between them when `a · b ≥ 0`); `a · b < 0` means that
 * interpolating towards b takes the long way round, and −b the short one.
 */
export function dot(a: Quat, b: Quat): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

/** `‖q‖ = √(q q*) = √(x² + y² + z² + w²)`, without overflow or underflow. */
export function norm(q: Quat): number {
  const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (n2 > 1e-290 && n2 < 1e290) return Math.sqrt(n2);
  return Math.hypot(q[0], q[1], q[2], q[3]);
}

/**
 * `q / ‖q‖`.
 * @throws RangeError for a zero or non-finite quaternion, which is no rotation.
 */
export function normalize(q: Quat): Quat {
  const n = isFiniteTuple(q, 4) ? norm(q) : Number.NaN;
  if (!(n > 0) || !Number.isFinite(n)) {
    return fail(`The quaternion ${show(q)} cannot be normalized: expected finite components, not all zero.`);
  }
  if (n < TINY_LENGTH) return normalize([q[0] * UPSCALE, q[1] * UPSCALE, q[2] * UPSCALE, q[3] * UPSCALE]);
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/**
 * `q v q*` for a unit q, as `v + w t + s × t` with `t = 2 s × v` (s = vector part): the lecture's
 * `(w² − s·s) v + 2 (s·v) s + 2 w s × v`, rearranged to use fewer operations.
 */
export function rotate(q: Quat, v: Vec3): Vec3 {
  const x = q[0],
    y = q[1],
    z = q[2],
    w = q[3];
  const vx = v[0],
    vy = v[1],
    vz = v[2];
  const tx = 2 * (y * vz - z * vy);
  const ty = 2 * (z * vx - x * vz);
  const tz = 2 * (x * vy - y * vx);
  return [vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx)];
}

/**
 * `(n sin(θ/2), cos(θ/2))` with `n = axis / ‖axis‖`.
 * @throws RangeError for a zero or non-finite axis, or a non-finite angle.
 */
export function fromAxisAngle(axis: Vec3, angle: number): Quat {
  const n = vec3.normalize(axis, 'rotation axis');
  if (!Number.isFinite(angle)) return fail(`The rotation angle ${angle} is not a finite number of radians.`);
  const s = Math.sin(angle / 2);
  return [n[0] * s, n[1] * s, n[2] * s, Math.cos(angle / 2)];
}

/**
 * The unit quaternion of a rotation matrix, with w ≥ 0. Shepperd's method: of `4w² = 1 + tr`,
 * `4x² = 1 + Rxx − Ryy − Rzz`, … it takes the square root of the largest (always ≥ 1) and the
 * others from sums and differences of off-diagonal terms. The lecture's `r = √(1 + tr)` alone
 * divides by ≈ 0 near angle π; this never does. For a matrix that is not a rotation, the result is
 * off unit length by about as much as the matrix is off a rotation: take `mat3.polar(m).R` first.
 * @throws RangeError for a matrix with non-finite entries.
 */
export function fromMat3(m: Mat3): Quat {
  const m00 = m[0]!,
    m11 = m[4]!,
    m22 = m[8]!;
  // 4wx, 4wy, 4wz and 4xy, 4xz, 4yz
  const d0 = m[7]! - m[5]!,
    d1 = m[2]! - m[6]!,
    d2 = m[3]! - m[1]!;
  const p0 = m[1]! + m[3]!,
    p1 = m[2]! + m[6]!,
    p2 = m[5]! + m[7]!;
  const w4 = m00 + m11 + m22,
    x4 = m00 - m11 - m22,
    y4 = m11 - m00 - m22,
    z4 = m22 - m00 - m11;
  let x: number, y: number, z: number, w: number;
  if (w4 >= x4 && w4 >= y4 && w4 >= z4) {
    const r = Math.sqrt(1 + w4),
      s = 0.5 / r;
    x = d0 * s;
    y = d1 * s;
    z = d2 * s;
    w = 0.5 * r;
  } else if (x4 >= y4 && x4 >= z4) {
    const r = Math.sqrt(1 + x4),
      s = 0.5 / r;
    x = 0.5 * r;
    y = p0 * s;
    z = p1 * s;
    w = d0 * s;
  } else if (y4 >= z4) {
    const r = Math.sqrt(1 + y4),
      s = 0.5 / r;
    x = p0 * s;
    y = 0.5 * r;
    z = p2 * s;
    w = d1 * s;
  } else {
    const r = Math.sqrt(1 + z4),
      s = 0.5 / r;
    x = p1 * s;
    y = p2 * s;
    z = 0.5 * r;
    w = d2 * s;
  }
  if (!Number.isFinite(x + y + z + w)) return notFinite(m);
  const sign = w < 0 ? -1 : 1;
  return [sign * x, sign * y, sign * z, sign * w];
}

function notFinite(m: Mat3): never {
  return fail(`This matrix is not a rotation (its entries are not all finite): ${show(m)}.`);
}

/**
 * The lecture's shortcut (affine part, step 5): `r = √(1 + trace)`,
 * `q = ((m₂₁ − m₁₂)/2r, (m₀₂ − m₂₀)/2r, (m₁₀ − m₀₁)/2r, r/2)`, exactly as the slide writes it, to
 * show where it fails: near angle π, 1 + trace → 0 and digits are lost (at π it divides 0 by 0,
 * and for a non-rotation with trace < −1 r is NaN). `fromMat3` is the conversion to use.
 */
export function fromMat3Shortcut(m: Mat3): { readonly trace: number; readonly r: number; readonly q: Quat } {
  const trace = m[0]! + m[4]! + m[8]!;
  const r = Math.sqrt(1 + trace);
  return { trace, r, q: [(m[7]! - m[5]!) / (2 * r), (m[2]! - m[6]!) / (2 * r), (m[3]! - m[1]!) / (2 * r), r / 2] };
}

/**
 * The quaternion of Euler angles in one of the 24 conventions (see `euler` and the conventions, the reference's front
 * page):
 * intrinsic `'XYZ'` is `qx(a0) qy(a1) qz(a2)`, extrinsic `'xyz'` is `qz(a2) qy(a1) qx(a0)`. The product of the three
 * elementary quaternions written out once for every sequence of axes (see `eulerProduct`).
 * @throws RangeError for an unknown convention or a non-finite angle.
 */
export function fromEuler(angles: Vec3, convention: EulerConvention): Quat {
  const info = conventionInfo(convention);
  if (!isFiniteTriple(angles)) return fail(`The Euler angles ${show(angles)} must be 3 finite numbers of radians.`);
  const intrinsic = info.intrinsic;
  return eulerProduct(
    (intrinsic ? angles[0] : angles[2]) / 2,
    angles[1] / 2,
    (intrinsic ? angles[2] : angles[0]) / 2,
    info.productAxes,
    info.productParity,
    info.properEuler,
  );
}

/** Three finite numbers (an array or a typed array of length 3): the cheap form of `isFiniteTuple(v, 3)`. */
function isFiniteTriple(v: Vec3): boolean {
  return v != null && v.length === 3 && Number.isFinite(v[0]) && Number.isFinite(v[1]) && Number.isFinite(v[2]);
}

/**
 * `(s₁ e₀, c₁)(s₂ e₁, c₂)(s₃ e₂, c₃)` with `sᵢ, cᵢ` the sine and cosine of the half angles h1, h2, h3 and
 * `e₀ × e₁ = σ e₂` (Tait-Bryan: three different axes), or `(s₁ e₀, c₁)(s₂ e₁, c₂)(s₃ e₀, c₃)` with
 * `e₀ × e₁ = σ e₂` (proper Euler, e₂ the axis that does not appear), by the Hamilton product written out.
 */
function eulerProduct(
  h1: number,
  h2: number,
  h3: number,
  axes: readonly [number, number, number],
  sigma: number,
  properEuler: boolean,
): Quat {
  const c1 = Math.cos(h1),
    s1 = Math.sin(h1),
    c2 = Math.cos(h2),
    s2 = Math.sin(h2),
    c3 = Math.cos(h3),
    s3 = Math.sin(h3);
  const q = [0, 0, 0, 0];
  if (properEuler) {
    q[axes[0]] = c2 * (s1 * c3 + c1 * s3);
    q[axes[1]] = s2 * (c1 * c3 + s1 * s3);
    q[axes[2]] = sigma * s2 * (s1 * c3 - c1 * s3);
    q[3] = c2 * (c1 * c3 - s1 * s3);
  } else {
    q[axes[0]] = s1 * c2 * c3 + sigma * c1 * s2 * s3;
    q[axes[1]] = c1 * s2 * c3 - sigma * s1 * c2 * s3;
    q[axes[2]] = c1 * c2 * s3 + sigma * s1 * s2 * c3;
    q[3] = c1 * c2 * c3 - sigma * s1 * s2 * s3;
  }
  return q as unknown as Quat;
}

/**
 * The smallest rotation taking the direction of u1 to the direction of u2. With a, b the unit
 * vectors, `‖b − a‖ = 2 sin(θ/2)` and `‖b + a‖ = 2 cos(θ/2)` give the half angle accurately at
 * every θ (Kahan), and the axis `a × b` is computed as `a × (b − a)` or `a × (b + a)`, whichever
 * factor is shorter, so that it keeps its digits for nearly equal and nearly opposite vectors.
 * For exactly opposite vectors: angle π about an axis perpendicular to u1.
 * @throws RangeError for a zero or non-finite vector.
 */
export function rotationBetween(u1: Vec3, u2: Vec3): Quat {
  const a = vec3.normalize(u1, 'first vector');
  const b = vec3.normalize(u2, 'second vector');
  const d = vec3.sub(b, a);
  const s = vec3.add(b, a);
  const dn = vec3.length(d),
    sn = vec3.length(s);
  const axis = vec3.cross(a, dn < sn ? d : s);
  if (vec3.length(axis) === 0) {
    if (dn <= sn) return identity(); // same direction
    const p = vec3.anyPerpendicular(a); // opposite: every perpendicular axis gives a smallest rotation
    return [p[0], p[1], p[2], 0];
  }
  const n = vec3.normalize(axis);
  const h = Math.sqrt(dn * dn + sn * sn); // = 2 for exactly unit a and b
  const sinHalf = dn / h;
  return [n[0] * sinHalf, n[1] * sinHalf, n[2] * sinHalf, sn / h];
}

/**
 * The same rotation (q ≡ −q): every component of `a` within `tolerance` of `b`'s, or of `−b`'s.
 * Component-wise, as gl-matrix's `quat.equals` but up to sign, so that 4 typed decimals pass at 1e-4.
 */
export function equals(a: Quat, b: Quat, tolerance = 1e-12): boolean {
  let same = 0,
    opposite = 0;
  for (let i = 0; i < 4; i++) {
    same = Math.max(same, Math.abs(a[i]! - b[i]!));
    opposite = Math.max(opposite, Math.abs(a[i]! + b[i]!));
  }
  return Math.min(same, opposite) <= tolerance; // false for NaN
}

/**
 * The one of `q` and `−q` with w ≥ 0 (scipy's `as_quat(canonical=True)`): at w = 0, the one whose
 * first non-zero component of x, y, z is positive. −0 becomes 0.
 */
export function canonical(q: Quat): Quat {
  const lead = q[3] !== 0 ? q[3] : q[0] !== 0 ? q[0] : q[1] !== 0 ? q[1] : q[2];
  return lead < 0 ? [-q[0] + 0, -q[1] + 0, -q[2] + 0, -q[3] + 0] : [q[0] + 0, q[1] + 0, q[2] + 0, q[3] + 0];
}

/**
 * How far ‖q‖² may be from 1 for q to be taken as it is by the interpolations (rounding of computed unit quaternions).
 */
const UNIT_NORM2_TOLERANCE = 1e-14;

/**
 * `q` as a unit quaternion for the interpolations: itself when ‖q‖² is 1 to rounding, else `q / ‖q‖`
 * (a non-unit input is the same rotation; interpolating it unnormalized would give a meaningless value).
 * @throws RangeError for a zero or non-finite quaternion.
 */
function asUnit(q: Quat): Quat {
  return isUnit(q) ? q : normalize(q);
}

/** ‖q‖² is 1 to rounding (`UNIT_NORM2_TOLERANCE`). */
function isUnit(q: Quat): boolean {
  return Math.abs(dot(q, q) - 1) <= UNIT_NORM2_TOLERANCE;
}

/** `a` or `−a`: the one closer to `b` (dot ≥ 0), so that interpolation takes the shorter path. */
function towards(a: Quat, b: Quat): Quat {
  return dot(a, b) < 0 ? negate(a) : a;
}

/**
 * The lecture's LERP: `((1 − t) a + t b) / ‖(1 − t) a + t b‖`. Same great arc as slerp, but not
 * constant angular speed. With `shortestPath`, b is replaced by −b when `a · b < 0`. Non-unit inputs
 * are normalized first (they are the same rotations).
 * @throws RangeError when the combination is zero (a = −b at t = ½ without shortestPath), or an input
 * is zero or non-finite.
 */
export function nlerp(qa: Quat, qb: Quat, t: number, shortestPath = true): Quat {
  const a = asUnit(qa),
    b = asUnit(qb);
  const c = shortestPath ? towards(b, a) : b;
  const s = 1 - t;
  const q: Quat = [s * a[0] + t * c[0], s * a[1] + t * c[1], s * a[2] + t * c[2], s * a[3] + t * c[3]];
  if (norm(q) === 0) {
    return fail('LERP between opposite quaternions passes through zero at this t: use shortestPath or slerp.');
  }
  return normalize(q);
}

/**
 * `‖a − b‖` and `‖a + b‖` = 2 sin(Ω/2) and 2 cos(Ω/2) for unit quaternions at angle Ω (cos Ω = a · b):
 * `Ω = 2 atan2(‖a − b‖, ‖a + b‖)` keeps every digit where `acos(a · b)` loses half of them (a ≈ b).
 */
function halfChords(a: Quat, b: Quat, sign: number): { d: number; s: number } {
  const dx = a[0] - sign * b[0],
    dy = a[1] - sign * b[1],
    dz = a[2] - sign * b[2],
    dw = a[3] - sign * b[3];
  const sx = a[0] + sign * b[0],
    sy = a[1] + sign * b[1],
    sz = a[2] + sign * b[2],
    sw = a[3] + sign * b[3];
  return { d: Math.sqrt(dx * dx + dy * dy + dz * dz + dw * dw), s: Math.sqrt(sx * sx + sy * sy + sz * sz + sw * sw) };
}

/** `Ω = 2 atan2(‖a − sign·b‖, ‖a + sign·b‖)`: see `halfChords`. */
function halfChordAngle(a: Quat, b: Quat, sign: number): number {
  const { d, s } = halfChords(a, b, sign);
  return 2 * Math.atan2(d, s);
}

/**
 * Over this `cos Ω` (Ω < 25.8°) slerp takes Ω from the half chords; under it `acos(cos Ω)` and `√(1 − cos² Ω)`
 * lose no digit (their error is that of cos Ω over sin Ω ≥ 0.43) and cost less.
 */
const FAR_COS = 0.9;

/**
 * SLERP (lecture): `sin((1 − t)Ω)/sin Ω · a + sin(tΩ)/sin Ω · b` with `cos Ω = a · b`.
 * Exact at t = 0 and t = 1; accurate to the last digits when a ≈ b (Ω from `halfChords`, and no
 * switch to lerp under a threshold) and, with `shortestPath` (b → −b when a · b < 0), when a ≈ −b;
 * exactly opposite a and b are the same rotation: the shortest path stays at a. Without
 * shortestPath, exactly opposite a and b give the half-turn through one perpendicular quaternion.
 * Non-unit inputs are normalized first (they are the same rotations).
 *
 * Written as the common case (unit inputs, 0 < t < 1, Ω ≤ 90° and a ≠ ±b) in a few lines that the
 * JavaScript engine inlines into its caller; every other case goes to `slerpOtherwise`, where the
 * formula of the common case is one branch among the others.
 * @throws RangeError when an input is zero or non-finite.
 */
export function slerp(qa: Quat, qb: Quat, t: number, shortestPath = true): Quat {
  const cosAB = dot(qa, qb);
  const sign = shortestPath && cosAB < 0 ? -1 : 1;
  const cosOmega = sign * cosAB;
  const far = cosOmega <= FAR_COS;
  const omega = far ? Math.acos(cosOmega) : halfChordAngle(qa, qb, sign);
  if (!(isUnit(qa) && isUnit(qb) && t > 0 && t < 1 && cosOmega >= 0 && omega > 0)) {
    return slerpOtherwise(qa, qb, t, shortestPath);
  }
  const k = far ? 1 / Math.sqrt(1 - cosOmega * cosOmega) : 1 / Math.sin(omega); // 1 / sin Ω
  return weighted(Math.sin((1 - t) * omega) * k, qa, sign * Math.sin(t * omega) * k, qb);
}

/** `wa a + wb b`. */
function weighted(wa: number, a: Quat, wb: number, b: Quat): Quat {
  return [wa * a[0] + wb * b[0], wa * a[1] + wb * b[1], wa * a[2] + wb * b[2], wa * a[3] + wb * b[3]];
}

/** `slerp` in every case: non-unit inputs, t at 0 or 1 or outside [0, 1], Ω > 90°, a = ±b. */
function slerpOtherwise(qa: Quat, qb: Quat, t: number, shortestPath: boolean): Quat {
  const a = asUnit(qa),
    b = asUnit(qb);
  const sign = shortestPath && dot(a, b) < 0 ? -1 : 1;
  const { d, s } = halfChords(a, b, sign);
  let ca: number, cb: number;
  if (d === 0) {
    ca = 1 - t;
    cb = sign * t; // a = sign·b: (1 − t) a + t (sign b) = a
  } else if (s === 0) {
    // b = −a: the great circle is not unique; go through p = (−y, x, −w, z) ⟂ a, a unit quaternion.
    const c0 = Math.cos(Math.PI * t),
      s0 = Math.sin(Math.PI * t);
    if (t === 1) return [sign * b[0], sign * b[1], sign * b[2], sign * b[3]];
    return [c0 * a[0] - s0 * a[1], c0 * a[1] + s0 * a[0], c0 * a[2] - s0 * a[3], c0 * a[3] + s0 * a[2]];
  } else if (t === 0 || t === 1) {
    ca = 1 - t;
    cb = sign * t; // exactly a and ±b at the ends
  } else if (s < d) {
    // Ω > 90°, the long way (sign = 1): the two weights grow as 1/sin Ω and cancel when b ≈ −a. Turn from a
    // towards p, the unit quaternion ⟂ a in the plane of a and b instead: cos(tΩ) a + sin(tΩ) p, the same arc.
    const omega = 2 * Math.atan2(d, s);
    const c = dot(a, b);
    const r: Quat = [b[0] - c * a[0], b[1] - c * a[1], b[2] - c * a[2], b[3] - c * a[3]];
    const p = norm(r) > 0 ? normalize(r) : [-a[1], a[0], -a[3], a[2]]; // b = −a to rounding: as when exactly opposite
    const ct = Math.cos(t * omega),
      st = Math.sin(t * omega);
    return [ct * a[0] + st * p[0], ct * a[1] + st * p[1], ct * a[2] + st * p[2], ct * a[3] + st * p[3]];
  } else {
    const omega = 2 * Math.atan2(d, s);
    const k = 2 / (d * s); // 1 / sin Ω, as sin Ω = 2 sin(Ω/2) cos(Ω/2) = d s / 2
    ca = Math.sin((1 - t) * omega) * k;
    cb = sign * Math.sin(t * omega) * k;
  }
  return [ca * a[0] + cb * b[0], ca * a[1] + cb * b[1], ca * a[2] + cb * b[2], ca * a[3] + cb * b[3]];
}

/** The angle in [0, π] of the rotation taking orientation a to orientation b (unit quaternions). */
export function angleBetween(a: Quat, b: Quat): number {
  const { d, s } = halfChords(a, b, dot(a, b) < 0 ? -1 : 1);
  return 4 * Math.atan2(d, s);
}

// ── Many keys: piecewise SLERP and SQUAD (issue 25) ──────────────────────────────────────────────

/**
 * `log q` of a unit quaternion `q = (n sin φ, cos φ)`: the pure quaternion `φ n`, returned as its vector part,
 * φ ∈ [0, π] (so ‖log q‖ is half the rotation's angle, π for q = −1). Singular case: at q = ±1 the axis is
 * undefined; log(1) = 0 and log(−1) = (π, 0, 0), one of its values. Non-unit inputs are normalized first.
 * @throws RangeError for a zero or non-finite quaternion.
 */
export function log(qIn: Quat): Vec3 {
  const q = asUnit(qIn);
  const v = Math.hypot(q[0], q[1], q[2]);
  if (v === 0) return q[3] > 0 ? [0, 0, 0] : [Math.PI, 0, 0];
  const k = Math.atan2(v, q[3]) / v; // atan2 keeps every digit near φ = 0 and φ = π, where acos(w) or asin(v) lose them
  return [q[0] * k, q[1] * k, q[2] * k];
}

/** `exp u` of the pure quaternion `u` (its vector part): `(û sin ‖u‖, cos ‖u‖)`, a unit quaternion; exp(0) = 1. */
export function exp(u: Vec3): Quat {
  const a = Math.hypot(u[0], u[1], u[2]);
  if (a === 0) return [0, 0, 0, 1];
  const k = Math.sin(a) / a;
  return [u[0] * k, u[1] * k, u[2] * k, Math.cos(a)];
}

/**
 * The keys with their signs aligned: the first as given (normalized), each next one replaced by its opposite
 * when its dot with the previous aligned key is negative. Consecutive keys then differ by at most a half turn
 * and plain slerps between them take the shortest path. A dot of exactly 0 (two keys a half turn apart) keeps
 * the key: both ways are as short.
 * @throws RangeError for a zero or non-finite key.
 */
export function alignSigns(keys: readonly Quat[]): Quat[] {
  const aligned: Quat[] = [];
  for (const k of keys) {
    const q = asUnit(k);
    const previous = aligned[aligned.length - 1];
    aligned.push(previous === undefined ? q : towards(q, previous));
  }
  return aligned;
}

/** `log(a⁻¹ b)` for unit a, b, b taken as the one of ±b nearer a: the half-angle vector of the shortest turn a → b. */
function logBetween(a: Quat, b: Quat): Vec3 {
  // repeated keys (b = ±a exactly): 0 exactly, where a⁻¹ b would leave rounding in its vector part
  if (a.every((x, i) => x === b[i]) || a.every((x, i) => x === -b[i]!)) return [0, 0, 0];
  return log(towards(multiply(conjugate(a), b), [0, 0, 0, 1]));
}

/**
 * Shoemake's (1987) inner control point of key `q` between its neighbours:
 * `s = q exp(−(log(q⁻¹ qNext) + log(q⁻¹ qPrev)) / 4)`. The neighbours count up to sign (each relative turn is
 * the shortest one, as after `alignSigns`). Singular cases, exact: equal neighbours on both sides (s = q);
 * a neighbour a half turn away (the relative quaternion has w = 0: log = (π/2) n, no division by zero);
 * a neighbour at −q (the same rotation: log = 0). Non-unit inputs are normalized first.
 * @throws RangeError for a zero or non-finite quaternion.
 */
export function squadControl(qPrev: Quat, q: Quat, qNext: Quat): Quat {
  const a = asUnit(q);
  const next = logBetween(a, asUnit(qNext)),
    prev = logBetween(a, asUnit(qPrev));
  const s = multiply(a, exp(vec3.scale(vec3.add(next, prev), -0.25)));
  return towards(s, a);
}

/**
 * SQUAD (Shoemake 1987) on one segment: `slerp(slerp(q1, q2, h), slerp(s1, s2, h), 2h(1 − h))`, h ∈ [0, 1].
 * Every slerp is plain (`shortestPath = false`), as Shoemake's: align the keys first (`alignSigns`) and take
 * s1, s2 from `squadControl`; then nothing flips inside a segment. Exact at h = 0 (q1) and h = 1 (q2).
 * @throws RangeError when an input is zero or non-finite.
 */
export function squad(q1: Quat, q2: Quat, s1: Quat, s2: Quat, h: number): Quat {
  return plainSlerp(plainSlerp(q1, q2, h), plainSlerp(s1, s2, h), 2 * h * (1 - h));
}

/** `slerp(a, b, h, false)`, and exactly a when b = a (repeated keys stay still: (1 − h) a + h a would round). */
function plainSlerp(a: Quat, b: Quat, h: number): Quat {
  const same = a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3]; // not .every: a closure per call
  return same ? asUnit(a) : slerp(a, b, h, false);
}

/** Aligned keys, and each key's SQUAD control point (the end keys' are the keys themselves). */
export function squadControls(keys: readonly Quat[]): { readonly keys: Quat[]; readonly controls: Quat[] } {
  const aligned = alignSigns(keys);
  const last = aligned.length - 1;
  const controls = aligned.map((q, i) =>
    i === 0 || i === last ? q : squadControl(aligned[i - 1]!, q, aligned[i + 1]!),
  );
  return { keys: aligned, controls };
}

/** Segment i and fraction h of t ∈ [0, n − 1] over n ≥ 2 keys: t = i + h (the last key: i = n − 2, h = 1). */
function segmentOf(n: number, t: number): { i: number; h: number } {
  if (n < 2) return fail(`A path needs at least 2 keys, got ${n}.`);
  if (!(t >= 0 && t <= n - 1)) return fail(`t must be within [0, ${n - 1}] for ${n} keys, got ${t}.`);
  const i = Math.min(Math.floor(t), n - 2);
  return { i, h: t - i };
}

/**
 * Piecewise SLERP through n ≥ 2 keys at t ∈ [0, n − 1]: the keys aligned (`alignSigns`), then the slerp of
 * keys ⌊t⌋ and ⌊t⌋ + 1 at t − ⌊t⌋: the shortest path between consecutive keys, constant speed on each segment
 * and a jump of speed at each interior key where the neighbouring segments' angles differ. Exact at the keys,
 * and still between two equal keys.
 * @throws RangeError for fewer than 2 keys, t outside [0, n − 1] (no extrapolation), a zero or non-finite key.
 */
export function slerpPath(keys: readonly Quat[], t: number): Quat {
  const { i, h } = segmentOf(keys.length, t);
  const aligned = alignSigns(keys);
  return plainSlerp(aligned[i]!, aligned[i + 1]!, h);
}

/**
 * SQUAD through n ≥ 2 keys at t ∈ [0, n − 1]: `squad(qᵢ, qᵢ₊₁, sᵢ, sᵢ₊₁, t − i)` on the aligned keys, sᵢ from
 * `squadControls` (the end keys' sᵢ = qᵢ). Its angular velocity is continuous at the interior keys (C¹); with
 * two keys it is SLERP. Exact at the keys. Between two equal keys it is not constant unless their neighbours
 * are equal too: the control points carry the turn through.
 * @throws RangeError for fewer than 2 keys, t outside [0, n − 1] (no extrapolation), a zero or non-finite key.
 */
export function squadPath(keys: readonly Quat[], t: number): Quat {
  const { i, h } = segmentOf(keys.length, t);
  const c = squadControls(keys);
  return squad(c.keys[i]!, c.keys[i + 1]!, c.controls[i]!, c.controls[i + 1]!, h);
}
