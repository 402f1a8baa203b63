/**
 * Axis-angle & Rodrigues: a rotation (n, θ) applied to a vector v, taken apart as the lecture does;
 * and the rotation between two vectors u1 → u2 with its free twist ψ about u2. The axis and u1, u2 are
 * kept as given (any non-zero length, so that a link gives back what was typed) and normalized here.
 * Everything shown is derived here, purely; every conditional sentence is decided by a predicate of
 * CLAIMS (below), with its tolerance. The state is never rounded: the URL writes every bit of it.
 */
import { axisAngle, DEG, mat3, quat, vec3, type Mat3, type Quat, type Vec3 } from '../../math';
import { SIGNIFICANT } from '../../i18n/precision';
import { ParamReader, urlNumbers } from '../../ui/url';
import { wrapDeg } from '../../ui/euler-params';
import type { Parsed } from '../../ui/page';
import { memoLast } from '../../ui/memo';
import { maxAbs } from '../../ui/numeric';
import { claims } from '../../ui/claims';

/** What the 3D view shows: v taken apart, the formula's three terms tip to tail, or u1 → u2. */
export type SceneView = 'parts' | 'terms' | 'between';
export const VIEWS: readonly SceneView[] = ['parts', 'terms', 'between'];

export interface State {
  /** The axis as given: any finite non-zero vector (n is it normalized). */
  readonly axis: Vec3;
  /** θ in degrees, within [−360°, 360°]: (n, θ + 360°) is the same rotation, and the slider shows both. */
  readonly angleDeg: number;
  /** The vector turned: finite, non-zero. */
  readonly v: Vec3;
  /** The two vectors of "rotation between u1 and u2", as given: finite, non-zero. */
  readonly u1: Vec3;
  readonly u2: Vec3;
  /** ψ in degrees, within [−180°, 180°]: the free turn about u2 after the smallest rotation. */
  readonly twistDeg: number;
  readonly view: SceneView;
}

export const DEFAULT_STATE: State = {
  axis: [-0.48, 0.64, 0.6],
  angleDeg: 80,
  v: [1.2, -1.2, 0.8], // chosen so that the home view shows every arrow side-on and every label apart
  u1: [-0.36, 0.8, 0.48],
  u2: [0.48, -0.6, 0.64],
  twistDeg: 0,
  view: 'parts',
};

export const ANGLE_RANGE_DEG = [-360, 360] as const;
export const TWIST_RANGE_DEG = [-180, 180] as const;

/** θ within [−360°, 360°], unchanged when already there (400° is 40°, −720° is 0°). */
export function wrapTurnDeg(deg: number): number {
  return Math.abs(deg) <= 360 ? deg : (deg % 360) + 0; // + 0: no −0
}

/** A vector that can be normalized: finite, with a non-zero, finite length. */
export function hasDirection(v: Vec3): boolean {
  const length = vec3.length(v);
  return v.every(Number.isFinite) && length > 0 && Number.isFinite(length);
}

/** The numbers as given, −0 made 0 (a URL writes both as 0): a link gives back exactly this state. */
const kept = (v: Vec3): Vec3 => v.map((x) => x + 0) as unknown as Vec3;

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  // a vector without a direction is reported as such (its numbers parsed fine)
  const direction = (name: string, fallback: Vec3): Vec3 => {
    const v = kept(read.numbers(name, 3, fallback) as unknown as Vec3);
    if (hasDirection(v)) return v;
    read.ignored.push({ name, reason: { key: 'axis-angle.reasonZero' } });
    return fallback;
  };
  const axis = direction('axis', DEFAULT_STATE.axis);
  const [angleDeg] = read.numbers('angle', 1, [DEFAULT_STATE.angleDeg], -1e4, 1e4);
  const v = direction('v', DEFAULT_STATE.v);
  const u1 = direction('u1', DEFAULT_STATE.u1);
  const u2 = direction('u2', DEFAULT_STATE.u2);
  const [twistDeg] = read.numbers('twist', 1, [DEFAULT_STATE.twistDeg], -1e4, 1e4);
  const view = read.oneOf('view', VIEWS, DEFAULT_STATE.view);
  return {
    state: { axis, angleDeg: wrapTurnDeg(angleDeg!) + 0, v, u1, u2, twistDeg: wrapDeg(twistDeg!) + 0, view },
    ignored: read.ignored,
  };
}

