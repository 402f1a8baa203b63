/**
 * 3×3 matrices, stored row-major (`m[3 * row + col]`, as printed in the lecture), acting on column
 * vectors: `v' = M v`. Build one with `fromRows`, read it with `toRows`.
 * @module
 */
import type { EulerConvention, Mat3, Mat4, Quat, Vec3 } from './types';
import { fail, isFiniteTuple, show } from './fail';
import { conventionInfo } from './convention';
import * as vec3 from './vec3';

/** Builds the branded value; the only cast from numbers to a Mat3. */
export function unsafeFromArray(values: readonly number[]): Mat3 {
  return values as Mat3;
}

/**
 * A Mat3 from its three rows, `[[Rxx, Rxy, Rxz], [Ryx, Ryy, Ryz], [Rzx, Rzy, Rzz]]`.
 * @throws RangeError unless `rows` is 3 rows of 3 finite numbers.
 */
export function fromRows(rows: readonly (readonly number[])[]): Mat3 {
  if (!Array.isArray(rows) || rows.length !== 3 || rows.some((r) => !Array.isArray(r) || r.length !== 3)) {
    return fail('A 3×3 matrix needs exactly 3 rows of 3 numbers each.');
  }
  const flat = rows.flat();
  if (!isFiniteTuple(flat, 9)) return fail(`Every entry of a 3×3 matrix must be a finite number: ${show(flat)}.`);
  return unsafeFromArray(flat);
}

/** The rows of m, as new arrays: `toRows(m)[row][col]`. */
export function toRows(m: Mat3): number[][] {
  return [
    [m[0]!, m[1]!, m[2]!],
    [m[3]!, m[4]!, m[5]!],
    [m[6]!, m[7]!, m[8]!],
  ];
}

/** `I`, the 3×3 identity. */
export function identity(): Mat3 {
  return unsafeFromArray([1, 0, 0, 0, 1, 0, 0, 0, 1]);
}

/** `a · b`: as a transform, b is applied first, then a. */
export function multiply(a: Mat3, b: Mat3): Mat3 {
  const a00 = a[0]!,
    a01 = a[1]!,
    a02 = a[2]!,
    a10 = a[3]!,
    a11 = a[4]!,
    a12 = a[5]!;
  const a20 = a[6]!,
    a21 = a[7]!,
    a22 = a[8]!;
  const b00 = b[0]!,
    b01 = b[1]!,
    b02 = b[2]!,
    b10 = b[3]!,
    b11 = b[4]!,
    b12 = b[5]!;
  const b20 = b[6]!,
    b21 = b[7]!,
    b22 = b[8]!;
  return unsafeFromArray([
    a00 * b00 + a01 * b10 + a02 * b20,
    a00 * b01 + a01 * b11 + a02 * b21,
    a00 * b02 + a01 * b12 + a02 * b22,
    a10 * b00 + a11 * b10 + a12 * b20,
    a10 * b01 + a11 * b11 + a12 * b21,
    a10 * b02 + a11 * b12 + a12 * b22,
    a20 * b00 + a21 * b10 + a22 * b20,
    a20 * b01 + a21 * b11 + a22 * b21,
    a20 * b02 + a21 * b12 + a22 * b22,
  ]);
}

/** `Mᵀ`, `(Mᵀ)ᵢⱼ = Mⱼᵢ`; for a rotation, its inverse. */
export function transpose(m: Mat3): Mat3 {
  return unsafeFromArray([m[0]!, m[3]!, m[6]!, m[1]!, m[4]!, m[7]!, m[2]!, m[5]!, m[8]!]);
}

/**
 * `det M`, by cofactors along the first row: `m00 (m11 m22 − m12 m21) − m01 (m10 m22 − m12 m20) + m02 (m10 m21 − m11
 * m20)`.
 * +1 for a rotation, −1 for a reflection, 0 when M flattens space.
 */
