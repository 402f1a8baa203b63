/** A quaternion held with an angle slider: the slider turns it about its own axis (one rule for every page). */
import { DEG, quat, vec3, type Quat, type Vec3 } from '../math';

/**
 * q's own axis, its first non-zero component positive (so that q and −q share it); `fallback` when q has none (θ = 0).
 */
export function axisOf(q: Quat, fallback: Vec3): Vec3 {
  const s: Vec3 = [q[0], q[1], q[2]];
  if (s.every((x) => x === 0)) return fallback;
  const n = vec3.normalize(s);
  return n.find((x) => x !== 0)! > 0 ? n : (n.map((x) => -x + 0) as unknown as Vec3); // + 0: no −0
}

/**
 * θ in degrees, in [−360°, 360°], such that q normalized is (n sin(θ/2), cos(θ/2)) with n = ±axis (q's own axis up to
 * sign).
 */
export function angleAboutDeg(q: Quat, axis: Vec3): number {
  const u = quat.normalize(q);
  const s: Vec3 = [u[0], u[1], u[2]];
  const sign = vec3.dot(s, axis) < 0 ? -1 : 1;
  return (2 * Math.atan2(sign * vec3.length(s), u[3])) / DEG;
}