export function serialize(state: State): URLSearchParams {
  const p = new URLSearchParams();
  p.set('axis', urlNumbers(state.axis));
  p.set('angle', urlNumbers([state.angleDeg]));
  p.set('v', urlNumbers(state.v));
  p.set('u1', urlNumbers(state.u1));
  p.set('u2', urlNumbers(state.u2));
  p.set('twist', urlNumbers([state.twistDeg]));
  if (state.view !== DEFAULT_STATE.view) p.set('view', state.view);
  return p;
}

const FIELDS: Readonly<Record<string, keyof State>> = {
  axis: 'axis',
  angle: 'angleDeg',
  v: 'v',
  u1: 'u1',
  u2: 'u2',
  twist: 'twistDeg',
  view: 'view',
};

/**
 * A set-state message changes the parameters it names and nothing else: naming only `angle` keeps
 * the axis, v, u1, u2 exactly (not as the URL rounds them).
 */
export function applyNamed(current: State, next: State, named: ReadonlySet<string>): State {
  const changed: Partial<Record<keyof State, unknown>> = {};
  for (const name of named) {
    const field = FIELDS[name];
    if (field) changed[field] = next[field];
  }
  return { ...current, ...changed } as State;
}

// ---- transitions: every input gives a new state through one of these (pure, tested) ----

/** The Rodrigues inputs show the Rodrigues picture: from u1 → u2 the view goes back to v's parts. */
const rodriguesView = (view: SceneView): SceneView => (view === 'between' ? 'parts' : view);

/** A typed axis: null when it has no direction (the field says so and the state stays). */
export function withAxis(state: State, axis: Vec3): State | null {
  return hasDirection(axis) ? { ...state, axis: kept(axis), view: rodriguesView(state.view) } : null;
}

export function withAngle(state: State, deg: number): State {
  return { ...state, angleDeg: wrapTurnDeg(deg) + 0, view: rodriguesView(state.view) };
}

export function withV(state: State, v: Vec3): State | null {
  return hasDirection(v) ? { ...state, v: kept(v), view: rodriguesView(state.view) } : null;
}

/** u1 or u2 typed or dragged: null when it has no direction. The view shows u1 → u2. */
export function withU(state: State, which: 'u1' | 'u2', u: Vec3): State | null {
  return hasDirection(u) ? { ...state, [which]: kept(u), view: 'between' } : null;
}

export function withTwist(state: State, deg: number): State {
  return { ...state, twistDeg: wrapDeg(deg) + 0, view: 'between' };
}

/** The same rotation written (−n, −θ): the picture does not move. */
export function withOppositeAxis(state: State): State {
  return {
    ...state,
    axis: vec3.scale(state.axis, -1).map((x) => x + 0) as unknown as Vec3,
    angleDeg: -state.angleDeg + 0,
  };
}

/** θ ± 360°, whichever stays within [−360°, 360°]: the same rotation. */
export const otherTurnDeg = (deg: number): number => (deg > 0 ? deg - 360 : deg + 360);

export function withOtherTurn(state: State): State {
  return { ...state, angleDeg: otherTurnDeg(state.angleDeg) };
}

/** How far from exact the "nearly" presets are: u2 = ±u1 + ε p, p ⟂ u1. */
export const NEARLY = 1e-6;
export type BetweenPreset = 'equal' | 'opposite' | 'nearlyOpposite' | 'nearlyParallel';