export function determinant(m: Mat3): number {
  return (
    m[0]! * (m[4]! * m[8]! - m[5]! * m[7]!) -
    m[1]! * (m[3]! * m[8]! - m[5]! * m[6]!) +
    m[2]! * (m[3]! * m[7]! - m[4]! * m[6]!)
  );
}

/** (1e-14)²: the squared ratio |det| / (product of row lengths) under which a matrix is singular. */
export const SINGULAR = 1e-28;

export function singular(what: string, det: number): never {
  return fail(`The ${what} is singular (det = ${+det.toPrecision(3)}): it flattens space, so it has no inverse.`);
}

/**
 * `(M⁻¹)ᵀ = C / det M`, C the matrix of cofactors, as 9 numbers row-major; throws when M is
 * singular. "Singular" is scale-free: |det M| below 1e-14 times the product of the row lengths
 * (Hadamard's bound, which |det| reaches for orthogonal rows), so that a tiny but well-shaped
 * matrix still inverts and a nearly flat one does not. Rows of extreme lengths are scaled to unit
 * length first (M = N M′, N the diagonal of their lengths, so (M⁻¹)ᵀ = N⁻¹ (M′⁻¹)ᵀ): det M′ does not
 * underflow, even for diag(1e-300, 1, 1) or rows 10³⁰⁰ apart.
 */
function inverseTranspose(m: readonly number[], what: string): number[] {
  return cofactorsOverDet(m[0]!, m[1]!, m[2]!, m[3]!, m[4]!, m[5]!, m[6]!, m[7]!, m[8]!, what);
}

/**
 * `inverseTranspose` of the matrix of these entries, row by row: with no array to read from (normalMatrix reads a 4×4).
 */
function cofactorsOverDet(
  m00: number,
  m01: number,
  m02: number,
  m10: number,
  m11: number,
  m12: number,
  m20: number,
  m21: number,
  m22: number,
  what: string,
): number[] {
  const c00 = m11 * m22 - m12 * m21,
    c01 = m12 * m20 - m10 * m22,
    c02 = m10 * m21 - m11 * m20;
  const det = m00 * c00 + m01 * c01 + m02 * c02;
  const r0 = m00 * m00 + m01 * m01 + m02 * m02;
  const r1 = m10 * m10 + m11 * m11 + m12 * m12;
  const r2 = m20 * m20 + m21 * m21 + m22 * m22;
  // failed in floating point: singular, or rows so long or short that det or their lengths under- or overflowed
  if (!(det * det > SINGULAR * r0 * r1 * r2) || !Number.isFinite(det))
    return cofactorsOverDetScaled(m00, m01, m02, m10, m11, m12, m20, m21, m22, what);
  const k = 1 / det;
  return [
    c00 * k,
    c01 * k,
    c02 * k,
    (m02 * m21 - m01 * m22) * k,
    (m00 * m22 - m02 * m20) * k,
    (m01 * m20 - m00 * m21) * k,
    (m01 * m12 - m02 * m11) * k,
    (m02 * m10 - m00 * m12) * k,
    (m00 * m11 - m01 * m10) * k,
  ];
}

