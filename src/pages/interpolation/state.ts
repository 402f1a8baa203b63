/**
 * Interpolating between two orientations four ways, at the same t: the matrices entry by entry, the
 * Euler angles, the quaternions' LERP (normalized) and SLERP. Everything shown is derived here, purely.
 */
import { axisAngle, euler, mat3, quat, vec3, type EulerConvention, type Mat3, type Quat, type Vec3 } from '../../math';
import { DEG } from '../../math';
import { ParamReader, urlNumbers } from '../../ui/url';
import { parseNumbers } from '../../ui/parse';
import type { Parsed } from '../../ui/page';
import { memoLast } from '../../ui/memo';
import {
  canonicalAnglesDeg,
  convertAnglesDeg,
  toDeg,
  toRad as rad,
  withAngle as withEulerAngle,
  eulerAnglesParam,
} from '../../ui/euler-params';
import { claims } from '../../ui/claims';
import { DECIMALS } from '../../i18n';

export interface State {
  readonly convention: EulerConvention;
  /**
   * The two ends, as Euler angles of `convention` in degrees, exactly as typed (400°, β beyond its
   * slider): the Euler lerp interpolates these, and q2's sign (so which way is long) follows them.
   */
  readonly fromDeg: Vec3;
  readonly toDeg: Vec3;
  readonly t: number;
  /** The lecture's algorithm: `if dot(q1, q2) < 0: q2 = −q2` before LERP and SLERP. */
  readonly shortest: boolean;
  /**
   * Many keys (`keys=`): 2 to 8 Euler triples of `convention` in degrees, as typed; t then runs over [0, n − 1].
   * Absent: the two-key page (from, to).
   */
  readonly keysDeg?: readonly Vec3[] | undefined;
}

export const METHODS = ['matrix', 'euler', 'lerp', 'slerp'] as const;
export type Method = (typeof METHODS)[number];

/**
 * The lecture's comparison: two orientations 118° apart, far enough for every method to show its flaw (the matrix
 * lerp's det is 0.27 at t = ½).
 */
export const DEFAULT_STATE: State = {
  convention: 'XYZ',
  fromDeg: [0, 0, 0],
  toDeg: [100, 30, 40],
  t: 0.5,
  shortest: true,
};

/** Named states: each a lesson of the lecture. */
export const PRESETS = {
  lecture: DEFAULT_STATE,
  /**
   * β near its lock at both ends, where only α + γ matters much: two orientations 20° apart whose α and γ
   * differ by 180° each. The Euler lerp sweeps α + γ through a whole turn: it wanders 359°.
   */
  gimbal: { convention: 'XYZ', fromDeg: [120, 80, 30], toDeg: [-60, 80, -150], t: 0.5, shortest: true },
  /**
   * Two orientations 2° apart across α = ±180°: q1 · q2 = cos 179° ≈ −1. Taken the long way, LERP's
   * combination (1 − t) q1 + t q2 nearly vanishes at t = ½ and its angular speed spikes there.
   */
  opposite: { convention: 'XYZ', fromDeg: [179, 30, 20], toDeg: [-179, 30, 20], t: 0.5, shortest: false },
  identical: { convention: 'XYZ', fromDeg: [30, 40, 50], toDeg: [30, 40, 50], t: 0.5, shortest: true },
} as const satisfies Record<string, State>;
export type Preset = keyof typeof PRESETS;

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const convention = read.oneOf('conv', euler.CONVENTIONS, DEFAULT_STATE.convention);
  const angles = (name: string, fallback: Vec3) => eulerAnglesParam(read, name, fallback);
  const fromDeg = angles('from', DEFAULT_STATE.fromDeg);
  const toDeg = angles('to', DEFAULT_STATE.toDeg);
  const keysDeg = keysParam(params, read);
  const [t] = read.numbers('t', 1, [DEFAULT_STATE.t], 0, tMaxOf({ keysDeg }));
  const shortest = read.flag('shortest', DEFAULT_STATE.shortest);
  return { state: { convention, fromDeg, toDeg, t: t!, shortest, keysDeg }, ignored: read.ignored };
}

export function serialize(state: State): URLSearchParams {
  const p = new URLSearchParams();
  p.set('conv', state.convention);
  p.set('from', urlNumbers(state.fromDeg));
  p.set('to', urlNumbers(state.toDeg));
  p.set('t', urlNumbers([state.t]));
  p.set('shortest', state.shortest ? '1' : '0');
  if (state.keysDeg) p.set('keys', keysText(state.keysDeg));
  return p;
}

/** One angle of the start changed (a slider or its field): kept as typed, as on the other pages. */
export function withFromAngle(state: State, index: 0 | 1 | 2, deg: number): State {
  return {
    ...state,
    fromDeg: withEulerAngle({ anglesDeg: state.fromDeg, convention: state.convention }, index, deg).anglesDeg,
  };
}