/** The named cases of u1 → u2, built from the current u1 (unit): u2 = u1, −u1, or a hair away from them. */
export function withPreset(state: State, preset: BetweenPreset): State {
  const a = vec3.normalize(state.u1);
  const p = vec3.anyPerpendicular(a);
  const u2: Vec3 = {
    equal: a,
    opposite: vec3.scale(a, -1),
    nearlyOpposite: vec3.add(vec3.scale(a, -1), vec3.scale(p, NEARLY)),
    nearlyParallel: vec3.add(a, vec3.scale(p, NEARLY)),
  }[preset];
  return { ...state, u1: kept(a), u2: kept(u2), view: 'between' };
}

// ---- derive: everything shown, from the state alone ----

/** θ this near a multiple of 180° (degrees) is at it, as the slider's field shows it. */
export const SPECIAL_TOLERANCE_DEG = 1e-9;
/**
 * A given vector is said to be normalized unless its length reads 1 at the significant digits the page
 * shows it with (7): 1 + 4.9 × 10⁻⁷ reads 1.000000 and is unit, 1 − 6 × 10⁻⁸ reads 0.9999999 and is not.
 */
export const LENGTH_DIGITS = SIGNIFICANT.nearOne;
const readsOne = (length: number) => Number(length.toPrecision(LENGTH_DIGITS)) === 1;
/**
 * u1 and u2 are parallel (or opposite) when the angle between them as given is within this of 0 (or π),
 * in radians: decimals typed in proportion, (0.1, 0.2, 0.3) and (0.3, 0.6, 0.9), are about 10⁻¹⁶ apart in binary.
 */
export const ALIGNED_TOLERANCE_RAD = 1e-12;
/** Below this distance from 0 or 180° (radians), u1 and u2 are nearly parallel or nearly opposite. */
export const NEAR_RAD = 0.01;
const ARC_SAMPLES = 48;
const CIRCLE_SAMPLES = 96;
/** v is drawn at this length when its own length would be too small or too large to see. */
const DRAWN_LENGTH = 1.8;
/** The sphere on which u1 and u2 are drawn and dragged. */
export const SPHERE_RADIUS = 1.6;

export interface Normalized {
  /** The unit vector used. */
  readonly unit: Vec3;
  readonly length: number;
  /** Not unit to the URL's precision: the page says it normalized it. */
  readonly normalized: boolean;
}

function normalized(v: Vec3): Normalized {
  const length = vec3.length(v);
  return { unit: vec3.normalize(v), length, normalized: !readsOne(length) };
}

const matrixDiff = (a: Mat3, b: Mat3) => maxAbs(a.map((x, i) => x - b[i]!));
const vectorDiff = (a: Vec3, b: Vec3) => maxAbs(vec3.sub(a, b));

/**
 * How many significant digits an angle computed as `x` loses against `reference`: none while they
 * differ by no more than rounding (4 ε relative), else log10 of the relative difference over ε
 * (a double holds about 16 digits). At ordinary angles arccos loses none; near 0 or 180°, many.
 */
export function digitsLost(x: number, reference: number): number {
  const relative = reference === 0 ? Math.abs(x) : Math.abs(x - reference) / Math.abs(reference);
  if (!Number.isFinite(relative)) return 16;
  return relative <= 4 * Number.EPSILON ? 0 : Math.min(16, Math.round(Math.log10(relative / Number.EPSILON)));
}

/** v scaled by a power of two (exact) so that its largest component is about 1: no overflow, no rounding. */
const exactlyScaled = (v: Vec3): Vec3 => {
  const largest = Math.max(...v.map(Math.abs));
  return vec3.scale(v, 2 ** -Math.round(Math.log2(largest)));
};

export type BetweenCase = 'general' | 'equal' | 'opposite' | 'nearlyParallel' | 'nearlyOpposite';
/**
 * What ψ does to the angle φ of R = R(u2, ψ) R(n, θ): with n ⟂ u2, cos(φ/2) = cos(ψ/2) cos(θ/2). In general
 * ψ = 0 gives the smallest, φ = θ; with u1 = −u2 (θ = π) every ψ gives a half turn; with u1 = u2 (θ = 0), φ = |ψ|.
 */
