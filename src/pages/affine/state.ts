/**
 * Affine interpolation: two key frames M1, M2 (4×4, row by row as the lecture writes them), t, and
 * which key's polar decomposition is shown. Three ways from M1 to M2: the naive component-wise lerp
 * of the 4×4, the lecture's seven steps, and a rigid motion (translation lerp + SLERP, the rest
 * dropped). Everything shown is derived here, purely.
 */
import { euler, mat3, mat4, quat, vec3, type Mat3, type Mat4, type Quat, type Vec3 } from '../../math';
import { ParamReader, urlNumbers } from '../../ui/url';
import type { Parsed } from '../../ui/page';
import { memoLast } from '../../ui/memo';
import { canonicalAnglesDeg, toDeg, toRad, wrapDeg } from '../../ui/euler-params';
import { maxAbsDiff } from '../../ui/numeric';

export type Key = 'm1' | 'm2';
export const METHODS = ['naive', 'steps', 'rigid'] as const;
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

const DEG = Math.PI / 180;

/** The 16 numbers as their URL gives them back (−0 is 0), so that a reload gives back the very same state. */
const asInUrl = (values: readonly number[]): Mat4 => mat4.fromRows([0, 1, 2, 3].map((r) => values.slice(4 * r, 4 * r + 4).map((x) => x + 0)));

