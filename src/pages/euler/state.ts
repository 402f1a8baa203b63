/**
 * Euler angles & gimbal lock: the angles of one convention, and a second orientation to compare
 * the Euler-angle path with the shortest one. Everything shown is derived here, purely.
 */
import { euler, mat3, quat, vec3, type EulerConvention, type Mat3, type Quat, type Vec3 } from '../../math';
import { ParamReader, urlNumbers } from '../../ui/url';
import type { Parsed } from '../../ui/page';
import { canonicalAnglesDeg, convertAnglesDeg, toRad as rad, withAngle } from '../../ui/euler-params';

export interface State {
  readonly convention: EulerConvention;
  readonly anglesDeg: Vec3;
  /** The other end of the path comparison, as angles of the same convention. */
  readonly toDeg: Vec3;
  /** How far along both paths their markers are, from 0 (this orientation) to 1 (the other). */
  readonly t: number;
}

export const DEFAULT_STATE: State = { convention: 'XYZ', anglesDeg: [30, 60, 20], toDeg: [-80, 30, 150], t: 0.5 };
const DEG = Math.PI / 180;

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const convention = read.oneOf('conv', euler.CONVENTIONS, DEFAULT_STATE.convention);
  const angles = (name: string, fallback: Vec3) => canonicalAnglesDeg(read.numbers(name, 3, fallback, -1e4, 1e4) as unknown as Vec3, convention);
  const anglesDeg = angles('euler', DEFAULT_STATE.anglesDeg);
  const toDeg = angles('to', DEFAULT_STATE.toDeg);
  const [t] = read.numbers('t', 1, [DEFAULT_STATE.t], 0, 1);
  return { state: { convention, anglesDeg, toDeg, t: t! }, ignored: read.ignored };
}

export function serialize(state: State): URLSearchParams {
  const p = new URLSearchParams();
  p.set('conv', state.convention);
  p.set('euler', urlNumbers(state.anglesDeg));
  p.set('to', urlNumbers(state.toDeg));
  p.set('t', urlNumbers([state.t]));
  return p;
}

export { withAngle };

/** Another convention: both orientations stay, their angles are re-derived. */
export function withConvention(state: State, convention: EulerConvention): State {
  return { ...state, convention, anglesDeg: convertAnglesDeg(state.anglesDeg, state.convention, convention), toDeg: convertAnglesDeg(state.toDeg, state.convention, convention) };
}

/** The middle angle at its singular value nearest to the current one (the "lock it" button). */
export function atLock(state: State): State {
  const info = euler.conventionInfo(state.convention);
  const b = state.anglesDeg[1];
  const lock = info.properEuler ? (b < 90 ? 0 : 180) : b < 0 ? -90 : 90;
  return withAngle(state, 1, lock);
}

export const TIP: Vec3 = [1.6, 0, 0]; // the point of the body whose paths are traced (the tip of x′)
const SAMPLES = 96;
export const TRY_DEG = 5; // the small rotation asked about the lost axis

export interface Derived {
  readonly q: Quat;
  readonly R: Mat3;
  /** The angles in the order of the written product (outer ring first). */
  readonly ringAnglesRad: readonly number[];
  readonly ringFactors: readonly { axis: number; index: 0 | 1 | 2 }[];
  readonly intrinsic: boolean;
  readonly properEuler: boolean;
  readonly distanceToLockDeg: number;
  readonly locked: 1 | -1 | null;
  /** Singular values of the Jacobian (angles → rotation), largest first, and its numerical rank. */
  readonly sigma: readonly [number, number, number];
  readonly rank: number;
  /** The world direction the angles turn about least (the lost one at the lock). */
  readonly weakAxis: Vec3;
  /** The angle changes (degrees) that best give a TRY_DEG turn about weakAxis, and how much of it they miss. */
  readonly attempt: { readonly deltaDeg: Vec3; readonly missedDeg: number };
  readonly paths: {
    readonly euler: Vec3[];
    readonly slerp: Vec3[];
    readonly eulerTurnDeg: number;
    readonly slerpTurnDeg: number;
    readonly eulerTipLength: number;
    readonly slerpTipLength: number;
    /** Both paths at the state's t: the tip's position and how far the body has turned so far. */
    readonly at: {
      readonly euler: Vec3;
      readonly slerp: Vec3;
      readonly eulerTurnDeg: number;
      readonly slerpTurnDeg: number;
      /** The angle between the two orientations at t: how far apart the two ways are. */
      readonly apartDeg: number;
    };
  };
  /** The lecture's example Rx(α) Ry(π/2) Rz(γ) with the current α and γ. */
  readonly lecture: { readonly rows: number[][]; readonly sumDeg: number };
}