export type TwistEffect = 'smallestAtZero' | 'allHalfTurns' | 'turnIsPsi';
const TWIST_EFFECT: Readonly<Record<BetweenCase, TwistEffect>> = {
  general: 'smallestAtZero',
  nearlyParallel: 'smallestAtZero',
  nearlyOpposite: 'smallestAtZero',
  equal: 'turnIsPsi',
  opposite: 'allHalfTurns',
};

export interface Between {
  readonly u1: Normalized;
  readonly u2: Normalized;
  /** u1 · u2 and u1 × u2 of the unit vectors: the slide's ingredients. */
  readonly dot: number;
  readonly cross: Vec3;
  readonly crossLength: number;
  /** The slide's n = u1×u2/‖u1×u2‖: null when u1×u2 = 0 (0/0). */
  readonly slideAxis: Vec3 | null;
  /**
   * θ three ways (radians): the slide's arccos(u1·u2), atan2(‖u1×u2‖, u1·u2), and the math module's (the reference).
   */
  readonly acosRad: number;
  readonly atan2Rad: number;
  /** The smallest rotation, as the app computes it (axisAngle.between): its axis and angle. */
  readonly axis: Vec3;
  readonly angleRad: number;
  /** Significant digits arccos loses against atan2 on u1, u2 as given (the reference), and its relative difference. */
  readonly acosLost: number;
  readonly acosRelative: number;
  /**
   * Parallel, opposite (within ALIGNED_TOLERANCE_RAD of the angle as given), nearly so (within NEAR_RAD), or neither.
   */
  readonly case: BetweenCase;
  readonly twistEffect: TwistEffect;
  /** The smallest rotation, then ψ about u2: `R = R(u2, ψ) R(n, θ)`, and its angle φ in [0, π] (radians). */
  readonly q: Quat;
  readonly turnRad: number;
  readonly R: Mat3;
  /** R u1: on u2 for every ψ, and how far from it. */
  readonly image: Vec3;
  readonly imageError: number;
  /**
   * The object's axis most perpendicular to u1 (0 = x′) and where R takes it: it spins with ψ (u1's own image does
   * not).
   */
  readonly frameAxis: { readonly index: 0 | 1 | 2; readonly image: Vec3 };
  /** The path of u1's tip under the smallest rotation (on the drawn sphere). */
  readonly arc: Vec3[];
  /** Opposite or nearly: the circle of axes perpendicular to u1 (unit), else null. */
  readonly axesCircle: Vec3[] | null;
}

/** The smallest rotation u1 → u2 and what is shown of it: a function of u1 and u2 only (ψ does not change it). */
const smallestRotation = memoLast((given1: Vec3, given2: Vec3) => {
  const u1 = normalized(given1),
    u2 = normalized(given2);
  const a = u1.unit,
    b = u2.unit;
  const dot = vec3.dot(a, b);
  const cross = vec3.cross(a, b);
  const crossLength = vec3.length(cross);
  const smallest = axisAngle.between(a, b);
  const acosRad = Math.acos(Math.max(-1, Math.min(1, dot)));
  // the reference: atan2 of the vectors as given, not normalized (it needs no unit length, and
  // normalizing rounds each component, which moves a θ of 10⁻⁶ in its 11th digit)
  const g1 = exactlyScaled(given1),
    g2 = exactlyScaled(given2);
  const atan2Rad = Math.atan2(vec3.length(vec3.cross(g1, g2)), vec3.dot(g1, g2));
  const ref = smallest.angle;
  // decided on the vectors as given (the reference), not on their rounded normalizations
  const kase: BetweenCase =
    atan2Rad <= ALIGNED_TOLERANCE_RAD
      ? 'equal'
      : Math.PI - atan2Rad <= ALIGNED_TOLERANCE_RAD
        ? 'opposite'
        : atan2Rad < NEAR_RAD
          ? 'nearlyParallel'
          : Math.PI - atan2Rad < NEAR_RAD
            ? 'nearlyOpposite'
            : 'general';
  const arc = Array.from({ length: ARC_SAMPLES + 1 }, (_, i) =>
    vec3.scale(axisAngle.rotate(a, smallest.axis, (i / ARC_SAMPLES) * smallest.angle), SPHERE_RADIUS),
  );
  let axesCircle: Vec3[] | null = null;
  if (kase === 'opposite' || kase === 'nearlyOpposite') {
    const e1 = vec3.anyPerpendicular(a),
      e2 = vec3.cross(a, e1);
    axesCircle = Array.from({ length: CIRCLE_SAMPLES + 1 }, (_, i) => {
      const phi = (2 * Math.PI * i) / CIRCLE_SAMPLES;
      return vec3.add(vec3.scale(e1, Math.cos(phi)), vec3.scale(e2, Math.sin(phi)));
    });
  }
  return {
    u1,
    u2,
    dot,
    cross,
    crossLength,
    slideAxis: crossLength > 0 ? vec3.scale(cross, 1 / crossLength) : null,
    acosRad,
    atan2Rad,
    axis: smallest.axis,
    angleRad: ref,
    acosLost: digitsLost(acosRad, atan2Rad),
    acosRelative: atan2Rad === 0 ? Math.abs(acosRad) : Math.abs(acosRad - atan2Rad) / atan2Rad,
    case: kase,
    twistEffect: TWIST_EFFECT[kase],
    arc,
    axesCircle,
  };
});

