/**
 * Euler angles & gimbal lock: the angles of one convention, and a second orientation to compare
 * the Euler-angle path with the shortest one. Everything shown is derived here, purely.
 */
import { DEG, euler, mat3, quat, vec3, type EulerConvention, type Mat3, type Quat, type Vec3 } from '../../math';
import { ParamReader, snapNoise, urlNumbers } from '../../ui/url';
import type { Parsed } from '../../ui/page';
import { memoLast } from '../../ui/memo';
import { claims } from '../../ui/claims';
import {
  canonicalAnglesDeg,
  convertAnglesDeg,
  toRad as rad,
  withAngle,
  wrapDeg,
  eulerAnglesParam,
} from '../../ui/euler-params';

export interface State {
  readonly convention: EulerConvention;
  readonly anglesDeg: Vec3;
  /** The other end of the path comparison, as angles of the same convention. */
  readonly toDeg: Vec3;
  /** How far along both paths their markers are, from 0 (this orientation) to 1 (the other). */
  readonly t: number;
}
/** What the orientation-only parts of the page read. */
type Orientation = Pick<State, 'anglesDeg' | 'convention'>;

export const DEFAULT_STATE: State = { convention: 'XYZ', anglesDeg: [30, 60, 20], toDeg: [-80, 30, 150], t: 0.5 };

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const convention = read.oneOf('conv', euler.CONVENTIONS, DEFAULT_STATE.convention);
  const angles = (name: string, fallback: Vec3) => eulerAnglesParam(read, name, fallback);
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

/**
 * The other orientation, typed as any finite angles: kept as typed, as the sliders and the URL keep
 * theirs (the Euler path interpolates these). `canonicalDeg` is the same orientation within the
 * sliders' ranges, to show beside; `changed` says how it differs: 'angles', each angle the same up to
 * whole turns (390° as 30°); 'orientation', the middle angle is beyond its range, so all three are
 * another triple of the same orientation; null, not at all.
 */
export function withTo(
  state: State,
  typedDeg: Vec3,
): { state: State; canonicalDeg: Vec3; changed: 'angles' | 'orientation' | null } {
  const wrapped = typedDeg.map(wrapDeg) as unknown as Vec3;
  const canonicalDeg = canonicalAnglesDeg(wrapped, state.convention);
  const differs = (a: Vec3, b: Vec3) => a.some((x, i) => x !== b[i]);
  return {
    state: { ...state, toDeg: [...typedDeg] },
    canonicalDeg,
    changed: differs(canonicalDeg, wrapped) ? 'orientation' : differs(wrapped, typedDeg) ? 'angles' : null,
  };
}

/** Another convention: both orientations stay, their angles are re-derived. */
export function withConvention(state: State, convention: EulerConvention): State {
  return {
    ...state,
    convention,
    anglesDeg: convertAnglesDeg(state.anglesDeg, state.convention, convention),
    toDeg: convertAnglesDeg(state.toDeg, state.convention, convention),
  };
}

/**
 * The lock value of the middle angle nearest to `middleDeg`: 90° + k 180° (Tait-Bryan), k 180° (proper
 * Euler); within the slider's range ±90°, or 0° and 180°. A typed β = 300° is near 270°, not 90°.
 */
function lockMiddleDeg(convention: EulerConvention, middleDeg: number): number {
  if (euler.conventionInfo(convention).properEuler) return 180 * Math.round(middleDeg / 180) + 0; // + 0: no −0
  return 90 + 180 * Math.round((middleDeg - 90) / 180);
}

/** The middle angle at its singular value nearest to the current one (the "lock it" button). */
export function atLock(state: State): State {
  return withAngle(state, 1, lockMiddleDeg(state.convention, state.anglesDeg[1]));
}

/**
 * The point of the body whose paths are traced: the tip of a rod off every body axis, so that no
 * turn about one of them (170° → −170° about x) leaves it where it is.
 */
export const TIP: Vec3 = vec3.scale(vec3.normalize([1, 0.6, 0.35]), 1.6);
const SAMPLES = 96;
export const TRY_DEG = 5; // the small rotation asked about the lost axis
/** Within this distance of the lock the middle angle counts as locked. */
export const LOCK_TOLERANCE_RAD = 1e-9;
/**
 * Closer than this to the lock (and not locked) a small turn about n is "near": TRY_DEG × the rates
 * is then off the exact change by more than 7 % (at 10°, 7 %; at 5°, 21 %; from 10° on it stays below).
 */
export const NEAR_LOCK_DEG = 10;
/**
 * The rounding of degrees → radians at the lock (90° is 6 × 10⁻¹⁷ rad off π/2): the distance shown is 0 below it, and
 * only there.
 */
