/**
 * The ArcBall / trackball (lecture, after Shoemake 1992 and Bell's hyperbolic sheet). Screen points are
 * in normalized units: the ball is the unit circle, centred on the viewport, y up.
 * @module
 */
import type { Quat, Vec2, Vec3 } from './types';
import * as quat from './quat';
import * as vec3 from './vec3';

const SQRT1_2 = Math.SQRT1_2;

/**
 * The lecture's ProjectionArcBall, p in normalized screen units (the unit circle is the ball):
 * `d = ‖p‖; d < 1/√2 ? (p, √(1 − d²)) : (p, 1/(2d))`. The sphere and the hyperbola meet at
 * d = 1/√2 with the same height 1/√2, so the projection is continuous. Not normalized.
 */
export function project(p: Vec2): Vec3 {
  const d = Math.hypot(p[0], p[1]);
  return [p[0], p[1], d < SQRT1_2 ? Math.sqrt(1 - d * d) : 1 / (2 * d)];
}

/**
 * The rotation of a drag from p1 to p2 (normalized screen units): `quat.rotationBetween(u1, u2)` with
 * `u = project(p) / ‖project(p)‖`, i.e. about `u1 × u2` by `θ = arccos(u1 · u2)` (computed robustly).
 * Apply it to the orientation at the start of the drag: `q = rotation(p1, p2) q_start`.
 */
export function rotation(p1: Vec2, p2: Vec2): Quat {
  return quat.rotationBetween(vec3.normalize(project(p1)), vec3.normalize(project(p2)));
}

/**
 * Shoemake's ArcBall (1992) of a drag from p1 to p2: the quaternion product `q = û₂ û₁*` of the two unit
 * points seen as pure quaternions, `q = (u1 × u2, u1 · u2)` with `u = project(p) / ‖project(p)‖` (the
 * lecture's sphere + hyperbola, as `rotation`): a rotation about `u1 × u2` by **twice** the arc from u1 to u2,
 * so `shoemake(p1, p2) = rotation(p1, p2)²`. Apply it to the orientation at the press:
 * `q = shoemake(p_press, p) q_press`.
 * A product of successive drags telescopes, `shoemake(p1, p2) shoemake(p0, p1) = shoemake(p0, p2)`: the result
 * depends on the drag's ends only, and a closed gesture comes back. Singular cases: none. The same point gives
 * exactly (0, 0, 0, 1); opposite points cannot occur (every projected point has z > 0), and an arc past 90° (far
 * on the hyperbola, u1 · u2 < 0) gives w < 0: a turn past 180°, still continuous. Unit to rounding, normalized.
 */
export function shoemake(p1: Vec2, p2: Vec2): Quat {
  const u1 = vec3.normalize(project(p1)),
    u2 = vec3.normalize(project(p2));
  return quat.normalize([...vec3.cross(u1, u2), vec3.dot(u1, u2)] as Quat);
}