/** Then ψ about u2. */
function between(state: State): Between {
  const smallest = smallestRotation(state.u1, state.u2);
  const a = smallest.u1.unit,
    b = smallest.u2.unit;
  const q = quat.multiply(
    quat.fromAxisAngle(b, state.twistDeg * DEG),
    quat.fromAxisAngle(smallest.axis, smallest.angleRad),
  );
  const R = mat3.fromQuat(q);
  const image = quat.rotate(q, a);
  const index = [0, 1, 2].reduce((best, i) => (Math.abs(a[i]!) < Math.abs(a[best]!) ? i : best), 0) as 0 | 1 | 2;
  const turnRad = 2 * Math.atan2(vec3.length([q[0], q[1], q[2]]), Math.abs(q[3]));
  return {
    ...smallest,
    q,
    turnRad,
    R,
    image,
    imageError: vectorDiff(image, b),
    frameAxis: { index, image: [R[index]!, R[3 + index]!, R[6 + index]!] },
  };
}

export interface Derived {
  readonly n: Normalized;
  readonly angleRad: number;
  /** θ at a multiple of 360° (the identity: the axis means nothing) or at 180° + k·360° (a half turn: n ≡ −n). */
  readonly special: 'identity' | 'halfTurn' | null;
  readonly v: Vec3;
  readonly vDotN: number;
  readonly vPar: Vec3;
  readonly vPerp: Vec3;
  /** n × v, which is n × v⊥. */
  readonly nxv: Vec3;
  /** cos θ, sin θ, 1 − cos θ (as 2 sin²(θ/2), which keeps its digits at small θ). */
  readonly cos: number;
  readonly sin: number;
  readonly oneMinusCos: number;
  /** The formula's three terms: cos θ v, sin θ n×v, (1 − cos θ)(v·n) n. */
  readonly terms: readonly [Vec3, Vec3, Vec3];
  /** v′ by the math module (axisAngle.rotate), by the three terms added here, and as R v. */
  readonly vPrime: Vec3;
  readonly termsSum: Vec3;
  readonly Rv: Vec3;
  /** The derivation's turned part: v′⊥ = cos θ v⊥ + sin θ n×v⊥, and v′ = v∥ + v′⊥. */
  readonly vPrimePerp: Vec3;
  readonly K: Mat3;
  readonly nnT: Mat3;
  readonly K2: Mat3;
  /** R(n, θ) = cos θ I + sin θ K + (1 − cos θ) n nᵀ (mat3.fromAxisAngle), and I + sin θ K + (1 − cos θ) K². */
  readonly R: Mat3;
  readonly RfromK2: Mat3;
  /** max |K² − (n nᵀ − I)|, max |R − (I + sin θ K + (1 − cos θ) K²)|, max |R v − v′|. */
  readonly k2Error: number;
  readonly formsDiff: number;
  readonly rvDiff: number;
  /** The summary slide's mix, cos θ I + sin θ K + (1 − cos θ) K² = R − (1 − cos θ) I: its determinant. */
  readonly slideMixDet: number;
  /** (−n, −θ) and (n, θ ± 360°): how far their matrices are from R. */
  readonly oppositeDiff: number;
  readonly otherTurnDiff: number;
  /** The same rotation with θ in [0°, 180°]. */
  readonly canonical: { readonly axis: Vec3; readonly angleDeg: number };
  /** The circle swept by v's tip about the axis, and its arc from v to v′ (drawn coordinates). */
  readonly circle: Vec3[];
  readonly arc: Vec3[];
  /** The drawing's scale: 1, or what brings a very short or long v to a visible length. */
  readonly scale: number;
  /** The terms view, a diagram of the sum: drawn p ↦ (p − centre) × scale, centred on the view and filling it. */
  readonly termsDrawing: { readonly centre: Vec3; readonly scale: number };
  readonly between: Between;
}

