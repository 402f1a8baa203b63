/**
 * Euler angles in degrees as the sliders and URLs hold them: one rule for every page. Angles are kept
 * exactly as typed (400°, β = 100° in XYZ): the Euler lerp interpolates them and their quaternion's
 * sign follows them. A slider whose range cannot show a value clamps its thumb; its field and the URL
 * keep the value. The same rotation's canonical angles may be shown beside, never instead.
 */
import { DEG, euler, quat, type EulerConvention, type Vec3 } from '../math';
import { snapNoise, type ParamReader } from './url';

export const toRad = (v: Vec3): Vec3 => [v[0] * DEG, v[1] * DEG, v[2] * DEG];
export const toDeg = (v: Vec3): Vec3 => [v[0] / DEG, v[1] / DEG, v[2] / DEG];
/** Angles computed from a rotation, in degrees, without their rounding noise (30.000000000000018 → 30): for links. */
const computedDeg = (v: Vec3): Vec3 => [snapDeg(v[0] / DEG), snapDeg(v[1] / DEG), snapDeg(v[2] / DEG)];
/** Degrees computed through radians carry noise of the turn (see snapNoise). */
const snapDeg = (deg: number) => snapNoise(deg, 360);

/** The middle slider's range: the canonical range of euler.fromQuat, in degrees. */
export function middleRangeDeg(convention: EulerConvention): [number, number] {
  const [lo, hi] = euler.middleAngleRange(convention);
  return [lo / DEG, hi / DEG];
}

/**
 * The same rotation's angles within the sliders' ranges: unchanged when already there, else euler.fromQuat's (400° →
 * 40°). A form to show beside the typed angles.
 */
export function canonicalAnglesDeg(anglesDeg: Vec3, convention: EulerConvention): Vec3 {
  const [lo, hi] = middleRangeDeg(convention);
  const inRange =
    Math.abs(anglesDeg[0]) <= 180 && Math.abs(anglesDeg[2]) <= 180 && anglesDeg[1] >= lo && anglesDeg[1] <= hi;
  return inRange ? anglesDeg : computedDeg(euler.fromQuat(quat.fromEuler(toRad(anglesDeg), convention), convention));
}

/** The same rotation's angles in another convention. */
export function convertAnglesDeg(anglesDeg: Vec3, from: EulerConvention, to: EulerConvention): Vec3 {
  return computedDeg(euler.fromQuat(quat.fromEuler(toRad(anglesDeg), from), to));
}

/** The same angle within [−180°, 180°] (exact: `%` is); unchanged when already there. */
export function wrapDeg(deg: number): number {
  if (Math.abs(deg) <= 180) return deg;
  const r = (deg % 360) + 0; // + 0: no −0
  return r > 180 ? r - 360 : r < -180 ? r + 360 : r;
}

/** One of the three angles changed (a slider or its field): any finite angle, kept as typed (720° stays 720°). */
export function withAngle<S extends { readonly anglesDeg: Vec3 }>(state: S, index: 0 | 1 | 2, deg: number): S {
  const anglesDeg: [number, number, number] = [...state.anglesDeg];
  anglesDeg[index] = deg;
  return { ...state, anglesDeg };
}

/** A URL parameter of three Euler angles in degrees (within ±10⁴°, as every page's fields), kept as written. */
export function eulerAnglesParam(read: ParamReader, name: string, fallback: Vec3): Vec3 {
  return read.numbers(name, 3, fallback, -1e4, 1e4) as unknown as Vec3;
}