/** The end typed as any finite angles: kept as typed. */
export function withTo(state: State, typedDeg: Vec3): State {
  return { ...state, toDeg: [...typedDeg] };
}

/** An end turned with the pointer (the ArcBall, at t = 0 or 1): its angles are the new orientation's canonical ones. */
export function withEndTurned(state: State, end: 'from' | 'to', q: Quat): State {
  const anglesDeg = toDeg(euler.fromQuat(q, state.convention));
  return end === 'from' ? { ...state, fromDeg: anglesDeg } : { ...state, toDeg: anglesDeg };
}

/**
 * Another convention: both orientations stay, their angles are re-derived (so the Euler path changes, the others do
 * not).
 */
export function withConvention(state: State, convention: EulerConvention): State {
  return {
    ...state,
    convention,
    fromDeg: convertAnglesDeg(state.fromDeg, state.convention, convention),
    toDeg: convertAnglesDeg(state.toDeg, state.convention, convention),
    keysDeg: state.keysDeg?.map((k) => convertAnglesDeg(k, state.convention, convention)),
  };
}

export function withPreset(state: State, preset: Preset): State {
  const p = PRESETS[preset];
  return { ...state, ...p, fromDeg: [...p.fromDeg], toDeg: [...p.toDeg], keysDeg: undefined }; // back to two keys
}

/**
 * A set-state naming `conv` but not the ends keeps both orientations, as the select does; `t` alone keeps the rest (the
 * default).
 */
export function applyNamed(current: State, next: State, named: ReadonlySet<string>): State {
  if (!named.has('conv')) return next;
  const kept = withConvention(current, next.convention);
  return {
    ...next,
    fromDeg: named.has('from') ? next.fromDeg : kept.fromDeg,
    toDeg: named.has('to') ? next.toDeg : kept.toDeg,
    keysDeg: named.has('keys') ? next.keysDeg : kept.keysDeg,
  };
}

/**
 * The point of the body whose paths are traced, on the unit sphere: off every body axis, so that no turn about one of
 * them leaves it in place.
 */
export const TIP: Vec3 = vec3.normalize([1, 0.6, 0.35]);
/** Samples of t for the traces and the plots (t = i / SAMPLES): t = ½ is one of them. */
export const SAMPLES = 100;
/** The step of the central difference for the angular speed. */
const SPEED_STEP = 1e-5;
/** At or below this determinant the matrix lerp has no polar rotation worth the name (flat, or turned inside out). */
const FLAT_DET = 1e-9;

/** The quaternions of both ends, and which q2 LERP and SLERP use. */
interface Ends {
  readonly q1: Quat;
  readonly q2: Quat;
  readonly R1: Mat3;
  readonly R2: Mat3;
  readonly fromRad: Vec3;
  readonly toRad: Vec3;
  readonly convention: EulerConvention;
  readonly shortest: boolean;
}

const endsOf = memoLast((fromDeg: Vec3, toDeg: Vec3, convention: EulerConvention, shortest: boolean): Ends => {
  const fromRad = rad(fromDeg),
    toRad = rad(toDeg);
  const q1 = quat.fromEuler(fromRad, convention),
    q2 = quat.fromEuler(toRad, convention);
  return { q1, q2, R1: mat3.fromQuat(q1), R2: mat3.fromQuat(q2), fromRad, toRad, convention, shortest };
});

/** Below this norm, (1 − t) q1 + t q2 is 0 up to the rounding of q1 and q2: LERP has no direction to normalize. */
const LERP_ZERO = 1e-9;

/** LERP, or null where its combination vanishes (q2 = −q1 at t = ½, the long way): no rotation there. */
function lerpAt(e: Ends, t: number): Quat | null {
  const q2 = e.shortest && quat.dot(e.q1, e.q2) < 0 ? quat.negate(e.q2) : e.q2;
  const sum = e.q1.map((x, i) => (1 - t) * x + t * q2[i]!);
  return Math.hypot(...sum) < LERP_ZERO ? null : quat.nlerp(e.q1, e.q2, t, e.shortest);
}

/**
 * Each method's orientation at t, as a quaternion (the matrix lerp: its polar rotation, null where det ≤ 0); and M(t)
 * itself.
 */
function rotationsAt(e: Ends, t: number): { M: Mat3; det: number; q: Record<Method, Quat | null> } {
  const M = mat3.lerp(e.R1, e.R2, t);
  const det = mat3.determinant(M);
  return {
    M,
    det,
    q: {
      matrix: det > FLAT_DET ? quat.fromMat3(mat3.polar(M).R) : null,
      euler: quat.fromEuler(euler.lerp(e.fromRad, e.toRad, t), e.convention),
      lerp: lerpAt(e, t),
      slerp: quat.slerp(e.q1, e.q2, t, e.shortest),
    },
  };
}