/** How far from the centre the terms diagram reaches (drawn units): about the view's radius. */
const TERMS_RADIUS = 1.9;

/**
 * The polygon 0 → cos θ v → + sin θ n×v → + (1 − cos θ)(v·n) n = v′, centred on its corners' mean and scaled to
 * TERMS_RADIUS.
 */
function termsDrawing(terms: readonly [Vec3, Vec3, Vec3]): Derived['termsDrawing'] {
  const corners: Vec3[] = [[0, 0, 0]];
  for (const term of terms) corners.push(vec3.add(corners.at(-1)!, term));
  const centre = vec3.scale(corners.reduce(vec3.add), 1 / corners.length);
  const reach = Math.max(...corners.map((p) => vec3.length(vec3.sub(p, centre))));
  return { centre, scale: reach > 0 ? TERMS_RADIUS / reach : 1 };
}

/** θ (degrees) at 0 or 180° modulo 360°, to the field's precision. */
function specialAngle(deg: number): Derived['special'] {
  const r = ((deg % 360) + 360) % 360;
  if (Math.min(r, 360 - r) <= SPECIAL_TOLERANCE_DEG) return 'identity';
  if (Math.abs(r - 180) <= SPECIAL_TOLERANCE_DEG) return 'halfTurn';
  return null;
}