/** The same, its rows scaled to unit length first (then its inverse rows scaled back): decides at any scale. */
function cofactorsOverDetScaled(
  m00: number,
  m01: number,
  m02: number,
  m10: number,
  m11: number,
  m12: number,
  m20: number,
  m21: number,
  m22: number,
  what: string,
): number[] {
  const n0 = Math.hypot(m00, m01, m02),
    n1 = Math.hypot(m10, m11, m12),
    n2 = Math.hypot(m20, m21, m22);
  const a00 = m00 / n0,
    a01 = m01 / n0,
    a02 = m02 / n0;
  const a10 = m10 / n1,
    a11 = m11 / n1,
    a12 = m12 / n1;
  const a20 = m20 / n2,
    a21 = m21 / n2,
    a22 = m22 / n2;
  const c00 = a11 * a22 - a12 * a21,
    c01 = a12 * a20 - a10 * a22,
    c02 = a10 * a21 - a11 * a20;
  const det = a00 * c00 + a01 * c01 + a02 * c02; // of unit rows: between −1 and 1
  // the message gives M's own det; a zero or non-finite row makes the unit rows' det NaN
  if (!(det * det > SINGULAR))
    return singular(
      what,
      m00 * (m11 * m22 - m12 * m21) + m01 * (m12 * m20 - m10 * m22) + m02 * (m10 * m21 - m11 * m20),
    );
  const k0 = 1 / (det * n0),
    k1 = 1 / (det * n1),
    k2 = 1 / (det * n2);
  return [
    c00 * k0,
    c01 * k0,
    c02 * k0,
    (a02 * a21 - a01 * a22) * k1,
    (a00 * a22 - a02 * a20) * k1,
    (a01 * a20 - a00 * a21) * k1,
    (a01 * a12 - a02 * a11) * k2,
    (a02 * a10 - a00 * a12) * k2,
    (a00 * a11 - a01 * a10) * k2,
  ];
}

/**
 * The matrix of cofactors `C`, `Cᵢⱼ = (−1)^(i+j)` times the minor of row i, column j: `C = det(M) (M⁻¹)ᵀ`
 * when M is invertible, and defined for every M, since `Mᵀ C = det(M) I` always. For normals it is
 * `(M⁻¹)ᵀ` up to a factor (a flip when det < 0), so it still turns them right when M flattens space
 * to a plane (rank 2: then every normal goes to ± the plane's normal, or 0).
 */
export function cofactor(m: Mat3): Mat3 {
  const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m as unknown as readonly [
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
  ];
  return unsafeFromArray([
    m11 * m22 - m12 * m21,
    m12 * m20 - m10 * m22,
    m10 * m21 - m11 * m20,
    m02 * m21 - m01 * m22,
    m00 * m22 - m02 * m20,
    m01 * m20 - m00 * m21,
    m01 * m12 - m02 * m11,
    m02 * m10 - m00 * m12,
    m00 * m11 - m01 * m10,
  ]);
}

/**
 * `M⁻¹ = adj(M) / det M`.
 * @throws RangeError when M is singular (see `inverseTranspose`).
 */
export function invert(m: Mat3): Mat3 {
  return transpose(unsafeFromArray(inverseTranspose(m, 'matrix')));
}

/** `M v` (v a column vector): `(M v)ᵢ = Σⱼ Mᵢⱼ vⱼ`. */
export function transformVector(m: Mat3, v: Vec3): Vec3 {
  const x = v[0],
    y = v[1],
    z = v[2];
  return [m[0]! * x + m[1]! * y + m[2]! * z, m[3]! * x + m[4]! * y + m[5]! * z, m[6]! * x + m[7]! * y + m[8]! * z];
}

/**
 * The lecture's matrix of a unit quaternion:
 * `[[1 − 2(y² + z²), 2(xy − wz), 2(xz + wy)], [2(xy + wz), 1 − 2(x² + z²), 2(yz − wx)],
 *   [2(xz − wy), 2(yz + wx), 1 − 2(x² + y²)]]`.
 * Valid for unit quaternions only (as the lecture warns): normalize first.
 */
export function fromQuat(q: Quat): Mat3 {
  const x = q[0],
    y = q[1],
    z = q[2],
    w = q[3];
  const x2 = x + x,
    y2 = y + y,
    z2 = z + z;
  const xx = x * x2,
    yy = y * y2,
    zz = z * z2;
  const xy = x * y2,
    xz = x * z2,
    yz = y * z2;
  const wx = w * x2,
    wy = w * y2,
    wz = w * z2;
  return unsafeFromArray([
    1 - (yy + zz),
    xy - wz,
    xz + wy,
    xy + wz,
    1 - (xx + zz),
    yz - wx,
    xz - wy,
    yz + wx,
    1 - (xx + yy),
  ]);
}

