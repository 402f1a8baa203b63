/**
 * Unit quaternions as points of the 3-sphere S³ ⊂ ℝ⁴, seen in ℝ³ by the **stereographic projection from −1**:
 * p(q) = (x, y, z) / (1 + w), for q = [x, y, z, w] with ‖q‖ = 1.
 *
 * - The identity 1 = (0, 0, 0, 1) goes to the origin; q = (n sin(θ/2), cos(θ/2)), the rotation by θ about n, goes to
 *   tan(θ/4) n (as θ runs 0 → 720°, its point runs along the line of n, through infinity at θ = 360°, back to 0).
 * - |p(q)| = 1 ⇔ w = 0: the unit sphere is the half turns (θ = 180°); inside it, |θ| < 180° (w > 0).
 * - p(−q) = −p(q) / |p(q)|² (the inversion in the unit sphere, then the antipode): q and −q, one rotation, two points.
 * - Great circles of S³ go to circles, or to lines when they pass through −1 (slerp paths are arcs of them).
 * - Singular case **at q = −1** (w = −1: the centre of the projection): it has no image; `project` returns null.
 *   Near it, |p| grows as 2 / ‖q + 1‖: the point runs off to infinity.
 *
 * @module
 */
import { fail, isFiniteTuple, show } from './fail';
import type { Quat, Vec3 } from './types';

const unitQuatOrFail = (q: Quat, name: string): void => {
  if (!isFiniteTuple(q, 4)) fail(`s3.${name}: q must be 4 finite numbers [x, y, z, w], got ${show(q)}`);
};

/**
 * The stereographic projection from −1 of a unit quaternion q = [x, y, z, w]: (x, y, z) / (1 + w); null at q = −1
 * (1 + w = 0), which has no image. q is taken as given (a page passes q/‖q‖): for any 4-vector off the hyperplane
 * w = −1 this is the central projection from (0, 0, 0, −1) onto w = 0, so a chord of S³ (LERP's path) goes to the
 * straight segment between its ends' images. A non-finite q is a RangeError.
 */
export function project(q: Quat): Vec3 | null {
  unitQuatOrFail(q, 'project');
  const d = 1 + q[3];
  if (d === 0) return null;
  return [q[0] / d, q[1] / d, q[2] / d];
}

/**
 * The inverse of `project`: the unit quaternion whose image is p, (2p, 1 − |p|²) / (1 + |p|²). Every point of ℝ³ has
 * one (only −1 is missing from the image). A non-finite p is a RangeError.
 */
export function unproject(p: Vec3): Quat {
  if (!isFiniteTuple(p, 3)) fail(`s3.unproject: p must be 3 finite numbers, got ${show(p)}`);
  const r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
  const k = 2 / (1 + r2);
  return [k * p[0], k * p[1], k * p[2], (1 - r2) / (1 + r2)];
}

/**
 * The image of −q from the image p of q: p(−q) = −p / |p|²; null at p = 0 (q = 1, whose opposite −1 has no image).
 * The inversion in the unit sphere (|p| ↦ 1/|p|) followed by the antipode: −q is as far outside the sphere as q is
 * inside. A non-finite p is a RangeError.
 */
export function opposite(p: Vec3): Vec3 | null {
  if (!isFiniteTuple(p, 3)) fail(`s3.opposite: p must be 3 finite numbers, got ${show(p)}`);
  const r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
  if (r2 === 0) return null;
  return [-p[0] / r2, -p[1] / r2, -p[2] / r2];
}

/** The largest |a · b| for which a and b span one great circle: past it, b = ±a (to rounding) and any circle does. */
const SPAN_LIMIT = 1 - 1e-12;

/**
 * The arc of the great circle of S³ from unit a through unit b, as `samples + 1` points of S³ (not projected): the
 * point at angle φ = i/samples × `turns` × 2π from a, cos φ a + sin φ c, with c the unit direction of b − (a · b) a.
 * `turns` = 1 is the whole circle (its last point is a again), which holds q1, q2, −q1 and −q2: slerp's short and long
 * paths are two arcs of it. RangeError when b = ±a (to 10⁻¹²: every great circle through a passes through b), or when
 * a, b are not finite or samples is not a whole number ≥ 1.
 */
export function greatCircle(a: Quat, b: Quat, samples: number, turns = 1): Quat[] {
  unitQuatOrFail(a, 'greatCircle');
  unitQuatOrFail(b, 'greatCircle');
  if (!Number.isInteger(samples) || samples < 1) fail(`s3.greatCircle: samples must be a whole number ≥ 1`);
  const ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (Math.abs(ab) > SPAN_LIMIT) fail(`s3.greatCircle: b = ±a spans no single great circle, got a · b = ${ab}`);
  const c0 = [b[0] - ab * a[0], b[1] - ab * a[1], b[2] - ab * a[2], b[3] - ab * a[3]];
  const length = Math.hypot(...c0);
  const c = c0.map((x) => x / length);
  return Array.from({ length: samples + 1 }, (_, i) => {
    const phi = (2 * Math.PI * turns * i) / samples;
    const ca = Math.cos(phi),
      sa = Math.sin(phi);
    return [ca * a[0] + sa * c[0]!, ca * a[1] + sa * c[1]!, ca * a[2] + sa * c[2]!, ca * a[3] + sa * c[3]!] as Quat;
  });
}

/**
 * The projection of a path of S³ (a great circle, a slerp, a family q(θ)), point by point: `project` of each, null
 * at −1 and for a point past `radius` (|p| > radius: off the picture), so that a drawing breaks the line there
 * rather than joining two far ends. A path through −1 is a line through infinity: its two ends come back from
 * opposite sides.
 */
export function projectPath(path: readonly Quat[], radius = Infinity): (Vec3 | null)[] {
  return path.map((q) => {
    const p = project(q);
    return p && Math.hypot(p[0], p[1], p[2]) <= radius ? p : null;
  });
}