function polylineLength(points: readonly Vec3[]): number {
  let sum = 0;
  for (let i = 1; i < points.length; i++) sum += vec3.length(vec3.sub(points[i]!, points[i - 1]!));
  return sum;
}

export function derive(state: State): Derived {
  const angles = rad(state.anglesDeg);
  const info = euler.conventionInfo(state.convention);
  const q = quat.fromEuler(angles, state.convention);
  const order = (info.intrinsic ? [0, 1, 2] : [2, 1, 0]) as (0 | 1 | 2)[];
  const J = euler.jacobian(angles, state.convention);
  const { U, sigma, V } = mat3.svd(J);
  const sortedIdx = [0, 1, 2].sort((i, j) => sigma[j]! - sigma[i]!);
  const sorted = sortedIdx.map((i) => sigma[i]!) as unknown as [number, number, number];
  const weakest = sortedIdx[2]!;
  const weakAxis: Vec3 = [U[weakest]!, U[3 + weakest]!, U[6 + weakest]!];
  const rank = sorted.filter((s) => s > 1e-9 * sorted[0]).length;
  // Least squares: δ = V Σ⁺ Uᵀ ω for ω = TRY_DEG about weakAxis; what J δ misses is the lost part.
  const omega = vec3.scale(weakAxis, TRY_DEG * DEG);
  const delta = [0, 0, 0];
  for (let k = 0; k < 3; k++) {
    if (sigma[k]! <= 1e-9 * sorted[0]) continue;
    const coefficient = (U[k]! * omega[0] + U[3 + k]! * omega[1] + U[6 + k]! * omega[2]) / sigma[k]!;
    for (let i = 0; i < 3; i++) delta[i] = delta[i]! + V[3 * i + k]! * coefficient;
  }
  const achieved = mat3.transformVector(J, delta as unknown as Vec3);
  const missedDeg = vec3.length(vec3.sub(omega, achieved)) / DEG;

  const qTo = quat.fromEuler(rad(state.toDeg), state.convention);
  const eulerQs: Quat[] = [], slerpQs: Quat[] = [];
  for (let i = 0; i <= SAMPLES; i++) {
    const t = i / SAMPLES;
    eulerQs.push(quat.fromEuler(euler.lerp(angles, rad(state.toDeg), t), state.convention));
    slerpQs.push(quat.slerp(q, qTo, t));
  }
  const turn = (qs: Quat[]) => qs.slice(1).reduce((sum, x, i) => sum + quat.angleBetween(qs[i]!, x), 0) / DEG;
  const eulerPath = eulerQs.map((x) => quat.rotate(x, TIP));
  const slerpPath = slerpQs.map((x) => quat.rotate(x, TIP));
  // at t: the Euler path's turn so far is its sampled turn up to t, closed by the exact orientation at t
  const eulerAtT = quat.fromEuler(euler.lerp(angles, rad(state.toDeg), state.t), state.convention);
  const slerpAtT = quat.slerp(q, qTo, state.t);
  const before = eulerQs.slice(0, Math.floor(state.t * SAMPLES) + 1);

  const lectureRows = mat3.toRows(mat3.multiply(mat3.multiply(mat3.rotationX(angles[0]), mat3.rotationY(Math.PI / 2)), mat3.rotationZ(angles[2])));
  return {
    q, R: mat3.fromQuat(q),
    ringAnglesRad: order.map((i) => angles[i]),
    ringFactors: order.map((i) => ({ axis: info.axes[i]!, index: i })),
    intrinsic: info.intrinsic, properEuler: info.properEuler,
    distanceToLockDeg: euler.distanceToGimbalLock(angles, state.convention) / DEG,
    locked: euler.lockedCombination(angles, state.convention, 1e-9),
    sigma: sorted, rank, weakAxis,
    attempt: { deltaDeg: delta.map((x) => x / DEG) as unknown as Vec3, missedDeg },
    paths: {
      euler: eulerPath, slerp: slerpPath,
      eulerTurnDeg: turn(eulerQs), slerpTurnDeg: quat.angleBetween(q, qTo) / DEG,
      eulerTipLength: polylineLength(eulerPath), slerpTipLength: polylineLength(slerpPath),
      at: {
        euler: quat.rotate(eulerAtT, TIP), slerp: quat.rotate(slerpAtT, TIP),
        eulerTurnDeg: turn([...before, eulerAtT]), slerpTurnDeg: quat.angleBetween(q, slerpAtT) / DEG,
        apartDeg: quat.angleBetween(eulerAtT, slerpAtT) / DEG,
      },
    },
    lecture: { rows: lectureRows, sumDeg: state.anglesDeg[0] + state.anglesDeg[2] },
  };
}