const angleFrom = (q1: Quat, q: Quat | null) => (q === null ? null : quat.angleBetween(q1, q) / DEG);

/**
 * |dθ/dt| in degrees per unit of t, θ the angle turned: a central difference (one-sided at the ends);
 * null where the method has no rotation at t (`here`, the methods' rotations at t).
 */
function speedsAt(e: Ends, t: number, here: Record<Method, Quat | null>): Record<Method, number | null> {
  // two differences, of steps h and h/2, combined (Richardson): the error goes from h² to h⁴, so the
  // digits shown stay true near a spike (the matrix lerp by a turn of 179.9°: 131312.2 °/t, not 131289.2)
  const difference = (step: number) => {
    const lo = Math.max(0, t - step),
      hi = Math.min(1, t + step);
    const a = rotationsAt(e, lo).q,
      b = rotationsAt(e, hi).q;
    return (m: Method) => {
      const qa = a[m],
        qb = b[m];
      return qa === null || qb === null ? null : quat.angleBetween(qa, qb) / DEG / (hi - lo);
    };
  };
  const coarse = difference(SPEED_STEP),
    fine = difference(SPEED_STEP / 2);
  const speed = (m: Method) => {
    const c = coarse(m),
      f = fine(m);
    return c === null || f === null || here[m] === null
      ? null
      : t - SPEED_STEP < 0 || t + SPEED_STEP > 1
        ? f
        : (4 * f - c) / 3;
  };
  return { matrix: speed('matrix'), euler: speed('euler'), lerp: speed('lerp'), slerp: speed('slerp') };
}

export interface Curves {
  /** t = i / SAMPLES */
  readonly ts: readonly number[];
  /** The traced point's path for each method; the matrix lerp's leaves the sphere. */
  readonly paths: Readonly<Record<Method, readonly Vec3[]>>;
  /** The SLERP path not taken (the other sign of q2): both ways are drawn when q1 · q2 < 0. */
  readonly otherSlerpPath: readonly Vec3[];
  /** Per sample; null where undefined (the matrix lerp where det ≤ 0, LERP through 0). */
  readonly speedDeg: Readonly<Record<Method, readonly (number | null)[]>>;
  readonly angleDeg: Readonly<Record<Method, readonly (number | null)[]>>;
  readonly det: readonly number[];
  readonly orthogonalityError: readonly number[];
  /**
   * The whole turn of each method, degrees: the sum of the sampled steps, a step across samples where
   * the method has no rotation included (the matrix lerp through det = 0 jumps there: its turn counts).
   */
  readonly totalTurnDeg: Readonly<Record<Method, number>>;
  /**
   * The largest turn made across samples without a rotation (a jump), with the t where it is undefined; null when there
   * is none.
   */
  readonly jump: Readonly<Record<Method, Jump | null>>;
}

/** A turn made across the samples where a method is undefined: from the last t before to the first after. */
export interface Jump {
  readonly fromT: number;
  readonly toT: number;
  readonly turnDeg: number;
}

/**
 * A step across undefined samples counts as a jump when it turns more than this (degrees): a rounding-level step is no
 * jump.
 */
export const JUMP_DEG = 1e-6;

/**
 * Of a method's sampled rotations (null where undefined), the whole turn and its largest jump across
 * undefined samples. `signed`: the quaternions' signs are continuous along the path (Euler, LERP, SLERP),
 * so a step turns twice its 4D arc (LERP through q = 0 between q1 and −q1 turns 360°, not 0°); the matrix
 * lerp's polar rotations have no sign of their own, so its steps are the angles between rotations.
 */
function turnOf(
  ts: readonly number[],
  qs: readonly (Quat | null)[],
  signed: boolean,
): { totalDeg: number; jump: Jump | null } {
  let totalDeg = 0;
  let jump: Jump | null = null;
  let last: { q: Quat; i: number } | null = null;
  qs.forEach((q, i) => {
    if (q === null) return;
    if (last !== null) {
      const stepDeg = (signed ? 2 * quatArc(last.q, q) : quat.angleBetween(last.q, q)) / DEG;
      totalDeg += stepDeg;
      if (i - last.i > 1 && stepDeg > JUMP_DEG && stepDeg > (jump?.turnDeg ?? 0))
        jump = { fromT: ts[last.i]!, toT: ts[i]!, turnDeg: stepDeg };
    }
    last = { q, i };
  });
  return { totalDeg, jump };
}

/** One value per method. */
export function perMethod<T>(f: (m: Method) => T): Record<Method, T> {
  return { matrix: f('matrix'), euler: f('euler'), lerp: f('lerp'), slerp: f('slerp') };
}