/** (n, θ) applied to v: a function of the axis, θ and v only (u1, u2, ψ do not change it). */
const rodrigues = memoLast((axis: Vec3, angleDeg: number, v: Vec3): Omit<Derived, 'between'> => {
  const n = normalized(axis);
  const u = n.unit;
  const theta = angleDeg * DEG;
  const cos = Math.cos(theta),
    sin = Math.sin(theta),
    half = Math.sin(theta / 2);
  const oneMinusCos = 2 * half * half;
  const vDotN = vec3.dot(v, u);
  const vPar = vec3.scale(u, vDotN);
  const vPerp = vec3.sub(v, vPar);
  const nxv = vec3.cross(u, v);
  const terms: [Vec3, Vec3, Vec3] = [vec3.scale(v, cos), vec3.scale(nxv, sin), vec3.scale(u, oneMinusCos * vDotN)];
  const termsSum = vec3.add(vec3.add(terms[0], terms[1]), terms[2]);
  const vPrime = axisAngle.rotate(v, u, theta);
  const K = mat3.skew(u);
  const nnT = mat3.outer(u);
  const I = mat3.identity();
  const K2 = mat3.multiply(K, K);
  const R = mat3.fromAxisAngle(u, theta);
  const RfromK2 = mat3.weightedSum([
    [1, I],
    [sin, K],
    [oneMinusCos, K2],
  ]);
  const Rv = mat3.transformVector(R, v);
  const canonical = axisAngle.fromMat3(R);
  const length = vec3.length(v);
  const scale = length < 0.8 || length > 2.4 ? DRAWN_LENGTH / length : 1;
  const drawn = (p: Vec3) => vec3.scale(p, scale);
  const sweep = (count: number, to: number) =>
    Array.from({ length: count + 1 }, (_, i) => drawn(axisAngle.rotate(v, u, (i / count) * to)));
  return {
    n,
    angleRad: theta,
    special: specialAngle(angleDeg),
    v,
    vDotN,
    vPar,
    vPerp,
    nxv,
    cos,
    sin,
    oneMinusCos,
    terms,
    vPrime,
    termsSum,
    Rv,
    vPrimePerp: vec3.add(vec3.scale(vPerp, cos), vec3.scale(nxv, sin)),
    K,
    nnT,
    K2,
    R,
    RfromK2,
    k2Error: matrixDiff(
      K2,
      mat3.weightedSum([
        [1, nnT],
        [-1, I],
      ]),
    ),
    formsDiff: matrixDiff(R, RfromK2),
    rvDiff: vectorDiff(Rv, vPrime),
    slideMixDet: mat3.determinant(
      mat3.weightedSum([
        [cos, I],
        [sin, K],
        [oneMinusCos, K2],
      ]),
    ),
    oppositeDiff: matrixDiff(mat3.fromAxisAngle(vec3.scale(u, -1), -theta), R),
    otherTurnDiff: matrixDiff(mat3.fromAxisAngle(u, otherTurnDeg(angleDeg) * DEG), R),
    canonical: { axis: canonical.axis, angleDeg: canonical.angle / DEG },
    circle: sweep(CIRCLE_SAMPLES, 2 * Math.PI),
    arc: sweep(ARC_SAMPLES, theta),
    scale,
    termsDrawing: termsDrawing(terms),
  };
});

/**
 * The page's conditional sentences and the predicates that decide them (fields of `derive(state)`), with
 * their tolerances: one place to audit them.
 */
export const CLAIMS = claims([
  {
    predicate: 'special',
    messages: ['axis-angle.identity', 'axis-angle.halfTurn', 'axis-angle.canonical', 'axis-angle.canonicalIdentity'],
    tolerance: `θ within ${SPECIAL_TOLERANCE_DEG}° of a multiple of 360° (identity) or of 180° + k·360° (half turn)`,
  },
  {
    predicate: 'n.normalized, between.u1.normalized, between.u2.normalized',
    messages: ['axis-angle.axisNormalized', 'axis-angle.uNormalized'],
    tolerance: `the length does not read 1 at the ${LENGTH_DIGITS} significant digits shown (|‖v‖ − 1| ≥ 5 × 10⁻⁷ above 1, 5 × 10⁻⁸ below)`,
  },
  {
    predicate: 'between.case',
    messages: [
      'axis-angle.caseEqual',
      'axis-angle.caseOpposite',
      'axis-angle.caseNearlyParallel',
      'axis-angle.caseNearlyOpposite',
    ],
    tolerance: `angle between u₁ and u₂ as given (atan2) within ${ALIGNED_TOLERANCE_RAD} rad of 0 or π: parallel, opposite; within ${NEAR_RAD} rad: nearly`,
  },
  {
    predicate: 'between.twistEffect',
    messages: ['axis-angle.twistWhy', 'axis-angle.twistWhyOpposite', 'axis-angle.twistWhyEqual'],
    tolerance: 'from between.case: opposite → every ψ a half turn; parallel → a turn of |ψ|; else ψ = 0 the smallest',
  },
  {
    predicate: 'between.acosLost',
    messages: ['axis-angle.digitsNone', 'axis-angle.digitsLost'],
    tolerance: 'arccos within 4 ε (relative) of atan2 on the vectors as given: no digit lost',
  },
]);

export function derive(state: State): Derived {
  return { ...rodrigues(state.axis, state.angleDeg, state.v), between: between(state) };
}
