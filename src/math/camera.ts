/**
 * The view matrix (lecture, "View matrix"): Cam = [right up back eye] takes camera coordinates to
 * world coordinates, View = Cam⁻¹ takes world to camera coordinates. The camera looks along −Z,
 * y is up on screen, x to the right (OpenGL, three.js, gl-matrix).
 * @module
 */
import type { Mat4, Vec3 } from './types';
import { fail, isFiniteTuple, show } from './fail';
import * as vec3 from './vec3';

/** right, up', back (orthonormal, right-handed) of a camera at eye looking at target. */
function basis(eye: Vec3, target: Vec3, up: Vec3): { right: Vec3; up: Vec3; back: Vec3 } {
  if (![eye, target, up].every((v) => isFiniteTuple(v, 3))) {
    return fail(`The camera's eye ${show(eye)}, target ${show(target)} and up ${show(up)} must be finite.`);
  }
  const toEye = vec3.sub(eye, target);
  if (vec3.length(toEye) === 0) return fail('The camera cannot look at its own position: eye and target must differ.');
  const back = vec3.normalize(toEye);
  const upLength = vec3.length(up);
  const side = vec3.cross(up, back);
  if (!(upLength > 0)) return fail(`The up vector ${show(up)} is zero: it gives no direction up.`);
  if (vec3.length(side) <= 1e-12 * upLength) {
    return fail(`The up vector ${show(up)} is parallel to the view direction: choose an up that is not.`);
  }
  const right = vec3.normalize(side);
  return { right, up: vec3.cross(back, right), back };
}

/**
 * View matrix (world → view) like gluLookAt, three.js and gl-matrix: `back = normalize(eye − target)`,
 * `right = normalize(up × back)`, `up' = back × right`, `View = [[Oᵀ, −Oᵀ eye], [0, 1]]`, O = [right up' back].
 * @throws RangeError when up is zero or parallel to the view direction, or eye = target.
 */
export function lookAt(eye: Vec3, target: Vec3, up: Vec3): Mat4 {
  const { right: r, up: u, back: b } = basis(eye, target, up);
  return [
    r[0],
    r[1],
    r[2],
    -vec3.dot(r, eye),
    u[0],
    u[1],
    u[2],
    -vec3.dot(u, eye),
    b[0],
    b[1],
    b[2],
    -vec3.dot(b, eye),
    0,
    0,
    0,
    1,
  ] as unknown as Mat4;
}

/**
 * The camera frame (view → world), `Cam = [[right up' back eye], [0 0 0 1]] = lookAt(…)⁻¹`, built
 * directly from its columns rather than by inverting.
 * @throws RangeError when up is zero or parallel to the view direction, or eye = target.
 */
export function frame(eye: Vec3, target: Vec3, up: Vec3): Mat4 {
  const { right: r, up: u, back: b } = basis(eye, target, up);
  return [r[0], u[0], b[0], eye[0], r[1], u[1], b[1], eye[1], r[2], u[2], b[2], eye[2], 0, 0, 0, 1] as unknown as Mat4;
}

/**
 * The eye of a spherical camera around target, y up (three.js `Spherical`): `theta` is the azimuth
 * about +y from +z towards +x, `phi` the polar angle from +y (φ = π/2 on the horizon):
 * `eye = target + radius (sin φ sin θ, cos φ, sin φ cos θ)`.
 */
export function spherical(theta: number, phi: number, radius: number, target: Vec3): Vec3 {
  const s = Math.sin(phi);
  return [
    target[0] + radius * s * Math.sin(theta),
    target[1] + radius * Math.cos(phi),
    target[2] + radius * s * Math.cos(theta),
  ];
}

/**
 * The front vector of a first-person (yaw/pitch) camera, LearnOpenGL's convention, y up:
 * `front = (cos yaw cos pitch, sin pitch, sin yaw cos pitch)` (unit length). yaw is about +y from +x towards +z,
 * so yaw = −π/2 looks along −z (the default camera's view direction); pitch is the angle above the horizon.
 * The camera turns about its own eye: `View = lookAt(eye, eye + front, [0, 1, 0])`; at pitch = ±π/2 front is
 * parallel to up and lookAt throws (LearnOpenGL holds the pitch within ±89°).
 * Beside `spherical`: its θ is the azimuth of the *eye* about the target, the yaw that of the direction the
 * camera looks; the spherical camera looking at its target from the same eye has
 * `yaw = −π/2 − θ` and `pitch = φ − π/2` (its view direction is −(sin φ sin θ, cos φ, sin φ cos θ)).
 */
export function yawPitchFront(yawRad: number, pitchRad: number): Vec3 {
  const c = Math.cos(pitchRad);
  return [Math.cos(yawRad) * c, Math.sin(pitchRad), Math.sin(yawRad) * c];
}