/** Everything over t ∈ [0, 1]: not on t itself, so scrubbing t reuses it (and the traces upload nothing). */
const curvesOf = memoLast((fromDeg: Vec3, toDeg: Vec3, convention: EulerConvention, shortest: boolean): Curves => {
  const e = endsOf(fromDeg, toDeg, convention, shortest);
  const ts = Array.from({ length: SAMPLES + 1 }, (_, i) => i / SAMPLES);
  const at = ts.map((t) => rotationsAt(e, t));
  const speeds = ts.map((t, i) => speedsAt(e, t, at[i]!.q));
  const turns = perMethod((m) =>
    turnOf(
      ts,
      at.map((r) => r.q[m]),
      m !== 'matrix',
    ),
  );
  const other = { ...e, shortest: !shortest };
  return {
    ts,
    paths: {
      matrix: at.map((r) => mat3.transformVector(r.M, TIP)),
      euler: at.map((r) => quat.rotate(r.q.euler!, TIP)),
      // LERP's path is SLERP's great circle (only the speed differs); where it is undefined, SLERP's point keeps the
      // line whole
      lerp: at.map((r) => quat.rotate(r.q.lerp ?? r.q.slerp!, TIP)),
      slerp: at.map((r) => quat.rotate(r.q.slerp!, TIP)),
    },
    otherSlerpPath: ts.map((t) => quat.rotate(quat.slerp(e.q1, e.q2, t, other.shortest), TIP)),
    speedDeg: perMethod((m) => speeds.map((s) => s[m])),
    angleDeg: perMethod((m) => at.map((r) => angleFrom(e.q1, r.q[m]))),
    det: at.map((r) => r.det),
    orthogonalityError: at.map((r) => mat3.orthogonalityError(r.M)),
    totalTurnDeg: perMethod((m) => turns[m].totalDeg),
    jump: perMethod((m) => turns[m].jump),
  };
});

/**
 * The angle Ω between two unit quaternions in 4D, cos Ω = a · b, in [0, π] (not folded as the angle
 * between rotations is): from the half chords ‖a − b‖ = 2 sin(Ω/2), ‖a + b‖ = 2 cos(Ω/2), every digit kept.
 */
export function quatArc(a: Quat, b: Quat): number {
  const d = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]);
  const s = Math.hypot(a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]);
  return 2 * Math.atan2(d, s);
}

/** `canonical` when it is not `typed` (the typed angles are outside the sliders' ranges), else null. */
const differs = (canonical: Vec3, typed: Vec3): Vec3 | null =>
  canonical.some((x, i) => x !== typed[i]) ? canonical : null;

/** The shortest-path facts: independent of t. */
const endsFactsOf = memoLast((fromDeg: Vec3, toDeg: Vec3, convention: EulerConvention, shortest: boolean) => {
  const e = endsOf(fromDeg, toDeg, convention, shortest);
  const dot = quat.dot(e.q1, e.q2);
  const flipped = shortest && dot < 0;
  const q2Used = flipped ? quat.negate(e.q2) : e.q2;
  /** θ: the angle between the two orientations, in [0°, 180°]; the other way round is 360° − θ. */
  const thetaDeg = quat.angleBetween(e.q1, e.q2) / DEG;
  // Ω of the lecture's formula, cos Ω = q1 · q2 (the q2 used): 2Ω is what SLERP turns
  const omegaRad = quatArc(e.q1, q2Used);
  const relative = axisAngle.fromMat3(mat3.multiply(mat3.transpose(e.R1), e.R2));
  return {
    q1: e.q1,
    q2: e.q2,
    q2Used,
    R1: e.R1,
    R2: e.R2,
    dot,
    flipped,
    thetaDeg,
    omegaRad,
    /** q1 · q2 ≥ 0: q1 → q2 is the short way already (at 0 both ways turn 180°). */
    shortAlready: dot >= 0,
    /**
     * Which way LERP and SLERP go when there are two: 'short' (−q2 used) or 'long' (q2 kept); null when q1 → q2 is
     * short already.
     */
    way: dot >= 0 ? null : flipped ? ('short' as const) : ('long' as const),
    /** Ω = 0: both ends are the same quaternion (SLERP's sin Ω = 0, its weights are their limits). */
    omegaZero: omegaRad === 0,
    /**
     * Each end's angles within the sliders' ranges when the typed ones are not (the same orientation, shown beside);
     * else null.
     */
    canonicalDeg: {
      from: differs(canonicalAnglesDeg(fromDeg, convention), fromDeg),
      to: differs(canonicalAnglesDeg(toDeg, convention), toDeg),
    },
    /** log(R1ᵀ R2) as axis-angle: the lecture's R1 exp(t log(R1ᵀ R2)) turns about this axis. */
    log: relative,
    /**
     * log's axis is opposite to the axis SLERP turns about from R1 (the vector part of q1* q2, q2 the one
     * used): both ways are as short at θ = 180°, and log may take the other one. Decided by the sign.
     */
    logAgainstSlerp:
      vec3.dot(relative.axis, quat.multiply(quat.conjugate(e.q1), q2Used).slice(0, 3) as unknown as Vec3) < 0,
    /** −q2 is R2, but −R2 is not a rotation: its determinant. */
    minusR2Det: mat3.determinant(mat3.fromRows(mat3.toRows(e.R2).map((row) => row.map((x) => -x)))),
  };
});