/**
 * Rodrigues' matrix `cos θ I + sin θ K + (1 − cos θ) n nᵀ` with `n = axis / ‖axis‖` and K the
 * cross-product matrix of n. (The lecture's slide writes `K²` for the `n nᵀ` term; the two differ:
 * `K² = n nᵀ − I`, so `cos θ I + sin θ K + (1 − cos θ) K²` is the same matrix written with I's
 * share moved. The term here is `n nᵀ`.) `1 − cos θ` is computed as `2 sin²(θ/2)` to keep its
 * digits at small angles.
 * @throws RangeError for a zero or non-finite axis, or a non-finite angle.
 */
export function fromAxisAngle(axis: Vec3, angle: number): Mat3 {
  const n = vec3.normalize(axis, 'rotation axis');
  if (!Number.isFinite(angle)) return fail(`The rotation angle ${angle} is not a finite number of radians.`);
  const c = Math.cos(angle),
    s = Math.sin(angle);
  const sh = Math.sin(angle / 2),
    t = 2 * sh * sh;
  const x = n[0],
    y = n[1],
    z = n[2];
  return unsafeFromArray([
    c + x * x * t,
    x * y * t - z * s,
    x * z * t + y * s,
    x * y * t + z * s,
    c + y * y * t,
    y * z * t - x * s,
    x * z * t - y * s,
    y * z * t + x * s,
    c + z * z * t,
  ]);
}

/** The active rotation about the basis axis k (0 = x, 1 = y, 2 = z). */
function axisRotation(k: number, angle: number): Mat3 {
  const c = Math.cos(angle),
    s = Math.sin(angle);
  if (k === 0) return unsafeFromArray([1, 0, 0, 0, c, -s, 0, s, c]);
  if (k === 1) return unsafeFromArray([c, 0, s, 0, 1, 0, -s, 0, c]);
  return unsafeFromArray([c, -s, 0, s, c, 0, 0, 0, 1]);
}

/** `Rx(α) = [[1, 0, 0], [0, cos α, −sin α], [0, sin α, cos α]]` (active; the lecture's slide prints its transpose). */
export function rotationX(angle: number): Mat3 {
  return axisRotation(0, angle);
}
/** `Ry(β) = [[cos β, 0, sin β], [0, 1, 0], [−sin β, 0, cos β]]`. */
export function rotationY(angle: number): Mat3 {
  return axisRotation(1, angle);
}
/** `Rz(γ) = [[cos γ, −sin γ, 0], [sin γ, cos γ, 0], [0, 0, 1]]` (active; the slide prints its transpose). */
export function rotationZ(angle: number): Mat3 {
  return axisRotation(2, angle);
}

/**
 * The matrix of Euler angles: intrinsic `'XYZ'` is `Rx(a0) Ry(a1) Rz(a2)`, extrinsic `'xyz'` is
 * `Rz(a2) Ry(a1) Rx(a0)` (see the conventions, the reference's front page).
 * @throws RangeError for an unknown convention or a non-finite angle.
 */
export function fromEuler(angles: Vec3, convention: EulerConvention): Mat3 {
  const info = conventionInfo(convention);
  if (!isFiniteTuple(angles, 3)) return fail(`The Euler angles ${show(angles)} must be 3 finite numbers of radians.`);
  const [r0, r1, r2] = [0, 1, 2].map((i) => axisRotation(info.axes[i]!, angles[i]!)) as [Mat3, Mat3, Mat3];
  return info.intrinsic ? multiply(multiply(r0, r1), r2) : multiply(multiply(r2, r1), r0);
}

/** The largest entry of `|MᵀM − I|`: 0 for an orthogonal matrix. */
export function orthogonalityError(m: Mat3): number {
  const mtm = multiply(transpose(m), m);
  let e = 0;
  for (let i = 0; i < 9; i++) e = Math.max(e, Math.abs(mtm[i]! - (i % 4 === 0 ? 1 : 0)));
  return e;
}