export const LOCK_ROUNDING_RAD = 1e-15;
/**
 * The Jacobian's singular values are √(1 + cos d), 1, √(1 − cos d) at a distance d from the lock, so
 * σ_min/σ_max = tan(d/2): this threshold makes the numerical rank drop exactly where `locked` says so.
 */
export const RANK_TOLERANCE = Math.tan(LOCK_TOLERANCE_RAD / 2);

/**
 * Of the two triples of angles of one rotation (off the lock there are exactly two, up to turns of
 * 360°), the one whose largest change from `referenceDeg` is smallest; on a tie, the canonical one.
 */
function nearestAnglesDeg(
  q: Quat,
  convention: EulerConvention,
  referenceDeg: Vec3,
): { anglesDeg: Vec3; jumpDeg: number } {
  const [a, b, c] = euler.fromQuat(q, convention).map((x) => x / DEG) as unknown as Vec3;
  const other: Vec3 = [
    wrapDeg(a + 180),
    euler.conventionInfo(convention).properEuler ? -b : wrapDeg(180 - b),
    wrapDeg(c + 180),
  ];
  const jump = (x: Vec3) => Math.max(...x.map((v, i) => Math.abs(wrapDeg(v - referenceDeg[i]!))));
  const canonical = { anglesDeg: [a, b, c] as Vec3, jumpDeg: jump([a, b, c]) };
  const alternative = { anglesDeg: other, jumpDeg: jump(other) };
  return alternative.jumpDeg < canonical.jumpDeg - 1e-9 ? alternative : canonical;
}

/** One entry of a matrix at the lock: −1, 0 or 1 times 1, cos φ or sin φ, φ the combination that is left. */
export interface LockEntry {
  readonly coefficient: -1 | 0 | 1;
  readonly term: 'one' | 'cos' | 'sin';
}

/**
 * The product at a lock in closed form. With the middle angle at its lock value, its rotation M is a
 * signed permutation that carries the inner axis onto ± the outer one, so the inner rotation slides
 * through it: `R_o(outer) M R_i(inner) = R_o(outer ± inner) M`. The entries of `R_o(φ) M` are those
 * of R_o(φ), moved and signed by M.
 */
export function lockClosedForm(
  convention: EulerConvention,
  middleDeg: number,
): { readonly sign: 1 | -1; readonly entries: readonly (readonly LockEntry[])[] } {
  const info = euler.conventionInfo(convention);
  const outerAxis = info.axes[info.intrinsic ? 0 : 2]!,
    innerAxis = info.axes[info.intrinsic ? 2 : 0]!;
  const M = mat3.toRows(mat3.fromEuler([0, middleDeg * DEG, 0], convention)).map((row) => row.map(Math.round));
  const sign = M[outerAxis]![innerAxis]! > 0 ? 1 : -1; // e_o · (M e_i)
  // R_o(φ): 1 on its own axis, cos on the other two diagonal entries, and with p, q the axes after o
  // (cyclically), −sin at (p, q) and sin at (q, p)
  const q = (outerAxis + 2) % 3;
  const rotation = (r: number, k: number): LockEntry => {
    if (r === outerAxis || k === outerAxis) return { coefficient: r === k ? 1 : 0, term: 'one' };
    if (r === k) return { coefficient: 1, term: 'cos' };
    return { coefficient: r === q ? 1 : -1, term: 'sin' };
  };
  const entries = [0, 1, 2].map((r) =>
    [0, 1, 2].map((col): LockEntry => {
      const k = [0, 1, 2].find((row) => M[row]![col] !== 0)!;
      const e = rotation(r, k);
      return { coefficient: (e.coefficient * M[k]![col]!) as -1 | 0 | 1, term: e.term };
    }),
  );
  return { sign, entries };
}

/** The closed form's numbers for the combination φ (radians). */
export function evaluateLockForm(entries: readonly (readonly LockEntry[])[], combinationRad: number): number[][] {
  const value = { one: 1, cos: Math.cos(combinationRad), sin: Math.sin(combinationRad) };
  return entries.map((row) => row.map((e) => (e.coefficient === 0 ? 0 : e.coefficient * value[e.term])));
}

/** The exact angles of the orientation turned TRY_DEG about n (world frame), nearest to the current ones. */
function turnedAbout(state: Orientation, axis: Vec3): { anglesDeg: Vec3; jumpDeg: number } {
  const q = quat.fromEuler(rad(state.anglesDeg), state.convention);
  const turned = nearestAnglesDeg(
    quat.multiply(quat.fromAxisAngle(axis, TRY_DEG * DEG), q),
    state.convention,
    state.anglesDeg,
  );
  // computed: shown and linked without noise
  return { ...turned, anglesDeg: turned.anglesDeg.map(snapNoise) as unknown as Vec3 };
}

