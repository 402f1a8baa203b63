/**
 * Axis-angle `(n, θ)`: the rotation of θ radians about the unit axis n, right-hand rule; and the
 * rotation vector `θ n` (scipy's rotvec), the same two numbers in one vector. Angles in radians;
 * `(n, θ)`, `(−n, −θ)` and `(n, θ + 2π)` are the same rotation.
 * @module
 */
import type { AxisAngle, Mat3, Quat, Vec3 } from './types';
import { fail, isFiniteTuple, show } from './fail';
import * as quat from './quat';
import * as vec3 from './vec3';

/**
 * `(n, θ)` of a quaternion with `θ = 2 atan2(‖s‖, w) ∈ [0, π]` (q taken with w ≥ 0, as q ≡ −q; at θ = π, the
 * first non-zero component of n is positive) and
 * `n = s / ‖s‖`. atan2 keeps every digit of small angles, where `2 acos(w)` loses half of them;
 * angle 0 gives the axis `[1, 0, 0]`.
 * @throws RangeError for a zero or non-finite quaternion.
 */
export function fromQuat(q: Quat): AxisAngle {
  const u = quat.normalize(q);
  const k = u[3] < 0 ? -1 : 1;
  const s: Vec3 = [u[0] * k, u[1] * k, u[2] * k];
  const sn = vec3.length(s);
  if (sn === 0) return { axis: [1, 0, 0], angle: 0 };
  // At exactly π, n and −n are the same rotation: take the one whose first non-zero component is > 0.
  const flip = u[3] === 0 && (s[0] < 0 || (s[0] === 0 && (s[1] < 0 || (s[1] === 0 && s[2] < 0))));
  const n = vec3.normalize(s);
  return { axis: flip ? vec3.scale(n, -1) : n, angle: 2 * Math.atan2(sn, u[3] * k) };
}

/** `(n, θ)` of a rotation matrix, through its quaternion (accurate at and near π). */
export function fromMat3(m: Mat3): AxisAngle {
  return fromQuat(quat.fromMat3(m));
}

/**
 * The rotation vector `θ n` (scipy's `as_rotvec`): the unit axis times the angle in radians, with
 * `‖θ n‖ = θ ∈ [0, π]` (q taken with w ≥ 0; at exactly π, the axis of `fromQuat`). Takes a quaternion
 * (any non-zero one) or an axis-angle (any axis length, any angle). Exact at and near 0 and π: θ comes
 * from atan2 (see `fromQuat`), the axis from a normalization, with no difference of close numbers.
 * @throws RangeError for a zero or non-finite quaternion or axis, or a non-finite angle.
 */
export function toRotationVector(rotation: Quat | AxisAngle): Vec3 {
  const q = 'axis' in rotation ? quat.fromAxisAngle(rotation.axis, rotation.angle) : rotation;
  const { axis, angle } = fromQuat(q);
  return vec3.scale(axis, angle);
}

/**
 * `(n, θ)` of a rotation vector v: `θ = ‖v‖` radians, `n = v / ‖v‖` (scipy's `from_rotvec`; a vector
 * longer than π is accepted: it turns past the half turn). The zero vector gives angle 0 about
 * `[1, 0, 0]`. Exact at every length: no cancellation anywhere.
 * @throws RangeError for a non-finite vector.
 */
export function fromRotationVector(v: Vec3): AxisAngle {
  if (!isFiniteTuple(v, 3)) return fail(`The rotation vector ${show(v)} must be 3 finite components (radians).`);
  const angle = vec3.length(v);
  return angle === 0 ? { axis: [1, 0, 0], angle: 0 } : { axis: vec3.normalize(v), angle };
}

/**
 * Rodrigues' formula (lecture): `v' = cos θ v + sin θ n × v + (1 − cos θ)(n · v) n`, n = axis / ‖axis‖.
 * @throws RangeError for a zero or non-finite axis, or a non-finite angle.
 */
export function rotate(v: Vec3, axis: Vec3, angle: number): Vec3 {
  const n = vec3.normalize(axis, 'rotation axis');
  if (!Number.isFinite(angle)) return fail(`The rotation angle ${angle} is not a finite number of radians.`);
  const c = Math.cos(angle),
    s = Math.sin(angle),
    h = Math.sin(angle / 2);
  const nxv = vec3.cross(n, v);
  const k = 2 * h * h * vec3.dot(n, v); // (1 − cos θ)(n · v), with 1 − cos θ = 2 sin²(θ/2)
  return [c * v[0] + s * nxv[0] + k * n[0], c * v[1] + s * nxv[1] + k * n[1], c * v[2] + s * nxv[2] + k * n[2]];
}

/**
 * The lecture's rotation between two vectors, `n = u1 × u2 / ‖u1 × u2‖`, `θ = arccos(u1 · u2)`,
 * computed as `quat.rotationBetween` so that it stays exact for nearly equal and nearly opposite
 * vectors (for opposite ones, θ = π about an axis perpendicular to u1).
 * @throws RangeError for a zero or non-finite vector.
 */
export function between(u1: Vec3, u2: Vec3): AxisAngle {
  return fromQuat(quat.rotationBetween(u1, u2));
}