/** `RᵀR = I` (largest entry error) and `det R = 1`, both within `tolerance`. */
export function isRotation(m: Mat3, tolerance = 1e-9): boolean {
  return orthogonalityError(m) <= tolerance && Math.abs(determinant(m) - 1) <= tolerance;
}

/**
 * `K = [n]×`, the skew-symmetric matrix of the cross product: `K v = n × v` (the lecture's K in
 * Rodrigues' formula `R = I + sin θ K + (1 − cos θ) K²`).
 */
export function skew(n: Vec3): Mat3 {
  return unsafeFromArray([0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0]);
}

/**
 * `a bᵀ`, the outer product (`b` defaults to `a`): for a unit n, `n nᵀ v = (v · n) n` projects on the
 * axis. The lecture's summary writes it K²; for a unit n, `K² = n nᵀ − I`.
 */
export function outer(a: Vec3, b: Vec3 = a): Mat3 {
  return unsafeFromArray([0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => a[r]! * b[c]!)));
}

/** `w₁ A₁ + w₂ A₂ + …`, entry by entry (Rodrigues' formula as three weighted terms). */
export function weightedSum(terms: readonly (readonly [weight: number, m: Mat3])[]): Mat3 {
  return unsafeFromArray(Array.from({ length: 9 }, (_, k) => terms.reduce((sum, [w, m]) => sum + w * m[k]!, 0)));
}

/** `(1 − t) a + t b` entry by entry: the lecture's counter-example, not a rotation in general. */
export function lerp(a: Mat3, b: Mat3, t: number): Mat3 {
  const s = 1 - t;
  return unsafeFromArray(a.map((x, i) => s * x + t * b[i]!));
}

function column(a: readonly number[], k: number): Vec3 {
  return [a[k]!, a[3 + k]!, a[6 + k]!];
}

/** `x · 2^k`, exact, in two steps so that `2^k` itself never overflows or underflows. */
function timesPowerOfTwo(x: number, k: number): number {
  const half = Math.trunc(k / 2);
  return x * 2 ** half * 2 ** (k - half);
}

/**
 * `m = 2^exponent · unit` with the largest |entry| of `unit` about 1 (`unit = m` for the zero
 * matrix). Exact: scaling by a power of two changes exponents only. The SVD and the polar
 * decomposition work on `unit`, so that no square overflows or underflows at any scale.
 */
function withoutScale(m: Mat3): { unit: Mat3; exponent: number } {
  const largest = Math.max(...m.map(Math.abs));
  if (largest === 0 || !Number.isFinite(largest)) return { unit: m, exponent: 0 };
  const exponent = Math.floor(Math.log2(largest)) + 1;
  return { unit: unsafeFromArray(m.map((x) => timesPowerOfTwo(x, -exponent))), exponent };
}

const PAIRS = [
  [0, 1],
  [0, 2],
  [1, 2],
] as const;

/**
 * One-sided Jacobi (Hestenes) on a matrix of entries at most about 1: plane rotations on the right
 * orthogonalize the columns of M V; their lengths are the σ. A column whose σ is at most
 * `tinyRatio · σ_max` is replaced by a completion of the basis.
 */
