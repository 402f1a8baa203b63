/**
 * Affine interpolation: two key frames M1, M2 (4×4, row by row as the lecture writes them), t, and
 * which key's polar decomposition is shown. Four ways from M1 to M2: the naive component-wise lerp
 * of the 4×4, the lecture's seven steps, a rigid motion (translation lerp + SLERP, the rest
 * dropped) and the screw of the same rigid parts (mat4.screwOf). Everything shown is derived here, purely.
 */
import { DEG, euler, mat3, mat4, quat, vec3, type Mat3, type Mat4, type Quat, type Vec3 } from '../../math';
import { ParamReader, urlNumbers } from '../../ui/url';
import type { Parsed } from '../../ui/page';
import { memoLast } from '../../ui/memo';
import { canonicalAnglesDeg, toDeg, toRad } from '../../ui/euler-params';
import { maxAbsDiff } from '../../ui/numeric';
import { claims } from '../../ui/claims';

export type Key = 'm1' | 'm2';
export const METHODS = ['naive', 'steps', 'rigid', 'screw'] as const;
export type Method = (typeof METHODS)[number];

export interface State {
  /** Row-major, 16 numbers, last row (0, 0, 0, 1). */
  readonly m1: Mat4;
  readonly m2: Mat4;
  readonly t: number;
  /** The key whose polar decomposition (SVD and iteration) is shown. */
  readonly polar: Key;
}

/**
 * A key frame as the builder makes it: `M = T(p) · R(α, β, γ) · K`, R of the intrinsic XYZ
 * convention, K upper triangular (scales on its diagonal, shears above): every matrix is one (QR).
 */
export interface Build {
  readonly translation: Vec3;
  readonly eulerDeg: Vec3;
  /** K's diagonal: kxx, kyy, kzz. */
  readonly scale: Vec3;
  /** K's upper entries: kxy, kxz, kyz. */
  readonly shear: Vec3;
}

/** The 16 numbers as their URL gives them back (−0 is 0), so that a reload gives back the very same state. */
const asInUrl = (values: readonly number[]): Mat4 =>
  mat4.fromRows([0, 1, 2, 3].map((r) => values.slice(4 * r, 4 * r + 4).map((x) => x + 0)));

export function fromBuild(b: Build): Mat4 {
  const [kxx, kyy, kzz] = b.scale,
    [kxy, kxz, kyz] = b.shear;
  const K = mat3.fromRows([
    [kxx, kxy, kxz],
    [0, kyy, kyz],
    [0, 0, kzz],
  ]);
  return asInUrl(mat4.compose(b.translation, mat3.multiply(mat3.fromEuler(toRad(b.eulerDeg), 'XYZ'), K)));
}

/**
 * The builder's values of any affine matrix: Gram–Schmidt on the columns of its linear part L gives
 * L = Q K with Q a rotation (its third column e0 × e1, so kzz takes the sign of det L) and K upper
 * triangular; a column that depends on the ones before (what is left of it off them is below 1e-14
 * of its own length, whatever the other columns' scale) is completed by a perpendicular.
 */