export interface Derived {
  readonly curves: Curves;
  readonly ends: ReturnType<typeof endsFactsOf>;
  /** Every method at the state's t. */
  readonly at: {
    readonly q: Readonly<Record<Method, Quat | null>>;
    /** The component-wise lerp M(t) as it is (not a rotation), its determinant and max |MᵀM − I|. */
    readonly M: Mat3;
    readonly det: number;
    readonly orthogonalityError: number;
    /** The Euler angles at t (degrees). */
    readonly eulerDeg: Vec3;
    readonly angleDeg: Readonly<Record<Method, number | null>>;
    readonly speedDeg: Readonly<Record<Method, number | null>>;
    /** The traced point at t for each method. */
    readonly points: Readonly<Record<Method, Vec3>>;
    /** SLERP's two weights, sin((1 − t)Ω)/sin Ω and sin(tΩ)/sin Ω (their limits 1 − t and t when Ω = 0). */
    readonly weights: readonly [number, number];
    /** R1 exp(t log(R1ᵀ R2)), through axis-angle, and its largest difference from the shortest-path SLERP's matrix. */
    readonly manifold: Mat3;
    readonly manifoldDifference: number;
    /**
     * What the manifold formula is to the SLERP shown: 'same' (log turns about SLERP's axis); 'long' (the
     * SLERP shown goes the long way, log the short one); 'halfTurn' (θ = 180° to rounding: both ways
     * are as short and log turns about the other axis).
     */
    readonly manifoldIs: 'same' | 'long' | 'halfTurn';
    /** M(t) is a rotation (mat3.isRotation: max |MᵀM − I| and |det M − 1| ≤ ROTATION_TOLERANCE). */
    readonly isRotation: boolean;
  };
  /** Many keys: piecewise SLERP and SQUAD (null with two ends; the fields above then show keys 0 → 1 at min(t, 1)). */
  readonly keys: KeysDerived | null;
}

// ── Many keys (issue 25, part 2): `keys=α,β,γ;α,β,γ;…`, piecewise SLERP and SQUAD over t ∈ [0, n − 1] ──────────

/** How many keys `keys=` takes. */
export const MIN_KEYS = 2;
export const MAX_KEYS = 8;
export const KEY_METHODS = ['keySlerp', 'squad'] as const;
export type KeyMethod = (typeof KEY_METHODS)[number];

/**
 * Four keys, all turns about different axes (90° about z, then 60° about x, then 120° about y): piecewise SLERP
 * turns at 90, 60 and 120 °/t on its three segments, its speed jumps at keys 1 and 2.
 */
export const KEYS_EXAMPLE_DEG: readonly Vec3[] = [
  [0, 0, 0],
  [0, 0, 90],
  [60, 0, 90],
  [60, 120, 90],
];

/** The keys' text, as the URL and the field write it: `α,β,γ;α,β,γ` with the digits as typed. */
export function keysText(keysDeg: readonly Vec3[]): string {
  return keysDeg.map((k) => urlNumbers(k)).join(';');
}

/**
 * `α,β,γ;…` (dot decimals, as in the URL): 2 to 8 triples of finite angles within ±10⁴°, kept as typed; else null.
 * Without a `;`, a flat list of 3n numbers is n keys, three by three: what a `set-state` array (`[0,0,0, 0,0,90]`, or
 * nested `[[0,0,0],[0,0,90]]`, flattened) arrives as.
 */
export function parseKeys(text: string): Vec3[] | null {
  const triples = text.includes(';') ? text.split(';').map((s) => s.trim()) : flatTriples(text);
  if (triples.length < MIN_KEYS || triples.length > MAX_KEYS) return null;
  const keys: Vec3[] = [];
  for (const triple of triples) {
    const read = parseNumbers(triple, 3, 'en');
    if (!read.ok || read.values.some((x) => Math.abs(x) > 1e4)) return null;
    keys.push(read.values as unknown as Vec3);
  }
  return keys;
}

/** A flat `a,b,c,d,e,f,…` as its triples' texts (`a,b,c`, `d,e,f`, …); a count not a multiple of 3 keeps one bad. */
function flatTriples(text: string): string[] {
  const numbers = text.split(',');
  if (numbers.length % 3 !== 0) return [text];
  return Array.from({ length: numbers.length / 3 }, (_, i) => numbers.slice(3 * i, 3 * i + 3).join(','));
}