function jacobi(m: readonly number[], tinyRatio: number): { U: Mat3; sigma: Vec3; V: Mat3 } {
  const a = [...m];
  const v = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  for (let sweep = 0; sweep < 60; sweep++) {
    let rotated = false;
    for (const [p, q] of PAIRS) {
      // The pair's own power-of-two scale: two tiny columns beside a large one keep their squares.
      let largest = 0;
      for (let i = 0; i < 3; i++) largest = Math.max(largest, Math.abs(a[3 * i + p]!), Math.abs(a[3 * i + q]!));
      if (largest === 0) continue;
      const k = 2 ** Math.min(1022, -Math.floor(Math.log2(largest)));
      let alpha = 0,
        beta = 0,
        gamma = 0;
      for (let i = 0; i < 3; i++) {
        const ap = a[3 * i + p]! * k,
          aq = a[3 * i + q]! * k;
        alpha += ap * ap;
        beta += aq * aq;
        gamma += ap * aq;
      }
      // rotations at the rounding level change nothing but the sweep count (below ε they never stop)
      if (gamma === 0 || Math.abs(gamma) <= Number.EPSILON * Math.sqrt(alpha * beta)) continue;
      rotated = true;
      const zeta = (beta - alpha) / (2 * gamma);
      // t = sign ζ / (|ζ| + √(1 + ζ²)); columns of very different lengths give a ζ whose square overflows.
      const root = Math.abs(zeta) < 1e150 ? Math.sqrt(1 + zeta * zeta) : Math.abs(zeta);
      const t = (zeta >= 0 ? 1 : -1) / (Math.abs(zeta) + root);
      const c = 1 / Math.sqrt(1 + t * t),
        s = c * t;
      for (const x of [a, v]) {
        for (let i = 0; i < 3; i++) {
          const xp = x[3 * i + p]!,
            xq = x[3 * i + q]!;
          x[3 * i + p] = c * xp - s * xq;
          x[3 * i + q] = s * xp + c * xq;
        }
      }
    }
    if (!rotated) break;
  }
  const sigma = [0, 1, 2].map((k) => vec3.length(column(a, k))) as [number, number, number];
  // U's columns: the normalized columns of M V; where σ is (numerically) zero, complete the basis.
  const order = [0, 1, 2].sort((i, j) => sigma[j]! - sigma[i]!);
  const [i0, i1, i2] = order as [number, number, number];
  const tiny = tinyRatio * sigma[i0]!;
  const u: Vec3[] = [];
  u[i0] = sigma[i0]! > 0 ? vec3.normalize(column(a, i0)) : [1, 0, 0];
  // a column so small beside its pair that their products underflowed (subnormal entries) was never
  // rotated and may still lean on the others: it is completed as a zero σ's column would be
  // a normal column is ⟂ to 10⁻¹⁵
  const apart = (u: Vec3, ...others: Vec3[]) => others.every((o) => Math.abs(vec3.dot(u, o)) <= 1e-12);
  const c1 = sigma[i1]! > tiny ? vec3.normalize(column(a, i1)) : null;
  u[i1] = c1 && apart(c1, u[i0]!) ? c1 : vec3.anyPerpendicular(u[i0]!);
  const c2 = sigma[i2]! > tiny ? vec3.normalize(column(a, i2)) : null;
  u[i2] = c2 && apart(c2, u[i0]!, u[i1]!) ? c2 : vec3.cross(u[i0]!, u[i1]!);
  const U = unsafeFromArray([0, 1, 2].flatMap((r) => [u[0]![r]!, u[1]![r]!, u[2]![r]!]));
  return { U, sigma, V: unsafeFromArray(v) };
}

/**
 * Singular value decomposition `M = U Σ Vᵀ` by one-sided Jacobi (Hestenes), on M scaled by a power
 * of two (exact) so that it works at any scale. Accurate for every 3×3 input, including
 * rank-deficient ones: a σ below 1e-15 σ_max counts as zero, its column of U completes the basis.
 * Returns U and V orthogonal (det ±1), σ ≥ 0, unsorted.
 */
export function svd(m: Mat3): { U: Mat3; sigma: Vec3; V: Mat3 } {
  const { unit, exponent } = withoutScale(m);
  const { U, sigma, V } = jacobi(unit, 1e-15);
  return { U, sigma: sigma.map((x) => timesPowerOfTwo(x, exponent)) as unknown as Vec3, V };
}

/** The sum of the logarithms of the lengths of the rows (or columns) of m: log of their product, without overflow. */
function logLengths(m: readonly number[]): number {
  return [0, 1, 2].reduce((sum, r) => sum + Math.log(vec3.length([m[3 * r]!, m[3 * r + 1]!, m[3 * r + 2]!])), 0);
}