/** The weakest direction n of the Jacobian J (angles → turn), and its singular values and vectors. */
function analyse(state: Orientation) {
  const angles = rad(state.anglesDeg);
  const info = euler.conventionInfo(state.convention);
  const J = euler.jacobian(angles, state.convention);
  const { U, sigma, V } = mat3.svd(J);
  const sortedIdx = [0, 1, 2].sort((i, j) => sigma[j]! - sigma[i]!);
  const sorted = sortedIdx.map((i) => sigma[i]!) as unknown as [number, number, number];
  const k = sortedIdx[2]!;
  // J v = σ n; n's sign is SVD's whim: orient it along (outer pivot) × (middle pivot), the normal of
  // the outer ring's plane, so that it does not flip as the angles move.
  const column = (i: number): Vec3 => [J[i]!, J[3 + i]!, J[6 + i]!];
  const outer = column(info.intrinsic ? 0 : 2);
  const n0: Vec3 = [U[k]!, U[3 + k]!, U[6 + k]!];
  const s = vec3.dot(n0, vec3.cross(outer, column(1))) < 0 ? -1 : 1;
  const axis = vec3.scale(n0, s);
  const v = vec3.scale([V[k]!, V[3 + k]!, V[6 + k]!], s);
  const rank = sorted.filter((x) => x > RANK_TOLERANCE * sorted[0]).length;
  return { sigma: sorted, rank, axis, v };
}

/** "Apply this turn": the angles of the orientation turned TRY_DEG about the lost axis n. */
export function withLostAxisTurn(state: State): State {
  return { ...state, anglesDeg: turnedAbout(state, analyse(state).axis).anglesDeg };
}

/**
 * A set-state message naming `conv` but not the angles keeps both orientations, as the select does;
 * angles it names are read in the new convention.
 */
export function applyNamed(current: State, next: State, named: ReadonlySet<string>): State {
  if (!named.has('conv')) return next;
  const kept = withConvention(current, next.convention);
  return {
    ...next,
    anglesDeg: named.has('euler') ? next.anglesDeg : kept.anglesDeg,
    toDeg: named.has('to') ? next.toDeg : kept.toDeg,
  };
}

export interface Derived {
  readonly q: Quat;
  readonly R: Mat3;
  /** The angles in the order of the written product (outer ring first). */
  readonly ringAnglesRad: readonly number[];
  readonly ringFactors: readonly { axis: number; index: 0 | 1 | 2 }[];
  /** Each factor of the written product as a matrix at its angle (ringFactors' order); their product's error. */
  readonly factorMatrices: readonly Mat3[];
  readonly factorsError: number;
  readonly intrinsic: boolean;
  readonly properEuler: boolean;
  readonly distanceToLockDeg: number;
  /**
   * The distance the page prints: 0 at the lock to the rounding of the conversion (LOCK_ROUNDING_RAD), else
   * distanceToLockDeg.
   */
  readonly distanceShownDeg: number;
  readonly locked: 1 | -1 | null;
  /**
   * Singular values of the Jacobian (angles → rotation), largest first, and its numerical rank (2 exactly when locked).
   */
  readonly sigma: readonly [number, number, number];
  readonly rank: number;
  /** Turning TRY_DEG about the direction n the angles control least (the lost one at the lock). */
  readonly lostAxis: {
    /** n, unit, along (outer pivot) × (middle pivot): at the lock, perpendicular to every pivot. */
    readonly axis: Vec3;
    /**
     * First order: dα/dθ, dβ/dθ, dγ/dθ for a turn θ about n (no unit: ° per ° or rad per rad), of size 1/σ_min; null at
     * the lock, where none exist.
     */
    readonly rates: Vec3 | null;
    /** The exact angles (degrees) of the turned orientation, the triple nearest to the current angles. */
    readonly turnedDeg: Vec3;
    /** The largest change among the three angles, in degrees. */
    readonly jumpDeg: number;
    /** What the turn asks of the angles: locked (a flip), near the lock (a jump), or free (the rates hold). */
    readonly verdict: 'locked' | 'near' | 'free';
  };
  /** The product at the lock nearest to the current middle angle, with the current α and γ. */
  readonly lock: {
    readonly middleDeg: number;
    /** What is left at the lock: outer + sign · inner (α ± γ intrinsic, γ ± α extrinsic), as in `locked`. */
    readonly sign: 1 | -1;
    readonly combinationDeg: number;
    readonly entries: readonly (readonly LockEntry[])[];
    /** The three matrices multiplied out, and how far the closed form is from them. */
    readonly rows: number[][];
    readonly closedFormError: number;
    /** The lecture's own slide: XYZ at β = 90°. */
    readonly isSlide: boolean;
  };
  readonly paths: {
    readonly euler: Vec3[];
    readonly slerp: Vec3[];
    readonly eulerTurnDeg: number;
    readonly slerpTurnDeg: number;
    readonly eulerTipLength: number;
    readonly slerpTipLength: number;
    /** Both paths at the state's t: the orientation, the tip's position and how far the body has turned so far. */
    readonly at: {
      readonly eulerQ: Quat;
      readonly slerpQ: Quat;
      readonly euler: Vec3;
      readonly slerp: Vec3;
      readonly eulerTurnDeg: number;
      readonly slerpTurnDeg: number;
      /** The angle between the two orientations at t: how far apart the two ways are. */
      readonly apartDeg: number;
    };
  };
}