/** The reason a `keys` text is refused, for the notice and the field (one message: what it takes). */
export const KEYS_REASON = {
  key: 'interpolation.keysReason',
  vars: { min: MIN_KEYS, max: MAX_KEYS, minNumbers: 3 * MIN_KEYS, maxNumbers: 3 * MAX_KEYS },
} as const;

/** `keys` from the URL: the keys as typed, or undefined (two-key mode; a bad text also gets a notice). */
function keysParam(params: URLSearchParams, read: ParamReader): Vec3[] | undefined {
  const text = params.get('keys');
  if (text === null) return undefined;
  const keys = parseKeys(text);
  if (keys === null) read.ignored.push({ name: 'keys', reason: KEYS_REASON });
  return keys ?? undefined;
}

/** The largest t of a state: n − 1 with n keys, 1 with two ends. */
export const tMaxOf = (state: Pick<State, 'keysDeg'>): number => (state.keysDeg ? state.keysDeg.length - 1 : 1);

/** New keys typed (as typed): t kept when it is within the new range, else the last key. */
export function withKeys(state: State, keysDeg: readonly Vec3[]): State {
  return { ...state, keysDeg: keysDeg.map((k) => [...k] as unknown as Vec3), t: Math.min(state.t, keysDeg.length - 1) };
}

/** The four-key example, at t = 1.5 (between the keys where SLERP's speed jumps). */
export function withKeysExample(state: State): State {
  return { ...withKeys(state, KEYS_EXAMPLE_DEG), convention: 'XYZ', t: 1.5 };
}

/** A jump of piecewise SLERP's angular speed at an interior key: the speeds of the segments before and after. */
export interface KeyJump {
  readonly key: number;
  readonly beforeDeg: number;
  readonly afterDeg: number;
}

/**
 * A speed change at a key of at least this (° per unit of t) is a jump: one unit of the last digit the page shows of a
 * speed (DECIMALS.angle; in radians two more digits, 0.001 rad < 0.1°). Two speeds this far apart never round to the
 * same printed value, so a jump said is one the reader sees; under it the speeds agree to the digit shown.
 */
export const KEY_JUMP_DEG = 10 ** -DECIMALS.angle;

/** Whether piecewise SLERP's speed jumps at a key: |after − before| ≥ KEY_JUMP_DEG. */
export const isKeyJump = (beforeDeg: number, afterDeg: number): boolean =>
  Math.abs(afterDeg - beforeDeg) >= KEY_JUMP_DEG;
/**
 * SQUAD's speed counts as continuous at a key when its one-sided speeds there differ by at most this (° per unit of t):
 * the one-sided differences themselves err by about 10⁻⁴.
 */
export const SQUAD_SMOOTH_DEG = 0.01;
/** Samples per segment for the keys' plot and paths. */
export const KEY_SAMPLES = 50;

export interface KeysDerived {
  readonly n: number;
  /** The keys' quaternions, signs aligned (each one's dot with the previous ≥ 0). */
  readonly quats: readonly Quat[];
  readonly curves: {
    /** KEY_SAMPLES per segment, from 0 to n − 1. */
    readonly ts: readonly number[];
    readonly speedDeg: Readonly<Record<KeyMethod, readonly number[]>>;
    readonly paths: Readonly<Record<KeyMethod, readonly Vec3[]>>;
    /** The traced point at each key. */
    readonly keyPoints: readonly Vec3[];
  };
  /** Piecewise SLERP's speed on each segment: the angle between its keys per unit of t. */
  readonly segmentSpeedDeg: readonly number[];
  /** Where piecewise SLERP's speed changes by KEY_JUMP_DEG or more (isKeyJump). */
  readonly jumps: readonly KeyJump[];
  /** SQUAD's largest change of speed across an interior key (numerical, one-sided differences): ~0, it is C¹. */
  readonly squadKeyChangeDeg: number;
  /** squadKeyChangeDeg ≤ SQUAD_SMOOTH_DEG. */
  readonly squadSmooth: boolean;
  readonly at: {
    readonly q: Readonly<Record<KeyMethod, Quat>>;
    readonly speedDeg: Readonly<Record<KeyMethod, number>>;
    readonly points: Readonly<Record<KeyMethod, Vec3>>;
    /** The angle between the two methods' rotations at t. */
    readonly apartDeg: number;
  };
}

/**
 * SQUAD's |dθ/dt| at t (° per unit of t) from one side: `side` −1 looks back, +1 ahead, 0 both ways (central, with
 * Richardson's h⁴ step as `speedsAt`). Piecewise SLERP's speed is exact per segment: no difference needed.
 */