/**
 * Polar decomposition `M = R D` (lecture, Shoemake & Duff): from the SVD `M = W Σ Vᵀ`,
 * `R = W Vᵀ` and `D = V Σ Vᵀ`, symmetric positive semi-definite. When det M < 0 no rotation R
 * has a PSD D: the column of W of the smallest σ is flipped, so R is still a rotation (det +1,
 * the nearest one to M) and the reflection goes into D (one negative eigenvalue, −σ_min).
 * R is the rotation nearest to M (Frobenius norm).
 *
 * Right at any scale: M is first scaled by a power of two (exact), and one-sided Jacobi, which keeps
 * every digit of a matrix whose columns have very different lengths, is run on Mᵀ when the rows are
 * the more unequal (a typed row `1e20, 0, 0`): the side whose lengths' product is the smaller, i.e.
 * the nearer to |det M| (Hadamard). Only an exactly zero σ is completed: small σ of such graded
 * matrices are accurate.
 */
export function polar(m: Mat3): { R: Mat3; D: Mat3 } {
  const { unit } = withoutScale(m);
  const byRows = logLengths(unit) < logLengths(transpose(unit));
  const { U, sigma, V } = jacobi(byRows ? transpose(unit) : unit, 0);
  const [left, right] = byRows ? [V, U] : [U, V]; // M = left Σ rightᵀ
  let w = left;
  if (determinant(left) * determinant(right) < 0) {
    const k = sigma[0] <= sigma[1] && sigma[0] <= sigma[2] ? 0 : sigma[1] <= sigma[2] ? 1 : 2;
    w = unsafeFromArray(left.map((x, i) => (i % 3 === k ? -x : x)));
  }
  const R = multiply(w, transpose(right));
  const rtm = multiply(transpose(R), m);
  const D = unsafeFromArray(rtm.map((x, i) => 0.5 * (x + rtm[3 * (i % 3) + Math.floor(i / 3)]!)));
  return { R, D };
}

/** The rotation nearest to m: `polar(m).R`. Use it to clean up a matrix that drifted. */
export function orthonormalize(m: Mat3): Mat3 {
  return polar(m).R;
}

/**
 * The lecture's iteration for the rotation of the polar decomposition,
 * `R₀ = M, Rᵢ₊₁ = ½ (Rᵢ + (Rᵢ⁻¹)ᵀ)`: every iterate, until two agree to 1e-15 or after
 * `maxSteps`. It converges (quadratically near the end) to the orthogonal factor of M, a
 * rotation when det M > 0 (a reflection when det M < 0).
 * @throws RangeError when M is singular.
 */
export function polarIteration(m: Mat3, maxSteps = 60): Mat3[] {
  const steps: Mat3[] = [m];
  let r: readonly number[] = m;
  for (let i = 0; i < maxSteps; i++) {
    const invT = inverseTranspose(r, 'matrix');
    const next = r.map((x, j) => 0.5 * (x + invT[j]!));
    steps.push(unsafeFromArray(next));
    const change = Math.max(...next.map((x, j) => Math.abs(x - r[j]!)));
    r = next;
    if (change <= 1e-15) break;
  }
  return steps;
}

/**
 * The normal matrix `(M⁻¹)ᵀ` of the upper-left 3×3 M of a 4×4 model matrix (lecture, "Normal
 * Transform": `n' · t' = 0` for every tangent `t' = M t` requires `Nᵀ M = I`). Computed as the
 * cofactor matrix over det M, with no inverse and no transpose.
 * @throws RangeError when the 3×3 part is singular.
 */
export function normalMatrix(m4: Mat4): Mat3 {
  return normalMatrixOf(m4, "model matrix's 3×3 part");
}

/** `normalMatrix`, its error naming the matrix as `what` (mat4.invert inverts an affine matrix with it). */
export function normalMatrixOf(m4: Mat4, what: string): Mat3 {
  return unsafeFromArray(
    cofactorsOverDet(m4[0]!, m4[1]!, m4[2]!, m4[4]!, m4[5]!, m4[6]!, m4[8]!, m4[9]!, m4[10]!, what),
  );
}
