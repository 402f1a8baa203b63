/**
 * The value types of the math module. All are readonly: functions return new values and never
 * change their inputs. Matrices are stored row-major, `m[3 * row + col]` for a Mat3 and
 * `m[4 * row + col]` for a Mat4, as printed in the lecture; build and read them with
 * `fromRows` / `toRows` (the brand keeps a Mat3, a Mat4 and a plain array apart).
 * @module
 */
/** A point of the screen `[x, y]` (the ArcBall: normalized units, the ball is the unit circle). */
export type Vec2 = readonly [number, number];
/** `[x, y, z]`: a column vector, a point or a direction (right-handed axes). Readonly. */
export type Vec3 = readonly [number, number, number];
/** `[x, y, z, w]`: vector part first, scalar last (lecture, three.js, gl-matrix). */
export type Quat = readonly [number, number, number, number];

declare const mat3Brand: unique symbol;
declare const mat4Brand: unique symbol;
/**
 * 3×3 matrix, row-major: `m[3 * row + col]`, as printed in the lecture. Acts on column vectors, `v' = M v`.
 * Build and read it with `mat3.fromRows` / `mat3.toRows`; functions return new values.
 */
export type Mat3 = readonly number[] & { readonly [mat3Brand]: true };
/**
 * 4×4 homogeneous matrix, row-major: `m[4 * row + col]`, as printed in the lecture (translation in the
 * last column). Build and read it with `mat4.fromRows` / `mat4.toRows`; column-major (three.js
 * `.elements`, gl-matrix, WebGL) only through `mat4.toColumnMajor` / `mat4.fromColumnMajor`.
 */
export type Mat4 = readonly number[] & { readonly [mat4Brand]: true };

/** A rotation of `angle` radians about the unit vector `axis` (right-hand rule). */
export interface AxisAngle {
  readonly axis: Vec3;
  readonly angle: number;
}

/** Intrinsic (rotating axes) Euler conventions: upper case. */
export type IntrinsicConvention =
  'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX' | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';
/** Extrinsic (fixed axes) Euler conventions: lower case. */
export type ExtrinsicConvention = Lowercase<IntrinsicConvention>;
/** One of the 24 conventions: `'XYZ'` is `Rx(a0) Ry(a1) Rz(a2)`, `'xyz'` is `Rz(a2) Ry(a1) Rx(a0)`. */
export type EulerConvention = IntrinsicConvention | ExtrinsicConvention;