function squadSpeedDeg(quats: readonly Quat[], t: number, side: -1 | 0 | 1): number {
  const tMax = quats.length - 1;
  const difference = (step: number) => {
    const lo = side > 0 ? t : Math.max(0, t - step),
      hi = side < 0 ? t : Math.min(tMax, t + step);
    return quat.angleBetween(quat.squadPath(quats, lo), quat.squadPath(quats, hi)) / DEG / (hi - lo);
  };
  const coarse = difference(SPEED_STEP),
    fine = difference(SPEED_STEP / 2);
  return side !== 0 || t - SPEED_STEP < 0 || t + SPEED_STEP > tMax ? fine : (4 * fine - coarse) / 3;
}

/** The segment of t: ⌊t⌋, the last one at t = n − 1. */
const segmentAt = (n: number, t: number) => Math.min(Math.floor(t), n - 2);

/** Everything over t ∈ [0, n − 1] of one list of keys: not on t (scrubbing reuses it). */
const keysCurvesOf = memoLast((keysDeg: readonly Vec3[], convention: EulerConvention) => {
  const quats = quat.alignSigns(keysDeg.map((k) => quat.fromEuler(rad(k), convention)));
  const n = quats.length;
  const segmentSpeedDeg = quats.slice(1).map((q, i) => quat.angleBetween(quats[i]!, q) / DEG);
  const ts = Array.from({ length: KEY_SAMPLES * (n - 1) + 1 }, (_, i) => i / KEY_SAMPLES);
  const speedDeg = {
    keySlerp: ts.map((t) => segmentSpeedDeg[segmentAt(n, t)]!),
    squad: ts.map((t) => squadSpeedDeg(quats, t, 0)),
  };
  const paths = {
    keySlerp: ts.map((t) => quat.rotate(quat.slerpPath(quats, t), TIP)),
    squad: ts.map((t) => quat.rotate(quat.squadPath(quats, t), TIP)),
  };
  const interior = Array.from({ length: n - 2 }, (_, i) => i + 1);
  const jumps = interior
    .map((key) => ({ key, beforeDeg: segmentSpeedDeg[key - 1]!, afterDeg: segmentSpeedDeg[key]! }))
    .filter((j) => isKeyJump(j.beforeDeg, j.afterDeg));
  const squadKeyChangeDeg = Math.max(
    0,
    ...interior.map((key) => Math.abs(squadSpeedDeg(quats, key, 1) - squadSpeedDeg(quats, key, -1))),
  );
  return {
    n,
    quats,
    curves: { ts, speedDeg, paths, keyPoints: quats.map((q) => quat.rotate(q, TIP)) },
    segmentSpeedDeg,
    jumps,
    squadKeyChangeDeg,
    squadSmooth: squadKeyChangeDeg <= SQUAD_SMOOTH_DEG,
  };
});

/** The keys' part of `derive`: null in two-key mode. */
function deriveKeys(state: State): KeysDerived | null {
  if (!state.keysDeg) return null;
  const c = keysCurvesOf(state.keysDeg, state.convention);
  const t = Math.min(Math.max(state.t, 0), c.n - 1); // a state from the page's controls is within; a stray one is not
  const q = { keySlerp: quat.slerpPath(c.quats, t), squad: quat.squadPath(c.quats, t) };
  return {
    ...c,
    at: {
      q,
      speedDeg: { keySlerp: c.segmentSpeedDeg[segmentAt(c.n, t)]!, squad: squadSpeedDeg(c.quats, t, 0) },
      points: { keySlerp: quat.rotate(q.keySlerp, TIP), squad: quat.rotate(q.squad, TIP) },
      apartDeg: quat.angleBetween(q.keySlerp, q.squad) / DEG,
    },
  };
}

/** M(t) counts as a rotation when max |MᵀM − I| and |det M − 1| are at most this. */
export const ROTATION_TOLERANCE = 1e-9;