const maxAbsDifference = (a: number[][], b: number[][]) =>
  Math.max(...a.flatMap((row, i) => row.map((x, j) => Math.abs(x - b[i]![j]!))));

function polylineLength(points: readonly Vec3[]): number {
  let sum = 0;
  for (let i = 1; i < points.length; i++) sum += vec3.length(vec3.sub(points[i]!, points[i - 1]!));
  return sum;
}

/** The rotation about the x, y or z axis by an angle (radians), active, as the site writes them. */
const AXIS_ROTATIONS = [mat3.rotationX, mat3.rotationY, mat3.rotationZ];

/** What depends on the orientation alone (not on `to` or `t`). */
const orientationOf = memoLast((anglesDeg: Vec3, convention: EulerConvention) => {
  const state = { anglesDeg, convention };
  const angles = rad(anglesDeg);
  const info = euler.conventionInfo(convention);
  const q = quat.fromEuler(angles, convention);
  const order = (info.intrinsic ? [0, 1, 2] : [2, 1, 0]) as (0 | 1 | 2)[];
  const { sigma, rank, axis, v } = analyse(state);
  const turned = turnedAbout(state, axis);
  const factorMatrices = order.map((i) => AXIS_ROTATIONS[info.axes[i]!]!(angles[i]));
  const R = mat3.fromQuat(q);

  const middleDeg = lockMiddleDeg(convention, anglesDeg[1]);
  const { sign, entries } = lockClosedForm(convention, middleDeg);
  const [outer, inner] = info.intrinsic ? [anglesDeg[0], anglesDeg[2]] : [anglesDeg[2], anglesDeg[0]];
  const combinationDeg = outer + sign * inner;
  const lockRows = mat3.toRows(mat3.fromEuler([angles[0], middleDeg * DEG, angles[2]], convention));
  const locked = euler.lockedCombination(angles, convention, LOCK_TOLERANCE_RAD);
  const distanceToLockDeg = euler.distanceToGimbalLock(angles, convention) / DEG;
  return {
    q,
    R,
    ringAnglesRad: order.map((i) => angles[i]),
    ringFactors: order.map((i) => ({ axis: info.axes[i]!, index: i })),
    factorMatrices,
    factorsError: maxAbsDifference(mat3.toRows(factorMatrices.reduce(mat3.multiply)), mat3.toRows(R)),
    intrinsic: info.intrinsic,
    properEuler: info.properEuler,
    distanceToLockDeg,
    distanceShownDeg: distanceToLockDeg * DEG <= LOCK_ROUNDING_RAD ? 0 : distanceToLockDeg,
    locked,
    sigma,
    rank,
    lostAxis: {
      axis,
      rates: rank < 3 ? null : vec3.scale(v, 1 / sigma[2]),
      turnedDeg: turned.anglesDeg,
      jumpDeg: turned.jumpDeg,
      verdict:
        locked !== null
          ? ('locked' as const)
          : distanceToLockDeg < NEAR_LOCK_DEG
            ? ('near' as const)
            : ('free' as const),
    },
    lock: {
      middleDeg,
      sign,
      combinationDeg,
      entries,
      rows: lockRows,
      closedFormError: maxAbsDifference(evaluateLockForm(entries, combinationDeg * DEG), lockRows),
      isSlide: convention === 'XYZ' && ((middleDeg % 360) + 360) % 360 === 90, // a typed β = 450° is the slide's lock too
    },
  };
});

const turnDeg = (qs: readonly Quat[]) => qs.slice(1).reduce((sum, x, i) => sum + quat.angleBetween(qs[i]!, x), 0) / DEG;