export function fromBuild(b: Build): Mat4 {
  const [kxx, kyy, kzz] = b.scale, [kxy, kxz, kyz] = b.shear;
  const K = mat3.fromRows([[kxx, kxy, kxz], [0, kyy, kyz], [0, 0, kzz]]);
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
  const c0 = col(0), c1 = col(1), c2 = col(2);
  const kxx = vec3.length(c0);
  const e0 = kxx > 0 ? vec3.scale(c0, 1 / kxx) : ([1, 0, 0] as Vec3);
  const kxy = vec3.dot(e0, c1);
  const w1 = vec3.sub(c1, vec3.scale(e0, kxy));
  const kyy = vec3.length(w1);
  const e1 = kyy > 1e-14 * vec3.length(c1) ? vec3.scale(w1, 1 / kyy) : vec3.normalize(vec3.cross(e0, Math.abs(e0[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
  const e2 = vec3.cross(e0, e1);
  const Q = mat3.fromRows([[e0[0], e1[0], e2[0]], [e0[1], e1[1], e2[1]], [e0[2], e1[2], e2[2]]]);
  const eulerDeg = canonicalAnglesDeg(toDeg(euler.fromMat3(Q, 'XYZ')), 'XYZ');
  return { translation: mat4.translationPart(m), eulerDeg, scale: [kxx, vec3.dot(e1, c1), vec3.dot(e2, c2)], shear: [kxy, vec3.dot(e0, c2), vec3.dot(e1, c2)] };
}

/** The builder's angles as the sliders keep them: α, γ within ±180°, β within ±90° (else the same rotation's canonical angles). */
export function withBuildAngle(b: Build, index: 0 | 1 | 2, deg: number): Build {
  const eulerDeg: [number, number, number] = [...b.eulerDeg];
  eulerDeg[index] = wrapDeg(deg);
  return { ...b, eulerDeg: canonicalAnglesDeg(eulerDeg, 'XYZ') };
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
    read.ignored.push({ name, reason: { key: 'affine.reasonProjective', vars: { row: urlNumbers(values.slice(12)) } } });
    return DEFAULT_STATE[name];
  };
  const m1 = key('m1'), m2 = key('m2');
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
export function withKeyRows(state: State, key: Key, rows: readonly (readonly number[])[]): State | { error: 'projective' } {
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
  const minus = Math.hypot(...a.map((x, i) => x - b[i]!)), plus = Math.hypot(...a.map((x, i) => x + b[i]!));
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
    p: mat4.translationPart(m), L, R, D, det: mat3.determinant(L), q,
    trace: R[0]! + R[4]! + R[8]!,
    shortcut: { ...s, error: s.q ? quatDistance(s.q, q) : null },
    angleDeg: 2 * Math.atan2(Math.hypot(q[0], q[1], q[2]), Math.abs(q[3])) / DEG,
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

/** Each method's M(t). */
function methodsAt(m1: Mat4, m2: Mat4, k1: KeyParts, k2: KeyParts, t: number): { steps: StepsAt; M: Record<Method, Mat4> } {
  const steps = stepsAt(k1, k2, t);
  const naive = mat4.fromRows(mat4.toRows(m1).map((row, r) => row.map((x, c) => (1 - t) * x + t * m2[4 * r + c]!)));
  const rigid = mat4.compose(steps.p, steps.R);
  return { steps, M: { naive, steps: steps.M, rigid } };
}

/** The t of the onion skin: faint copies of each method's body along the way. */
export const ONION_T = [0.25, 0.5, 0.75] as const;
/** Samples of t for the curves (det over t). */
const CURVE_SAMPLES = 100;
/** The point of the body whose path each method traces: the middle of its nose (the body is 1.5 long). */
export const NOSE: Vec3 = [0.81, 0, 0];

const det4 = (m: Mat4) => mat3.determinant(mat4.linearPart(m));

/**
 * What the naive lerp's det does on the way: it 'crosses' 0 when it goes below (the body turns inside
 * out), 'touches' 0 when it reaches 0 and comes back (flat for an instant: a 180° pair), else stays
 * 'positive' (down to `min`). Zero is taken relative to the largest |det| on the way (rounding).
 */
export function naiveDetShape(ts: readonly number[], dets: readonly number[]): { readonly shape: 'crosses' | 'touches' | 'positive'; readonly min: number; readonly tAtMin: number } {
  const zero = 1e-12 * Math.max(...dets.map(Math.abs));
  let at = 0;
  dets.forEach((d, i) => { if (d < dets[at]!) at = i; });
  const min = dets[at]!;
  return { shape: min < -zero ? 'crosses' : min <= zero ? 'touches' : 'positive', min, tAtMin: ts[at]! };
}

/** What depends on the keys only (not on t): scrubbing t reuses all of it. */
const keysOf = memoLast((m1: Mat4, m2: Mat4) => {
  const k1 = keyParts(m1), k2 = keyParts(m2);
  const dot = quat.dot(k1.q, k2.q);
  const ts = Array.from({ length: CURVE_SAMPLES + 1 }, (_, i) => i / CURVE_SAMPLES);
  const samples = ts.map((t) => methodsAt(m1, m2, k1, k2, t).M);
  const det = Object.fromEntries(METHODS.map((m) => [m, samples.map((s) => det4(s[m]))])) as Record<Method, number[]>;
  const nosePaths = Object.fromEntries(METHODS.map((m) => [m, samples.map((s) => mat4.transformPoint(s[m], NOSE))])) as Record<Method, Vec3[]>;
  const onion = ONION_T.map((t) => methodsAt(m1, m2, k1, k2, t).M);
  return { k1, k2, dot, flipped: dot < 0, curves: { ts, det }, nosePaths, onion, naive: naiveDetShape(ts, det.naive), steps: { min: Math.min(...det.steps), max: Math.max(...det.steps) } };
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

export interface Polar {
  readonly M: Mat3;
  readonly det: number;
  /** 'singular' when σ_min is 0 to the rounding (|det| tiny against the row lengths). */
  readonly kind: 'positive' | 'negative' | 'singular';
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
  /** The iteration R₀ = M, Rᵢ₊₁ = ½(Rᵢ + Rᵢ⁻ᵀ); null when M is singular (R₀⁻¹ does not exist). */
  readonly iteration: readonly IterationRow[] | null;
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
  // W's column of a zero σ is a completion: its sign is free, so O is made a rotation there
  const singular = !(sigma[2] > 1e-14 * sigma[0]);
  const W0 = columns(svd.U, order);
  const W = singular && mat3.determinant(W0) * mat3.determinant(V) < 0 ? columns(W0, [0, 1, 2], [1, 1, -1]) : W0;
  const O = mat3.multiply(W, mat3.transpose(V));
  const { R, D } = mat3.polar(M);
  const kind = singular ? 'singular' : det > 0 ? 'positive' : 'negative';
  const flipped = kind === 'negative' ? mat3.multiply(columns(W, [0, 1, 2], [1, 1, -1]), mat3.transpose(V)) : O;
  let iteration: IterationRow[] | null = null;
  if (!singular) {
    try {
      iteration = mat3.polarIteration(M).map((Ri, i) => ({ i, Ri, toLimit: maxAbsDiff(Ri, O), orthogonality: mat3.orthogonalityError(Ri) }));
    } catch {
      iteration = null; // nearly singular for the inverse's own test: the iteration cannot start
    }
  }
  return {
    M, det, kind, W, sigma, V, O, detO: mat3.determinant(O), R, D,
    dEigen: [sigma[0], sigma[1], kind === 'negative' ? -sigma[2] : sigma[2]],
    svdAgrees: maxAbsDiff(flipped, R), iteration,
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
  };
  readonly polar: Polar;
}

export function derive(state: State): Derived {
  const keys = keysOf(state.m1, state.m2);
  const { steps, M } = methodsAt(state.m1, state.m2, keys.k1, keys.k2, state.t);
  const det = { naive: det4(M.naive), steps: det4(M.steps), rigid: det4(M.rigid) };
  const agreement = maxAbsDiff(M.steps, mat4.interpolateAffine(state.m1, state.m2, state.t));
  return { ...keys, at: { steps, M, det, agreement }, polar: polarOf(mat4.linearPart(state[state.polar])) };
}