/** The predicates behind every conditional sentence of the page, with their tolerances. */
export const CLAIMS = claims([
  {
    predicate: 'ends.shortAlready',
    messages: ['interpolation.oneWay', 'interpolation.bothWays'],
    tolerance: 'the exact sign of q1 · q2 (q1 · q2 = 0 counts as short: both ways turn 180°)',
  },
  {
    predicate: 'ends.way',
    messages: ['interpolation.takesShort', 'interpolation.takesLong'],
    tolerance: 'exact: q1 · q2 < 0 and the check',
  },
  {
    predicate: 'ends.omegaZero',
    messages: ['interpolation.omegaZero', 'interpolation.slerpNote'],
    tolerance: 'Ω = 0 exactly (quatArc: ‖q1 − q2‖ = 0)',
  },
  {
    predicate: 'ends.canonicalDeg',
    messages: ['interpolation.canonicalFrom', 'interpolation.canonicalTo'],
    tolerance: 'exact: the typed angles outside the sliders’ ranges (|α|, |γ| ≤ 180°, β in its range)',
  },
  {
    predicate: 'at.isRotation',
    messages: ['interpolation.matrixNoteRotation', 'interpolation.matrixNote'],
    tolerance: `max |MᵀM − I| and |det M − 1| ≤ ROTATION_TOLERANCE = ${ROTATION_TOLERANCE}`,
  },
  {
    predicate: 'at.manifoldIs',
    messages: ['interpolation.manifoldSame', 'interpolation.manifoldShort', 'interpolation.manifoldHalfTurn'],
    tolerance:
      'exact: the SLERP shown goes the long way, or the sign of log’s axis · SLERP’s axis (opposite only at θ = 180° to rounding)',
  },
  {
    predicate: 'at.q (null)',
    messages: ['interpolation.undefined'],
    tolerance: `det M(t) ≤ FLAT_DET = ${FLAT_DET} (matrix lerp); ‖(1 − t) q1 + t q2‖ < LERP_ZERO = ${LERP_ZERO} (LERP)`,
  },
  {
    predicate: 'curves.jump',
    messages: ['interpolation.jump'],
    tolerance: `a step across undefined samples turning more than JUMP_DEG = ${JUMP_DEG}°`,
  },
  {
    predicate: 'keys.jumps',
    messages: ['interpolation.keysJump', 'interpolation.keysNoJump'],
    tolerance: `|speed after − speed before| ≥ KEY_JUMP_DEG = ${KEY_JUMP_DEG} °/t (the last digit shown) at an interior key`,
  },
  {
    predicate: 'keys.squadSmooth',
    messages: ['interpolation.squadSmooth', 'interpolation.squadNotSmooth'],
    tolerance: `SQUAD's one-sided speeds at each interior key differ by at most SQUAD_SMOOTH_DEG = ${SQUAD_SMOOTH_DEG} °/t`,
  },
  // the S³ inset (issue 25, cards/s3.ts: insetOf)
  {
    predicate: 'insetOf: nearerIs, degenerate',
    messages: ['interpolation.s3NearerQ2', 'interpolation.s3NearerMinus', 'interpolation.s3Same'],
    tolerance: 'nearer: the exact sign of q1 · q2 (as ends.shortAlready); q2 = ±q1: |q1 · q2| > 1 − 1e-12',
  },
  {
    predicate: 'lerpAgainstSlerp: samePoint',
    messages: ['interpolation.s3SamePoint', 'interpolation.s3OtherPoint'],
    tolerance: '‖LERP(t) − SLERP(t)‖ in ℝ⁴ ≤ SAME_POINT_TOLERANCE = 1e-9',
  },
]);

export function derive(state: State): Derived {
  const args = [state.fromDeg, state.toDeg, state.convention, state.shortest] as const;
  const e = endsOf(...args);
  const ends = endsFactsOf(...args);
  const t = Math.min(state.t, 1); // with many keys t runs to n − 1: the two-key part stays on its [0, 1]
  const r = rotationsAt(e, t);
  const omega = ends.omegaRad;
  const weights: readonly [number, number] =
    Math.sin(omega) === 0
      ? [1 - t, t]
      : [Math.sin((1 - t) * omega) / Math.sin(omega), Math.sin(t * omega) / Math.sin(omega)];
  const manifold = mat3.multiply(e.R1, mat3.fromAxisAngle(ends.log.axis, t * ends.log.angle));
  const shortestSlerp = mat3.fromQuat(quat.slerp(e.q1, e.q2, t, true));
  const manifoldDifference = Math.max(...manifold.map((x, i) => Math.abs(x - shortestSlerp[i]!)));
  return {
    curves: curvesOf(...args),
    ends,
    at: {
      q: r.q,
      M: r.M,
      det: r.det,
      orthogonalityError: mat3.orthogonalityError(r.M),
      eulerDeg: euler.lerp(state.fromDeg, state.toDeg, t),
      angleDeg: perMethod((m) => angleFrom(e.q1, r.q[m])),
      speedDeg: speedsAt(e, t, r.q),
      points: {
        matrix: mat3.transformVector(r.M, TIP),
        euler: quat.rotate(r.q.euler!, TIP),
        lerp: quat.rotate(r.q.lerp ?? r.q.slerp!, TIP),
        slerp: quat.rotate(r.q.slerp!, TIP),
      },
      weights,
      manifold,
      manifoldDifference,
      isRotation: mat3.isRotation(r.M, ROTATION_TOLERANCE),
      manifoldIs: ends.way === 'long' ? 'long' : ends.logAgainstSlerp ? 'halfTurn' : 'same',
    },
    keys: deriveKeys(state),
  };
}