/** The two whole paths from the orientation to `to` (not on `t`: scrubbing t reuses them). */
const pathsOf = memoLast((anglesDeg: Vec3, toDeg: Vec3, convention: EulerConvention) => {
  const angles = rad(anglesDeg);
  const q = quat.fromEuler(angles, convention);
  const qTo = quat.fromEuler(rad(toDeg), convention);
  const eulerQs: Quat[] = [],
    slerpQs: Quat[] = [];
  for (let i = 0; i <= SAMPLES; i++) {
    const t = i / SAMPLES;
    eulerQs.push(quat.fromEuler(euler.lerp(angles, rad(toDeg), t), convention));
    slerpQs.push(quat.slerp(q, qTo, t));
  }
  const eulerPath = eulerQs.map((x) => quat.rotate(x, TIP));
  const slerpPath = slerpQs.map((x) => quat.rotate(x, TIP));
  return {
    q,
    qTo,
    eulerQs,
    euler: eulerPath,
    slerp: slerpPath,
    eulerTurnDeg: turnDeg(eulerQs),
    slerpTurnDeg: quat.angleBetween(q, qTo) / DEG,
    eulerTipLength: polylineLength(eulerPath),
    slerpTipLength: polylineLength(slerpPath),
  };
});

export function derive(state: State): Derived {
  const { q, qTo, eulerQs, ...paths } = pathsOf(state.anglesDeg, state.toDeg, state.convention);
  // at t: the Euler path's turn so far is its sampled turn up to t, closed by the exact orientation at t
  const eulerAtT = quat.fromEuler(euler.lerp(rad(state.anglesDeg), rad(state.toDeg), state.t), state.convention);
  const slerpAtT = quat.slerp(q, qTo, state.t);
  const before = eulerQs.slice(0, Math.floor(state.t * SAMPLES) + 1);
  return {
    ...orientationOf(state.anglesDeg, state.convention),
    paths: {
      ...paths,
      at: {
        eulerQ: eulerAtT,
        slerpQ: slerpAtT,
        euler: quat.rotate(eulerAtT, TIP),
        slerp: quat.rotate(slerpAtT, TIP),
        eulerTurnDeg: turnDeg([...before, eulerAtT]),
        slerpTurnDeg: quat.angleBetween(q, slerpAtT) / DEG,
        apartDeg: quat.angleBetween(eulerAtT, slerpAtT) / DEG,
      },
    },
  };
}

/** Every conditional sentence of the page, the derived value that chooses it, and its tolerance. */
export const CLAIMS = claims([
  {
    predicate: 'locked',
    messages: ['euler.lockNow', 'euler.tryIntroLocked', 'euler.tryIntro', 'euler.lockedShort'],
    tolerance:
      'the middle angle within LOCK_TOLERANCE_RAD = 10⁻⁹ rad of its lock (±90° Tait-Bryan, 0° or 180° proper Euler); the rings are highlighted then too',
  },
  {
    predicate: 'rank',
    messages: ['euler.rank', 'euler.rankSingular', 'euler.tryRates', 'euler.tryRatesNone'],
    tolerance:
      'singular values of the Jacobian above RANK_TOLERANCE · σ_max = tan(10⁻⁹/2) σ_max: σ_min/σ_max = tan(d/2), so rank 2 exactly when locked',
  },
  {
    predicate: 'distanceShownDeg',
    messages: ['euler.lockDistance'],
    tolerance:
      'printed as 0 only within LOCK_ROUNDING_RAD = 10⁻¹⁵ rad (the rounding of 90° to π/2), else the distance itself',
  },
  {
    predicate: 'lock.sign',
    messages: ['euler.lectureSum', 'euler.lectureDifference'],
    tolerance:
      'none: the sign of e_outer · M e_inner, M the middle rotation at its lock (a signed permutation, entries rounded to −1, 0, 1)',
  },
  {
    predicate: 'lock.isSlide',
    messages: ['euler.lectureIsSlide', 'euler.lectureSlide'],
    tolerance: 'none: the convention is XYZ and the nearest lock is β = 90°',
  },
  {
    predicate: 'lostAxis.verdict',
    messages: ['euler.tryLocked', 'euler.tryNear', 'euler.tryFree'],
    tolerance:
      'locked, else near when the distance to the lock is below NEAR_LOCK_DEG = 10° (from 10° on, TRY_DEG × the rates is within 7 % of the exact change)',
  },
  {
    predicate: 'intrinsic',
    messages: ['euler.ringsIntrinsic', 'euler.ringsExtrinsic'],
    tolerance: 'none: the convention’s case',
  },
]);