export function toBuild(m: Mat4): Build {
  const L = mat4.linearPart(m);
  const col = (k: number): Vec3 => [L[k]!, L[3 + k]!, L[6 + k]!];
  const c0 = col(0),
    c1 = col(1),
    c2 = col(2);
  const kxx = vec3.length(c0);
  const e0 = kxx > 0 ? vec3.scale(c0, 1 / kxx) : ([1, 0, 0] as Vec3);
  const kxy = vec3.dot(e0, c1);
  const w1 = vec3.sub(c1, vec3.scale(e0, kxy));
  const kyy = vec3.length(w1);
  const e1 =
    kyy > 1e-14 * vec3.length(c1)
      ? vec3.scale(w1, 1 / kyy)
      : vec3.normalize(vec3.cross(e0, Math.abs(e0[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
  const e2 = vec3.cross(e0, e1);
  const Q = mat3.fromRows([
    [e0[0], e1[0], e2[0]],
    [e0[1], e1[1], e2[1]],
    [e0[2], e1[2], e2[2]],
  ]);
  const eulerDeg = canonicalAnglesDeg(toDeg(euler.fromMat3(Q, 'XYZ')), 'XYZ');
  return {
    translation: mat4.translationPart(m),
    eulerDeg,
    scale: [kxx, vec3.dot(e1, c1), vec3.dot(e2, c2)],
    shear: [kxy, vec3.dot(e0, c2), vec3.dot(e1, c2)],
  };
}

/** One of the builder's angles typed or slid: kept as typed (370° stays 370°; the slider's thumb stops at its end). */
export function withBuildAngle(b: Build, index: 0 | 1 | 2, deg: number): Build {
  const eulerDeg: [number, number, number] = [...b.eulerDeg];
  eulerDeg[index] = deg;
  return { ...b, eulerDeg };
}

/**
 * The default keys: from the identity to a turn of 170° about z with a stretch, a squash and a
 * shear, lifted by 1.2: half-way the naive lerp flattens the body (det ≈ −0.003, just turned inside out).
 */
export const DEFAULT_STATE: State = {
  m1: mat4.identity(),
  m2: fromBuild({ translation: [0, 1.2, 0], eulerDeg: [0, 0, 170], scale: [1.5, 0.8, 0.8], shear: [0.3, 0, 0] }),
  t: 0.5,
  polar: 'm2',
};

/** Why a 4×4 is not an affine key frame: its last row (the one a homogeneous point's w comes from). */
export function isAffine(m: readonly number[]): boolean {
  return m[12] === 0 && m[13] === 0 && m[14] === 0 && m[15] === 1;
}

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const key = (name: Key): Mat4 => {
    const values = read.numbers(name, 16, DEFAULT_STATE[name]);
    if (isAffine(values)) return mat4.fromRows([0, 1, 2, 3].map((r) => values.slice(4 * r, 4 * r + 4)));
    read.ignored.push({
      name,
      reason: { key: 'affine.reasonProjective', vars: { row: urlNumbers(values.slice(12)) } },
    });
    return DEFAULT_STATE[name];
  };
  const m1 = key('m1'),
    m2 = key('m2');
  const [t] = read.numbers('t', 1, [DEFAULT_STATE.t], 0, 1);
  const polar = read.oneOf<Key>('polar', ['m1', 'm2'], DEFAULT_STATE.polar);
  return { state: { m1, m2, t: t!, polar }, ignored: read.ignored };
}

export function serialize(state: State): URLSearchParams {
  const p = new URLSearchParams();
  p.set('m1', urlNumbers(state.m1));
  p.set('m2', urlNumbers(state.m2));
  p.set('t', urlNumbers([state.t]));
  p.set('polar', state.polar);
  return p;
}

/** A key typed or pasted as 4 rows: refused (a message key) when not affine, else the new state. */
export function withKeyRows(
  state: State,
  key: Key,
  rows: readonly (readonly number[])[],
): State | { error: 'projective' } {
  const values = rows.flat();
  if (!isAffine(values)) return { error: 'projective' };
  return { ...state, [key]: asInUrl(values) };
}

// ---------------------------------------------------------------------------------------------
// The lecture's quaternion shortcut and the seven steps

/** The slide's `r = √(1 + trace)` (quat.fromMat3Shortcut), q null where it divides by 0 or r is not real: at 180°. */
export function shortcutQuat(R: Mat3): { r: number; q: Quat | null } {
  const { r, q } = quat.fromMat3Shortcut(R);
  return { r: Number.isNaN(r) ? 0 : r, q: q.every(Number.isFinite) ? q : null };
}

/** How far two quaternions are as rotations: the smaller of ‖a − b‖ and ‖a + b‖. */
export function quatDistance(a: Quat, b: Quat): number {
  const minus = Math.hypot(...a.map((x, i) => x - b[i]!)),
    plus = Math.hypot(...a.map((x, i) => x + b[i]!));
  return Math.min(minus, plus);
}

export interface KeyParts {
  readonly p: Vec3;
  readonly L: Mat3;
  readonly R: Mat3;
  readonly D: Mat3;
  readonly det: number;
  /** Step 4: the robust conversion (quat.fromMat3) and the slide's shortcut. */
  readonly q: Quat;
  readonly trace: number;
  readonly shortcut: { readonly r: number; readonly q: Quat | null; readonly error: number | null };
  /** R's angle, degrees. */
  readonly angleDeg: number;
}

function keyParts(m: Mat4): KeyParts {
  const L = mat4.linearPart(m);
  const { R, D } = mat3.polar(L);
  const q = quat.fromMat3(R);
  const s = shortcutQuat(R);
  return {
    p: mat4.translationPart(m),
    L,
    R,
    D,
    det: mat3.determinant(L),
    q,
    trace: R[0]! + R[4]! + R[8]!,
    shortcut: { ...s, error: s.q ? quatDistance(s.q, q) : null },
    angleDeg: (2 * Math.atan2(Math.hypot(q[0], q[1], q[2]), Math.abs(q[3]))) / DEG,
  };
}

/** The seven steps at t, every intermediate value (steps 1, 2 and 4 are the keys'). */
export interface StepsAt {
  readonly p: Vec3;
  readonly D: Mat3;
  readonly q: Quat;
  readonly R: Mat3;
  readonly M: Mat4;
}

function stepsAt(k1: KeyParts, k2: KeyParts, t: number): StepsAt {
  const p = vec3.lerp(k1.p, k2.p, t);
  const D = mat3.lerp(k1.D, k2.D, t);
  const q = quat.slerp(k1.q, k2.q, t); // shortest path: q2 → −q2 when q1·q2 < 0
  const R = mat3.fromQuat(q);
  return { p, D, q, R, M: mat4.compose(p, mat3.multiply(R, D)) };
}

/**
 * The naive lerp (1 − t) m1 + t m2, entry by entry: written column by column for mat4.fromColumnMajor, which makes no
 * rows to flatten (fromRows' `flat()` was most of the 101 samples' cost on every input of a key).
 */
function naiveLerp(m1: Mat4, m2: Mat4, t: number): Mat4 {
  const columnMajor = new Array<number>(16);
  for (let r = 0; r < 4; r++)
    for (let c = 0; c < 4; c++) columnMajor[4 * c + r] = (1 - t) * m1[4 * r + c]! + t * m2[4 * r + c]!;
  return mat4.fromColumnMajor(columnMajor);
}

/** Each method's M(t). */
function methodsAt(
  m1: Mat4,
  m2: Mat4,
  k1: KeyParts,
  k2: KeyParts,
  screw: mat4.Screw,
  t: number,
): { steps: StepsAt; M: Record<Method, Mat4> } {
  const steps = stepsAt(k1, k2, t);
  const naive = naiveLerp(m1, m2, t);
  const rigid = mat4.compose(steps.p, steps.R);
  return { steps, M: { naive, steps: steps.M, rigid, screw: mat4.screwAt(screw, t) } };
}

/** The t of the onion skin: faint copies of each method's body along the way. */
export const ONION_T = [0.25, 0.5, 0.75] as const;
/** Samples of t for the curves (det over t). */
const CURVE_SAMPLES = 100;
/** The point of the body whose path each method traces: the middle of its nose (the body is 1.5 long). */
export const NOSE: Vec3 = [0.81, 0, 0];

const det4 = (m: Mat4) => mat3.determinant(mat4.linearPart(m));

/** Below this fraction of the largest |det| on the way, a det is 0 to the rounding. */
export const DET_ZERO = 1e-12;
/**
 * A det curve whose values differ by at most this fraction of its largest |det| is constant (identical keys, pure
 * turns).
 */
export const DET_CONSTANT = 1e-9;

/**
 * What a method's det does on the way from t = 0 to t = 1: 'constant', 'crosses' 0 (values of both
 * signs: the body goes through flat and turns over), 'touches' 0 without changing sign (flat for an
 * instant, or a flat key), else stays 'positive' or 'negative'. Zero is relative to the largest |det|.
 */
export type DetShape = 'constant' | 'crosses' | 'touches' | 'positive' | 'negative';

export interface DetPath {
  readonly shape: DetShape;
  /** det at t = 0 and at t = 1: the order of the sentence's "from … to …". */
  readonly start: number;
  readonly end: number;
  readonly min: number;
  readonly max: number;
  readonly tAtMin: number;
  /** Where |det| is least: the t a 'touches' names. */
  readonly tAtZero: number;
}

export function detPath(ts: readonly number[], dets: readonly number[]): DetPath {
  const largest = Math.max(...dets.map(Math.abs));
  const zero = DET_ZERO * largest;
  let atMin = 0,
    atMax = 0,
    atZero = 0;
  dets.forEach((d, i) => {
    if (d < dets[atMin]!) atMin = i;
    if (d > dets[atMax]!) atMax = i;
    if (Math.abs(d) < Math.abs(dets[atZero]!)) atZero = i;
  });
  const min = dets[atMin]!,
    max = dets[atMax]!;
  const shape: DetShape =
    max - min <= DET_CONSTANT * largest
      ? 'constant'
      : min < -zero && max > zero
        ? 'crosses'
        : Math.abs(dets[atZero]!) <= zero
          ? 'touches'
          : min > 0
            ? 'positive'
            : 'negative';
  return { shape, start: dets[0]!, end: dets.at(-1)!, min, max, tAtMin: ts[atMin]!, tAtZero: ts[atZero]! };
}

/**
 * A key's det is positive when it is above DET_ZERO times the larger of the two keys' |det| (else 0 or below, to the
 * rounding).
 */
export const keysPositive = (det1: number, det2: number): boolean => {
  const zero = DET_ZERO * Math.max(Math.abs(det1), Math.abs(det2));
  return det1 > zero && det2 > zero;
};

/**
 * The seven steps' det rises above both keys' when its largest is above the larger key's by more than DET_CONSTANT of
 * it.
 */
export const stepsRiseAbove = (stepsMax: number, det1: number, det2: number): boolean =>
  stepsMax > Math.max(det1, det2) * (1 + DET_CONSTANT);

/**
 * The naive lerp at t: 'inside' out or flat when det ≤ DET_ZERO × the keys' larger |det|, 'flat' below FLAT_FRACTION of
 * the smaller key's |det|.
 */
export const FLAT_FRACTION = 0.25;
export type Verdict = 'inside' | 'flat' | 'none';
export function naiveVerdict(det: number, det1: number, det2: number): Verdict {
  if (det <= DET_ZERO * Math.max(Math.abs(det1), Math.abs(det2))) return 'inside';
  return det < FLAT_FRACTION * Math.min(Math.abs(det1), Math.abs(det2)) ? 'flat' : 'none';
}

/** Below this r = √(1 + trace) the slide's shortcut is said to lose digits (the angle is within about 23° of 180°). */
export const SHORTCUT_NEAR_180 = 0.2;

// ---------------------------------------------------------------------------------------------
// The screw (mat4.screwOf): what its card says

/** Below this (relative to 1 + the keys' |p|) a slide along the axis, a distance to it, is 0. */
export const SCREW_TOLERANCE = 1e-9;
/** A key's D is the identity when no entry of D − I exceeds this: else the screw (as rigid only) drops it. */
export const D_IDENTITY = 1e-9;

/**
 * Which sentence tells the screw: no motion, a pure translation (no axis), a pure turn (|d| ≤ tolerance: pitch 0),
 * or a screw (turn and slide).
 */
export type ScrewReading = 'identity' | 'translation' | 'turn' | 'screw';

export interface ScrewParts extends mat4.Screw {
  readonly reading: ScrewReading;
  /** The helix's radius: M₁'s origin p₁ from the axis (0 without an axis). */
  readonly radius: number;
  /**
   * The origin's screw path is rigid only's straight one: no axis (identity, translation), or p₁ on the axis (its
   * distance ≤ SCREW_TOLERANCE × (1 + |p₁| + |p₂|)): the helix through an axis point is a segment along it.
   */
  readonly pathsCoincide: boolean;
  /** A key has scale or shear (its D is not I to D_IDENTITY): the screw moves the rigid part only. */
  readonly scaled: boolean;
  /** The keys with a mirror (det < 0) and the flat ones (det = 0), as polarOf decides them (its kind). */
  readonly mirrored: readonly KeyName[];
  readonly flat: readonly KeyName[];
  /** Every mirrored or flat key's polar R is the only one (polarOf's `unique`); true when there is none. */
  readonly polarUnique: boolean;
}

export type KeyName = 'm1' | 'm2';

export function screwReadingOf(screw: mat4.Screw, k1: KeyParts, k2: KeyParts): ScrewParts {
  const tolerance = SCREW_TOLERANCE * (1 + vec3.length(k1.p) + vec3.length(k2.p));
  const radius =
    screw.point && screw.direction ? vec3.length(vec3.cross(vec3.sub(k1.p, screw.point), screw.direction)) : 0;
  const reading: ScrewReading = screw.kind !== 'screw' ? screw.kind : Math.abs(screw.d) <= tolerance ? 'turn' : 'screw';
  const identityD = mat3.identity();
  return {
    ...screw,
    reading,
    radius,
    pathsCoincide: screw.kind !== 'screw' || radius <= tolerance,
    scaled: [k1.D, k2.D].some((D) => maxAbsDiff(D, identityD) > D_IDENTITY),
    ...handsOf(k1.L, k2.L),
  };
}

/**
 * Which keys no rigid motion follows, by the polar card's own predicate (polarOf's kind): mirrored when of rank 3
 * (σ₃ > SIGMA_ROUNDING σ₁) with det < 0, flat when of rank < 3 (det = 0 to that tolerance); and whether their polar
 * R is unique (else the screw is of one R among others).
 */
function handsOf(L1: Mat3, L2: Mat3): Pick<ScrewParts, 'mirrored' | 'flat' | 'polarUnique'> {
  const polars = [polarOf(L1), polarOf(L2)].map(({ kind, unique }) => ({ kind, unique }));
  const which = (kind: Polar['kind']) => KEY_NAMES.filter((_, i) => polars[i]!.kind === kind);
  return {
    mirrored: which('negative'),
    flat: which('singular'),
    polarUnique: polars.every((p) => p.kind === 'positive' || p.unique),
  };
}
const KEY_NAMES: readonly KeyName[] = ['m1', 'm2'];

/** What depends on the keys only (not on t): scrubbing t reuses all of it. */
const keysOf = memoLast((m1: Mat4, m2: Mat4) => {
  const k1 = keyParts(m1),
    k2 = keyParts(m2);
  const dot = quat.dot(k1.q, k2.q);
  const screw = mat4.screwOf(m1, m2);
  const ts = Array.from({ length: CURVE_SAMPLES + 1 }, (_, i) => i / CURVE_SAMPLES);
  const samples = ts.map((t) => methodsAt(m1, m2, k1, k2, screw, t).M);
  const det = Object.fromEntries(METHODS.map((m) => [m, samples.map((s) => det4(s[m]))])) as Record<Method, number[]>;
  const nosePaths = Object.fromEntries(
    METHODS.map((m) => [m, samples.map((s) => mat4.transformPoint(s[m], NOSE))]),
  ) as Record<Method, Vec3[]>;
  // the origin's paths by the screw and by rigid only: the translation column of each M(t)
  const originPaths = {
    screw: samples.map((s) => mat4.translationPart(s.screw)),
    rigid: samples.map((s) => mat4.translationPart(s.rigid)),
  };
  const onion = ONION_T.map((t) => methodsAt(m1, m2, k1, k2, screw, t).M);
  const positive = keysPositive(k1.det, k2.det);
  const steps = detPath(ts, det.steps);
  // the key whose shortcut is the worse (the smaller r): the one the warning names
  const worst = k1.shortcut.r <= k2.shortcut.r ? k1 : k2;
  return {
    k1,
    k2,
    dot,
    flipped: dot < 0,
    curves: { ts, det },
    nosePaths,
    originPaths,
    screw: screwReadingOf(screw, k1, k2),
    onion,
    keysPositive: positive,
    naive: detPath(ts, det.naive),
    steps,
    stepsRise: positive && stepsRiseAbove(steps.max, k1.det, k2.det),
    shortcutNear180: worst.shortcut.r < SHORTCUT_NEAR_180 ? worst : null,
  };
});

// ---------------------------------------------------------------------------------------------
// Polar decomposition, two ways

export interface IterationRow {
  readonly i: number;
  readonly Ri: Mat3;
  /** Largest entry of |Rᵢ − O|, O the orthogonal factor W Vᵀ the iteration converges to. */
  readonly toLimit: number;
  /** Largest entry of |Rᵢᵀ Rᵢ − I|. */
  readonly orthogonality: number;
}

/**
 * A σ at most this fraction of σ₁ is 0 to the rounding (the rank counts the others); two σ closer than it are equal.
 */
export const SIGMA_ROUNDING = 1e-14;
/** Two rotations agree when no entry of their difference exceeds this. */
export const AGREE_TOLERANCE = 1e-9;
/**
 * An error ‖Rᵢ − W Vᵀ‖ at most `roundingLevel` is at the rounding level: 10⁻¹³ (the limit's entries are
 * at most 1), or 10⁻¹⁵ κ for M of condition κ = σ₁/σ₃ (W Vᵀ and the iterates then agree only to about ε κ).
 */
export const ITERATION_ROUNDING = 1e-13;
export const ROUNDING_PER_CONDITION = 1e-15;
export const roundingLevel = (sigma: Vec3): number =>
  Math.max(ITERATION_ROUNDING, (ROUNDING_PER_CONDITION * sigma[0]) / sigma[2]);
/** The iteration has converged when its last error is at most the rounding level. */
/** A step "roughly halves" the error when it multiplies it by a factor in this band. */
export const HALVING_BAND = [0.4, 0.6] as const;
/**
 * A step "about squares" the error when the error before it is at most this and the one after at most twice its square
 * (or at the rounding level).
 */
export const SQUARING_BELOW = 0.25;

/** What one step of the iteration does to its error, from row i − 1 to row i of the table. */
export type StepKind = 'grows' | 'slower' | 'halves' | 'faster' | 'squares' | 'rounding';

export function stepKind(before: number, after: number, rounding: number): StepKind {
  if (before <= rounding && after <= rounding) return 'rounding';
  if (after > before) return 'grows';
  if (before <= SQUARING_BELOW && after <= Math.max(2 * before * before, rounding)) return 'squares';
  const ratio = after / before;
  return ratio < HALVING_BAND[0] ? 'faster' : ratio <= HALVING_BAND[1] ? 'halves' : 'slower';
}

/**
 * Consecutive steps of one kind: steps `from`..`to` (rows of the table), the error multiplied by `factor` over them.
 */
export interface IterationPhase {
  readonly kind: StepKind;
  readonly from: number;
  readonly to: number;
  readonly factor: number;
}

/** The table's rows read as phases: what the sentence under it says, decided from the errors it shows. */
export function iterationPhases(errors: readonly number[], rounding: number): IterationPhase[] {
  const phases: IterationPhase[] = [];
  for (let i = 1; i < errors.length; i++) {
    const kind = stepKind(errors[i - 1]!, errors[i]!, rounding);
    const last = phases.at(-1);
    if (last?.kind === kind)
      phases[phases.length - 1] = { ...last, to: i, factor: errors[i]! / errors[last.from - 1]! };
    else phases.push({ kind, from: i, to: i, factor: errors[i]! / errors[i - 1]! });
  }
  return phases;
}

export type PolarReading = 'positive' | 'negative' | 'negativeTie' | 'rank2' | 'rank1' | 'rank0';

export interface Polar {
  readonly M: Mat3;
  readonly det: number;
  /** How many σ are above SIGMA_ROUNDING σ₁ (0 for M = 0). */
  readonly rank: 0 | 1 | 2 | 3;
  /** 'singular' when rank < 3; else the sign of det M. */
  readonly kind: 'positive' | 'negative' | 'singular';
  /**
   * Whether R (a rotation, with D = √(MᵀM) when det M ≥ 0) is the only one with M = R D. R is fixed on
   * the span of the vᵢ of nonzero σ (R vᵢ = M vᵢ / σᵢ); on the null space of M, of dimension 3 − rank,
   * it is any rotation of det 1 there: one choice for dimension ≤ 1, infinitely many for 2 or 3. So
   * unique for rank 3 and 2, not for rank 1 and 0. With det M < 0 the flipped column is the smallest
   * σ's: unique unless that σ is tied with σ₂.
   */
  readonly unique: boolean;
  /** det M < 0 and σ₂ = σ₃ (to SIGMA_ROUNDING σ₁): the flipped direction can be any in their plane. */
  readonly tie: boolean;
  /** Which sentence tells the decomposition: kind, rank and tie in one. */
  readonly reading: PolarReading;
  /** SVD M = W Σ Vᵀ, σ descending. */
  readonly W: Mat3;
  readonly sigma: Vec3;
  readonly V: Mat3;
  /** W Vᵀ: orthogonal; a rotation when det M > 0, a reflection (det −1) when det M < 0. */
  readonly O: Mat3;
  readonly detO: number;
  /** The app's convention (mat3.polar): R a rotation, D symmetric; D takes the reflection when det M < 0. */
  readonly R: Mat3;
  readonly D: Mat3;
  /** Eigenvalues of D: σ, with −σ_min when det M < 0. */
  readonly dEigen: Vec3;
  /** How far the SVD's R = W Vᵀ (or its flipped twin) is from mat3.polar's R. */
  readonly svdAgrees: number;
  /** svdAgrees ≤ AGREE_TOLERANCE: the two computations gave the same R. */
  readonly agrees: boolean;
  /** The iteration R₀ = M, Rᵢ₊₁ = ½(Rᵢ + Rᵢ⁻ᵀ); null when M is singular (R₀⁻¹ does not exist). */
  readonly iteration: readonly IterationRow[] | null;
  /**
   * Why there is no iteration: M singular (rank < 3), or of rank 3 but refused by the inverse (|det| ≤ 10⁻¹⁴ × its
   * rows' lengths' product, mat3.SINGULAR).
   */
  readonly iterationStart: 'runs' | 'singular' | 'refused';
  /** What its table shows, step by step (empty without an iteration). */
  readonly phases: readonly IterationPhase[];
  /** The errors at most this are at the rounding level (roundingLevel). */
  readonly rounding: number;
  /** Its last error is at the rounding level. */
  readonly converged: boolean;
}

/** The columns of m in the order `order`, each times `signs`. */
function columns(m: Mat3, order: readonly number[], signs: readonly number[] = [1, 1, 1]): Mat3 {
  return mat3.fromRows([0, 1, 2].map((r) => order.map((c, k) => m[3 * r + c]! * signs[k]!)));
}

export const polarOf = memoLast((M: Mat3): Polar => {
  const det = mat3.determinant(M);
  const svd = mat3.svd(M);
  const order = [0, 1, 2].sort((i, j) => svd.sigma[j]! - svd.sigma[i]!);
  const sigma = order.map((i) => svd.sigma[i]!) as unknown as Vec3;
  const V = columns(svd.V, order);
  const rank = sigma.filter((x) => x > SIGMA_ROUNDING * sigma[0]).length as 0 | 1 | 2 | 3;
  // W's column of a zero σ is a completion: its sign is free, so O is made a rotation there
  const singular = rank < 3;
  const W0 = columns(svd.U, order);
  const W = singular && mat3.determinant(W0) * mat3.determinant(V) < 0 ? columns(W0, [0, 1, 2], [1, 1, -1]) : W0;
  const O = mat3.multiply(W, mat3.transpose(V));
  const { R, D } = mat3.polar(M);
  // the sign mat3.polar itself decides by (det W · det V), not a det at the rounding level
  const kind: Polar['kind'] = singular
    ? 'singular'
    : mat3.determinant(W0) * mat3.determinant(V) > 0
      ? 'positive'
      : 'negative';
  const tie = kind === 'negative' && sigma[1] - sigma[2] <= SIGMA_ROUNDING * sigma[0];
  const flipped = kind === 'negative' ? mat3.multiply(columns(W, [0, 1, 2], [1, 1, -1]), mat3.transpose(V)) : O;
  let iteration: IterationRow[] | null = null;
  if (!singular) {
    try {
      iteration = mat3
        .polarIteration(M)
        .map((Ri, i) => ({ i, Ri, toLimit: maxAbsDiff(Ri, O), orthogonality: mat3.orthogonalityError(Ri) }));
    } catch {
      iteration = null; // nearly singular for the inverse's own test: the iteration cannot start
    }
  }
  const svdAgrees = maxAbsDiff(flipped, R);
  const rounding = roundingLevel(sigma);
  return {
    M,
    det,
    rank,
    kind,
    reading: kind !== 'singular' ? (tie ? 'negativeTie' : kind) : rank === 2 ? 'rank2' : rank === 1 ? 'rank1' : 'rank0',
    unique: rank >= 2 && !tie,
    tie,
    W,
    sigma,
    V,
    O,
    detO: mat3.determinant(O),
    R,
    D,
    dEigen: [sigma[0], sigma[1], kind === 'negative' ? -sigma[2] : sigma[2]],
    svdAgrees,
    agrees: svdAgrees <= AGREE_TOLERANCE,
    iteration,
    iterationStart: iteration ? 'runs' : singular ? 'singular' : 'refused',
    phases: iteration
      ? iterationPhases(
          iteration.map((row) => row.toLimit),
          rounding,
        )
      : [],
    rounding,
    converged: iteration !== null && iteration.at(-1)!.toLimit <= rounding,
  };
});

// ---------------------------------------------------------------------------------------------

export interface Derived extends ReturnType<typeof keysOf> {
  readonly at: {
    readonly steps: StepsAt;
    readonly M: Record<Method, Mat4>;
    readonly det: Record<Method, number>;
    /** The seven steps here against mat4.interpolateAffine: the largest entry of their difference. */
    readonly agreement: number;
    /** The origin at t: by the screw and by rigid only. */
    readonly origin: { readonly screw: Vec3; readonly rigid: Vec3 };
  };
  readonly polar: Polar;
  /** The naive lerp at this t: inside out or flat, almost flat, or neither. */
  readonly verdict: Verdict;
}

export function derive(state: State): Derived {
  const keys = keysOf(state.m1, state.m2);
  const { steps, M } = methodsAt(state.m1, state.m2, keys.k1, keys.k2, keys.screw, state.t);
  const det = { naive: det4(M.naive), steps: det4(M.steps), rigid: det4(M.rigid), screw: det4(M.screw) };
  const origin = { screw: mat4.translationPart(M.screw), rigid: mat4.translationPart(M.rigid) };
  const agreement = maxAbsDiff(M.steps, mat4.interpolateAffine(state.m1, state.m2, state.t));
  return {
    ...keys,
    at: { steps, M, det, agreement, origin },
    polar: polarOf(mat4.linearPart(state[state.polar])),
    verdict: naiveVerdict(det.naive, keys.k1.det, keys.k2.det),
  };
}

/** Every predicate behind a conditional sentence of the page, with its tolerance: the table a reviewer audits. */
export const CLAIMS = claims([
  {
    predicate: 'polar.rank',
    messages: [
      'affine.polarRank2',
      'affine.polarRank1',
      'affine.polarRank0',
      'affine.polarRank2Warning',
      'affine.polarRank1Warning',
      'affine.polarRank0Warning',
    ],
    tolerance: 'σᵢ counts as 0 when σᵢ ≤ SIGMA_ROUNDING σ₁ = 10⁻¹⁴ σ₁ (rank 0 when σ₁ = 0)',
  },
  {
    predicate: 'polar.unique',
    messages: [
      'affine.polarRank2Warning',
      'affine.polarRank1Warning',
      'affine.polarRank0Warning',
      'affine.polarNegative',
      'affine.polarNegativeTie',
    ],
    tolerance:
      'R unique ⇔ rank ≥ 2 and no tie: the null space of M (dimension 3 − rank) leaves a rotation free only when its dimension is 2 or 3',
  },
  {
    predicate: 'polar.iterationStart',
    messages: ['affine.iterCannot', 'affine.iterRefused'],
    tolerance:
      'singular: rank < 3 (above); refused: rank 3 but |det M| ≤ 10⁻¹⁴ × the product of its rows’ lengths (mat3.SINGULAR, the inverse’s own test)',
  },
  {
    predicate: 'polar.kind',
    messages: [
      'affine.polarPositive',
      'affine.polarNegative',
      'affine.polarNegativeWarning',
      'affine.iterPositive',
      'affine.iterNegative',
    ],
    tolerance: 'rank 3 (above), then the sign of det W · det V of the SVD (the sign mat3.polar flips by): exact',
  },
  {
    predicate: 'polar.tie',
    messages: ['affine.polarNegativeTie'],
    tolerance: 'det M < 0 and σ₂ − σ₃ ≤ SIGMA_ROUNDING σ₁ = 10⁻¹⁴ σ₁',
  },
  {
    predicate: 'polar.agrees',
    messages: ['affine.polarAgrees', 'affine.polarDiffers'],
    tolerance: 'largest entry of the SVD’s R − mat3.polar’s R ≤ AGREE_TOLERANCE = 10⁻⁹',
  },
  {
    predicate: 'polar.phases (stepKind)',
    messages: [
      'affine.phaseGrows',
      'affine.phaseSlower',
      'affine.phaseHalves',
      'affine.phaseFaster',
      'affine.phaseSquares',
      'affine.phaseRounding',
    ],
    tolerance:
      'from eᵢ₋₁ to eᵢ (the table’s ‖Rᵢ − W Vᵀ‖), ρ = max(10⁻¹³, 10⁻¹⁵ σ₁/σ₃) the rounding level: rounding when both ≤ ρ; grows when eᵢ > eᵢ₋₁; squares when eᵢ₋₁ ≤ 0.25 and eᵢ ≤ max(2 eᵢ₋₁², ρ); else halves for eᵢ/eᵢ₋₁ in [0.4, 0.6], faster below, slower above',
  },
  {
    predicate: 'polar.converged',
    messages: ['affine.iterPositive', 'affine.iterNegative', 'affine.iterNotConverged'],
    tolerance: 'last ‖Rᵢ − W Vᵀ‖ ≤ ρ = max(10⁻¹³, 10⁻¹⁵ σ₁/σ₃), the rounding level',
  },
  {
    predicate: 'keysPositive',
    messages: [
      'affine.detCrosses',
      'affine.detTouches',
      'affine.detPositive',
      'affine.detStepsRises',
      'affine.detStepsBetween',
      'affine.detNaiveSignCrosses',
      'affine.detStepsSignCrosses',
    ],
    tolerance: 'both keys’ det > DET_ZERO = 10⁻¹² times the larger |det|',
  },
  {
    predicate: 'naive.shape, steps.shape (detPath)',
    messages: [
      'affine.detCrosses',
      'affine.detTouches',
      'affine.detPositive',
      'affine.detNaiveConstant',
      'affine.detNaiveSignCrosses',
      'affine.detNaiveSignTouches',
      'affine.detNaiveSignStays',
      'affine.detStepsConstant',
      'affine.detStepsSignCrosses',
      'affine.detStepsSignTouches',
      'affine.detStepsSignStays',
    ],
    tolerance:
      'over 101 samples of t: constant when max − min ≤ DET_CONSTANT = 10⁻⁹ of the largest |det|; 0 when |det| ≤ DET_ZERO = 10⁻¹² of it; crosses when values of both signs; start and end are det at t = 0 and t = 1',
  },
  {
    predicate: 'stepsRise',
    messages: ['affine.detStepsRises', 'affine.detStepsBetween'],
    tolerance: 'the 7 steps’ largest det > (1 + 10⁻⁹) × the larger key’s',
  },
  {
    predicate: 'verdict (naiveVerdict)',
    messages: ['affine.verdictInside', 'affine.verdictFlat'],
    tolerance:
      'inside (or flat) when the naive det ≤ 10⁻¹² × the keys’ larger |det|; flat below FLAT_FRACTION = ¼ of the smaller',
  },
  {
    predicate: 'flipped',
    messages: ['affine.slerpKept', 'affine.slerpFlipped'],
    tolerance: 'q₁ · q₂ < 0, exact: the test quat.slerp itself makes',
  },
  {
    predicate: 'shortcutNear180, k.shortcut.q',
    messages: ['affine.shortcutNear180', 'affine.shortcutKey', 'affine.shortcutFailsKey'],
    tolerance:
      'r = √(1 + trace) < SHORTCUT_NEAR_180 = 0.2 for the warning; the shortcut fails where 1 + trace ≤ 0 or it gives a non-finite q',
  },
  {
    predicate: 'screw.reading (screwReadingOf)',
    messages: ['affine.screwIdentity', 'affine.screwTranslation', 'affine.screwTurn', 'affine.screwScrew'],
    tolerance:
      'identity / translation: the relative turn θ ≤ mat4.SCREW_ANGLE_ZERO = 10⁻¹² rad (identity when the slide ≤ 10⁻¹² × max(1, |p₁|, |p₂|)); turn: |d| ≤ SCREW_TOLERANCE = 10⁻⁹ × (1 + |p₁| + |p₂|)',
  },
  {
    predicate: 'screw.pathsCoincide',
    messages: ['affine.screwPathsCoincide', 'affine.screwPathsDiffer'],
    tolerance: 'no axis, or p₁ within SCREW_TOLERANCE = 10⁻⁹ × (1 + |p₁| + |p₂|) of the axis line',
  },
  {
    predicate: 'screw.halfTurn',
    messages: ['affine.screwHalfTurn'],
    tolerance: '|θ − π| ≤ mat4.SCREW_ANGLE_ZERO = 10⁻¹² rad',
  },
  {
    predicate: 'screw.mirrored, screw.flat, screw.polarUnique (handsOf)',
    messages: [
      'affine.screwMirror',
      'affine.screwFlat',
      'affine.screwPolarUnique',
      'affine.screwPolarNotUnique',
      'affine.screwIdentityPolar',
      'affine.screwTranslationPolar',
      'affine.screwRigidOnlyPolar',
    ],
    tolerance:
      'polarOf’s kind: mirrored when rank 3 (σ₃ > SIGMA_ROUNDING σ₁ = 10⁻¹⁴ σ₁) and det W det V < 0 (det < 0); flat when rank < 3; unique: polarOf’s (rank ≥ 2, no tie σ₂ = σ₃ for a mirror)',
  },
  {
    predicate: 'screw.scaled',
    messages: ['affine.screwRigidOnly'],
    tolerance: 'a key’s polar D differs from I by more than D_IDENTITY = 10⁻⁹ in some entry',
  },
]);
