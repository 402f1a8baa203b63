/**
 * The quaternions page: two quaternions q1, q2 as typed, in the lecture's order (x, y, z, w), of any
 * non-zero length (the page turns by q/‖q‖ and says so), and a vector v. Every number is kept as typed
 * or computed, and the URL writes it to the last bit, so a link opens exactly the page it was copied
 * from. Everything shown is derived here, purely; every conditional sentence is decided by a predicate
 * of CLAIMS (below), with its tolerance.
 */
import { DEG, mat3, quat, s3, vec3, type Mat3, type Quat, type Vec3 } from '../../math';
import { angleAboutDeg, axisOf } from '../../ui/quat-params';
import { ParamReader, urlNumbers } from '../../ui/url';
import type { Parsed } from '../../ui/page';
import { maxAbsDiff } from '../../ui/numeric';
import { claims } from '../../ui/claims';
import { memoLast } from '../../ui/memo';
import { SIGNIFICANT } from '../../i18n';

export interface State {
  readonly q1: Quat;
  readonly q2: Quat;
  readonly v: Vec3;
  /**
   * The unit axis each θ slider turns its quaternion about: the quaternion's own axis (its first
   * non-zero component positive), kept through θ = 0, where q has none. Not in the URL.
   */
  readonly axis1: Vec3;
  readonly axis2: Vec3;
  /** What the 3D view shows: the two products and v (the default), or S³ seen from −1 (`view=s3`). */
  readonly view: SceneView;
  /** The S³ view's scrub: the family q(θ) about n₁ at θ = 720° t (URL `t`, 0 to 1). */
  readonly t: number;
}

export const VIEWS = ['products', 's3'] as const;
export type SceneView = (typeof VIEWS)[number];
/** The family's whole range: two turns, the double cover. */
export const FAMILY_TURN_DEG = 720;

export type Which = 1 | 2;

/** The largest component (or coordinate of v) a URL or a field takes. */
export const COMPONENT_LIMIT = 1e6;
/**
 * ‖q‖ is said to be 1 when it reads 1 at the significant digits the page shows it with (7): 1 + 4.9 × 10⁻⁷
 * reads 1.000000, 1 − 6 × 10⁻⁸ reads 0.9999999. A unit quaternion typed with 7 digits, (0, 0, 0.7071068, 0.7071068), is
 * unit.
 */
export const NORM_DIGITS = SIGNIFICANT.nearOne;
const readsOne = (norm: number) => Number(norm.toPrecision(NORM_DIGITS)) === 1;

/** The values as their URL gives them back (−0 is 0): a state and its link are one state. */
const asInUrl = <T extends readonly number[]>(values: T): T => values.map((x) => x + 0) as unknown as T;

// 90° about z, then 90° about x: q1 q2 = (½, ½, ½, ½) and q2 q1 = (½, −½, ½, ½), two 120° turns about different axes
const DEFAULT_Q1: Quat = asInUrl(quat.fromAxisAngle([0, 0, 1], 90 * DEG));
const DEFAULT_Q2: Quat = asInUrl(quat.fromAxisAngle([1, 0, 0], 90 * DEG));
export const DEFAULT_STATE: State = {
  q1: DEFAULT_Q1,
  q2: DEFAULT_Q2,
  v: [1, 0, 0.5],
  axis1: axisOf(DEFAULT_Q1, [0, 0, 1]),
  axis2: axisOf(DEFAULT_Q2, [0, 0, 1]),
  view: 'products',
  t: 0.25, // θ = 180°: a half turn, on the sphere
};

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const quaternion = (name: string, fallback: Quat): Quat => {
    const q = asInUrl(read.numbers(name, 4, fallback, -COMPONENT_LIMIT, COMPONENT_LIMIT) as unknown as Quat);
    if (quat.norm(q) > 0) return q;
    read.ignored.push({ name, reason: { key: 'quaternions.reasonZero' } });
    return fallback;
  };
  const q1 = quaternion('q1', DEFAULT_STATE.q1);
  const q2 = quaternion('q2', DEFAULT_STATE.q2);
  const v = asInUrl(read.numbers('v', 3, DEFAULT_STATE.v, -COMPONENT_LIMIT, COMPONENT_LIMIT) as unknown as Vec3);
  const view = read.oneOf('view', VIEWS, DEFAULT_STATE.view);
  const [t] = read.numbers('t', 1, [DEFAULT_STATE.t], 0, 1);
  return {
    state: {
      q1,
      q2,
      v,
      axis1: axisOf(q1, DEFAULT_STATE.axis1),
      axis2: axisOf(q2, DEFAULT_STATE.axis2),
      view,
      t: t! + 0,
    },
    ignored: read.ignored,
  };
}

export function serialize(state: State): URLSearchParams {
  const p = new URLSearchParams();
  p.set('q1', urlNumbers(state.q1));
  p.set('q2', urlNumbers(state.q2));
  p.set('v', urlNumbers(state.v));
  if (state.view !== DEFAULT_STATE.view) p.set('view', state.view);
  if (state.t !== DEFAULT_STATE.t) p.set('t', urlNumbers([state.t]));
  return p;
}

/** A set-state message keeps what it does not name (q2 alone leaves q1, its axis and v as they are). */
export function applyNamed(current: State, next: State, named: ReadonlySet<string>): State {
  return {
    q1: named.has('q1') ? next.q1 : current.q1,
    axis1: named.has('q1') ? next.axis1 : current.axis1,
    q2: named.has('q2') ? next.q2 : current.q2,
    axis2: named.has('q2') ? next.axis2 : current.axis2,
    v: named.has('v') ? next.v : current.v,
    view: named.has('view') ? next.view : current.view,
    t: named.has('t') ? next.t : current.t,
  };
}

/** Why typed numbers are refused: the zero quaternion is no rotation; past COMPONENT_LIMIT no URL takes them. */
export type Refusal = 'zero' | 'tooLarge';

const tooLarge = (values: readonly number[]) => values.some((x) => Math.abs(x) > COMPONENT_LIMIT);

/** A typed quaternion, kept as typed with its own axis; or why not. */
export function withQuat(state: State, which: Which, typed: Quat): State | Refusal {
  if (tooLarge(typed)) return 'tooLarge';
  const q = asInUrl(typed);
  if (!(quat.norm(q) > 0)) return 'zero';
  return which === 1
    ? { ...state, q1: q, axis1: axisOf(q, state.axis1) }
    : { ...state, q2: q, axis2: axisOf(q, state.axis2) };
}

/**
 * One of the two products' bodies turned by `turn` (a unit quaternion, in the world: the ArcBall's step)
 * with q₂ kept: the body dragged follows the pointer, and q₁ takes the turn, as seen through the product.
 * q₁q₂ → turn q₁q₂ needs q₁ ← turn q₁; q₂q₁ → turn q₂q₁ needs q₁ ← q₂⁻¹ turn q₂ q₁ (the same turn,
 * conjugated by q₂): the other body then turns otherwise. q₁'s norm is kept.
 */
export function withProductTurned(state: State, product: 'q1q2' | 'q2q1', turn: Quat): State {
  const u2 = quat.normalize(state.q2);
  const applied = product === 'q1q2' ? turn : quat.multiply(quat.multiply(quat.conjugate(u2), turn), u2);
  const next = withQuat(state, 1, quat.multiply(applied, state.q1));
  return typeof next === 'string' ? state : next;
}

/** Below this, a component of a unit quaternion from sin and cos is their rounding (cos 90° = 6 × 10⁻¹⁷): 0. */
const NOISE = 1e-15;

/** A θ slider: the unit quaternion of θ about the slider's axis (180° is exactly (n, 0)). */
export function withAngle(state: State, which: Which, deg: number): State {
  const q = asInUrl(
    quat
      .fromAxisAngle(which === 1 ? state.axis1 : state.axis2, deg * DEG)
      .map((x) => (Math.abs(x) < NOISE ? 0 : x)) as unknown as Quat,
  );
  return which === 1 ? { ...state, q1: q } : { ...state, q2: q };
}

/** q1 → −q1 (exactly); the axis stays, θ1 moves by 360°. */
export function negate1(state: State): State {
  return { ...state, q1: state.q1.map((x) => -x + 0) as unknown as Quat };
}

export function withVector(state: State, typed: Vec3): State | Refusal {
  return tooLarge(typed) ? 'tooLarge' : { ...state, v: asInUrl(typed) };
}

// ---- the algebra of 1, i, j, k ----

export const UNITS = ['1', 'i', 'j', 'k'] as const;
export type Unit = (typeof UNITS)[number];
const BASIS: Readonly<Record<Unit, Quat>> = { 1: [0, 0, 0, 1], i: [1, 0, 0, 0], j: [0, 1, 0, 0], k: [0, 0, 1, 0] };
const COMPONENT_UNITS: readonly Unit[] = ['i', 'j', 'k', '1']; // (x, y, z, w)

/** The product a b of two of 1, i, j, k, computed by quat.multiply: ± one of them. */
export function unitProduct(a: Unit, b: Unit): { readonly sign: 1 | -1; readonly unit: Unit } {
  const p = quat.multiply(BASIS[a], BASIS[b]);
  const at = p.findIndex((x) => x !== 0);
  return { sign: p[at]! > 0 ? 1 : -1, unit: COMPONENT_UNITS[at]! };
}

// ---- quaternion → matrix → quaternion ----

/**
 * The component quat.fromMat3 takes its square root for: the largest of 4w² = 1 + tr, 4x² = 1 + M_xx − M_yy − M_zz,
 * 4y², 4z² (ties as it breaks them), so that it never divides by a small number.
 */
function appBranch(m: Mat3): 'w' | 'x' | 'y' | 'z' {
  const xx = m[0]!,
    yy = m[4]!,
    zz = m[8]!;
  const w4 = xx + yy + zz,
    x4 = xx - yy - zz,
    y4 = yy - xx - zz,
    z4 = zz - xx - yy;
  if (w4 >= x4 && w4 >= y4 && w4 >= z4) return 'w';
  if (x4 >= y4 && x4 >= z4) return 'x';
  return y4 >= z4 ? 'y' : 'z';
}

/** The largest component difference of two quaternions as rotations (q ≡ −q); NaN when either has one. */
function rotationError(a: Quat, b: Quat): number {
  const diff = (sign: number) => Math.max(...a.map((x, i) => Math.abs(x - sign * b[i]!)));
  return Math.min(diff(1), diff(-1));
}

/** A double's relative rounding, 2⁻⁵³: an error of 10ᵏ times this has lost about k of the 16 digits. */
const ROUNDING = Number.EPSILON / 2;

/**
 * About how many of the 16 significant digits an error of a unit-sized result has lost (all 16 when it is not a
 * number).
 */
export function digitsLost(error: number): number {
  if (!Number.isFinite(error)) return 16;
  return error <= ROUNDING ? 0 : Math.min(16, Math.round(Math.log10(error / ROUNDING)));
}

// ---- the claims: every conditional sentence, decided here by a named predicate ----

/**
 * s₁ × s₂ = 0 (q₁q₂ = q₂q₁) when ‖s₁ × s₂‖ ≤ this × ‖s₁‖ ‖s₂‖: normalizing q rounds each component by
 * 2⁻⁵³ (relative), so parallel vector parts typed as decimals, (0.1, 0.2, 0.3) and (0.3, 0.6, 0.9), cross to about
 * 10⁻¹⁶.
 */
export const COMMUTE_TOLERANCE = 1e-12;
/**
 * …or when q₁q₂ − q₂q₁ = 2 (s₁ × s₂, 0) is at most this: unit products that close are equal to their own rounding (a
 * few 2⁻⁵³).
 */
export const PRODUCT_ROUNDING = 1e-15;
/** q₁q₂ = −q₂q₁ when ‖q₁q₂ + q₂q₁‖ ≤ this (unit quaternions: relative to their size, 1). */
export const ANTICOMMUTE_TOLERANCE = 1e-12;
/** R₂R₁ v is v's image by R₁R₂ when they differ by at most this × ‖v‖. */
export const SAME_VECTOR_TOLERANCE = 1e-12;

/**
 * R₂R₁ v = R₁R₂ v within SAME_VECTOR_TOLERANCE ‖v‖; and, when the orders differ, far closer than the orders
 * themselves differ (≤ ON_LINE_FRACTION of it): a near-commuting pair (R₁R₂ − R₂R₁ of 10⁻¹²) moves every v by
 * about that much, so only a v on the line both orders agree on is the same vector there.
 */
export function sameVector(distance: number, vLength: number, order: Order, orderDifference: number): boolean {
  return (
    distance <= SAME_VECTOR_TOLERANCE * vLength &&
    (order !== 'neither' || distance <= ON_LINE_FRACTION * orderDifference * vLength)
  );
}
/** See sameVector. */
export const ON_LINE_FRACTION = 1e-3;

/** How the two orders compare: q₁q₂ = q₂q₁, q₁q₂ = −q₂q₁ (another quaternion, the same rotation), or neither. */
export type Order = 'commute' | 'antiCommute' | 'neither';
/** R₂(R₁ v) against R₁(R₂ v): v = 0 (unchanged by any rotation), the same vector, or another one. */
export type VectorOrder = 'zero' | 'same' | 'other';
/**
 * The trace shortcut: a quaternion, or none, because 1 + trace < 0 (its root is not real) or r = 0 (it divides by 0).
 */
export type Shortcut = 'result' | 'negativeRoot' | 'divideByZero';
/** Digits an error has lost: none, some (a count), or all 16 (not a number, or no digit left). */
export interface Lost {
  readonly kind: 'none' | 'some' | 'all';
  readonly count: number;
}

/** The order of two unit quaternions, from their vector parts and from q₁q₂ + q₂q₁ = 2 (s₁w₂ + s₂w₁, w₁w₂ − s₁·s₂). */
function order(u1: Quat, u2: Quat): Order {
  const s1: Vec3 = [u1[0], u1[1], u1[2]],
    s2: Vec3 = [u2[0], u2[1], u2[2]];
  const cross = vec3.length(vec3.cross(s1, s2));
  if (cross <= COMMUTE_TOLERANCE * vec3.length(s1) * vec3.length(s2) || 2 * cross <= PRODUCT_ROUNDING) return 'commute';
  const p12 = quat.multiply(u1, u2),
    p21 = quat.multiply(u2, u1);
  return quat.norm([p12[0] + p21[0], p12[1] + p21[1], p12[2] + p21[2], p12[3] + p21[3]]) <= ANTICOMMUTE_TOLERANCE
    ? 'antiCommute'
    : 'neither';
}

function lost(error: number): Lost {
  const count = digitsLost(error);
  return { kind: count === 0 ? 'none' : count === 16 ? 'all' : 'some', count };
}

// the S³ view's (issue 25)
/** q₁ is a half turn (its point on the unit sphere) when |w₁| is at most this: 180° slid gives w = 0 exactly. */
export const HALF_TURN_TOLERANCE = 1e-12;
/** q(θ) is ±1 (the object back) when ‖s(θ)‖ is at most this: sin 360° is 2.4 × 10⁻¹⁶ in doubles. */
export const FAMILY_TOLERANCE = 1e-12;
/** The S³ view's points and lines are drawn within this radius (a point past it is named, not drawn). */
export const S3_RADIUS = 3;

/**
 * The page's conditional sentences and the predicates that decide them (fields of `derive(state).claims`,
 * `unit1`/`unit2`, and unitProduct for the table), with their tolerances: one place to audit them.
 */
export const CLAIMS = claims([
  {
    predicate: 'claims.order',
    messages: [
      'quaternions.product',
      'quaternions.productCommute',
      'quaternions.productAntiCommute',
      'quaternions.commute',
      'quaternions.antiCommute',
    ],
    tolerance: `commute: ‖s₁ × s₂‖ ≤ ${COMMUTE_TOLERANCE} ‖s₁‖ ‖s₂‖ or ‖q₁q₂ − q₂q₁‖ ≤ ${PRODUCT_ROUNDING}; anti-commute: ‖q₁q₂ + q₂q₁‖ ≤ ${ANTICOMMUTE_TOLERANCE} (unit q₁, q₂)`,
  },
  {
    predicate: 'claims.vector (with claims.order)',
    messages: [
      'quaternions.stepOther',
      'quaternions.stepOtherSameV',
      'quaternions.stepOtherZero',
      'quaternions.stepOtherCommute',
    ],
    tolerance: `v = 0 exactly; same: ‖R₂R₁v − R₁R₂v‖ ≤ ${SAME_VECTOR_TOLERANCE} ‖v‖ and, when q₁q₂ ≠ ±q₂q₁, ≤ ${ON_LINE_FRACTION} × max |R₁R₂ − R₂R₁| ‖v‖`,
  },
  {
    predicate: 'unit1, unit2',
    messages: [
      'quaternions.nonUnit',
      'quaternions.nonUnitMore',
      'quaternions.inverse',
      'quaternions.inverseUnit',
      'quaternions.unitTyped',
      'quaternions.unitExample',
    ],
    tolerance: `‖q‖ reads 1 at the ${NORM_DIGITS} significant digits shown (|‖q‖ − 1| < 5 × 10⁻⁷ above 1, 5 × 10⁻⁸ below)`,
  },
  {
    predicate: 'claims.shortcut',
    messages: ['quaternions.shortcutResult', 'quaternions.shortcutNegative', 'quaternions.shortcutZero'],
    tolerance: 'exact: 1 + trace < 0, r = 0, else a result',
  },
  {
    predicate: 'claims.shortcutLost, claims.appLost',
    messages: ['quaternions.lostNone', 'quaternions.lostDigits', 'quaternions.lostAll'],
    tolerance: 'error ≤ 2⁻⁵³: none; log₁₀(error / 2⁻⁵³) rounded, 16 (or not a number): all',
  },
  {
    predicate: 'unitProduct',
    messages: ['quaternions.pickedOne', 'quaternions.pickedSquare', 'quaternions.pickedSwap'],
    tolerance: 'exact: products of 1, i, j, k',
  },
  {
    predicate: 's3.place',
    messages: [
      'quaternions.s3Identity',
      'quaternions.s3IdentityRounding',
      'quaternions.s3MinusOne',
      'quaternions.s3MinusOneRounding',
      'quaternions.s3HalfTurn',
      'quaternions.s3Inside',
      'quaternions.s3Outside',
    ],
    tolerance: `from s3.image, s3.minusImage; half turn: |w₁| ≤ ${HALF_TURN_TOLERANCE} (q₁/‖q₁‖)`,
  },
  {
    predicate: 's3.image, s3.minusImage',
    messages: [
      'quaternions.s3Point',
      'quaternions.s3NoImage',
      'quaternions.s3NoImageRounding',
      'quaternions.s3MinusPoint',
      'quaternions.s3MinusOrigin',
      'quaternions.s3MinusDirect',
      'quaternions.s3MinusNoImage',
      'quaternions.s3MinusNoImageRounding',
      'quaternions.s3Distance',
      'quaternions.s3DistanceNone',
    ],
    tolerance: 'exact: no image when 1 + w = 0 in doubles; −1 exactly when s = 0 too, else −1 to rounding',
  },
  {
    predicate: 'family.phase',
    messages: [
      'quaternions.familyStart',
      'quaternions.familyFirst',
      'quaternions.familyObjectBack',
      'quaternions.familySecond',
      'quaternions.familyBothBack',
    ],
    tolerance: `back (R = I): ‖s(θ)‖ ≤ ${FAMILY_TOLERANCE}, the point back when w(θ) > 0 too; the second turn: θ > 360° exactly`,
  },
  {
    predicate: 'family.p',
    messages: ['quaternions.familyValues', 'quaternions.familyValuesNone'],
    tolerance: 'exact: no image when 1 + w(θ) = 0 in doubles',
  },
  {
    predicate: 'S3_RADIUS (s3.pLength, s3.pMinusLength)',
    messages: ['quaternions.s3OffPicture'],
    tolerance: `exact: |p| > ${S3_RADIUS}`,
  },
]);

// ---- derive: everything shown ----

export interface VectorForm {
  /** s1 w2 + s2 w1, the same in both orders. */
  readonly symmetric: Vec3;
  /** s1 × s2 (for q1 q2) or s2 × s1 (for q2 q1). */
  readonly cross: Vec3;
  /** w1 w2 − s1·s2, the same in both orders. */
  readonly scalar: number;
}

export interface Derived {
  /** q1/‖q1‖ and q2/‖q2‖: the rotations the page turns by. */
  readonly u1: Quat;
  readonly u2: Quat;
  readonly norm1: number;
  readonly norm2: number;
  readonly unit1: boolean;
  readonly unit2: boolean;
  /** The sliders’ θ (degrees, [−360°, 360°]) about the state's axes. */
  readonly angle1Deg: number;
  readonly angle2Deg: number;
  /** Of q1 as typed: q1*, ‖q1‖, q1⁻¹ = q1* / ‖q1‖² and q1 q1⁻¹ (= 1). */
  readonly algebra: { readonly conjugate: Quat; readonly inverse: Quat; readonly identity: Quat };
  readonly product: {
    readonly p12: Quat;
    readonly p21: Quat;
    /**
     * The lecture's component form of q1 q2: per component its four products, as the lecture adds and subtracts them.
     */
    readonly terms12: readonly (readonly [number, number, number, number])[];
    readonly vector12: VectorForm;
    readonly vector21: VectorForm;
    /** q1 q2 − q2 q1, and 2 (s1 × s2, 0). */
    readonly difference: Quat;
    readonly twiceCross: Quat;
  };
  readonly composition: {
    readonly R2v: Vec3;
    /** R1 (R2 v), and (q1 q2) v (q1 q2)*. */
    readonly R1R2v: Vec3;
    readonly p12v: Vec3;
    /** R2 (R1 v): the other order. */
    readonly R2R1v: Vec3;
    /** max |R(q1 q2) − R1 R2|, and how far R1 R2 is from R2 R1. */
    readonly matrixError: number;
    readonly orderDifference: number;
  };
  /** v turned by q1, the lecture's way: q_v = (v, 0), q q_v, (q q_v) q*; its vector form; R v. */
  readonly rotation: {
    readonly qv: Quat;
    readonly left: Quat;
    readonly result: Quat;
    readonly vPrime: Vec3;
    readonly scaled: Vec3;
    readonly along: Vec3;
    readonly turned: Vec3;
    readonly lecture: Vec3;
    readonly matrix: Vec3;
    /** The largest difference between the three ways. */
    readonly agreement: number;
  };
  readonly negation: {
    readonly minus: Quat;
    /** max |R(−q1) − R(q1)| (0: each entry is a product of two components, or 1 minus one). */
    readonly sameR: number;
    /** θ1 of −q1 about the same axis (θ1 ∓ 360°). */
    readonly angleDeg: number;
    readonly minusR: Mat3;
    readonly minusRDeterminant: number;
  };
  /** q v q* with a non-unit q: q1 as typed, or 2 q1 when q1 is unit; it scales v by ‖q‖². */
  readonly scaling: {
    readonly q: Quat;
    readonly typed: boolean;
    readonly normSquared: number;
    readonly result: Vec3;
    readonly rotated: Vec3;
  };
  readonly matrix: {
    readonly R: Mat3;
    readonly trace: number;
    readonly r: number;
    readonly shortcut: Quat;
    readonly app: Quat;
    readonly branch: 'w' | 'x' | 'y' | 'z';
    /** The rotation itself, w ≥ 0, and how far each result is from it. */
    readonly exact: Quat;
    readonly shortcutError: number;
    readonly appError: number;
  };
  /** The predicates of CLAIMS. */
  readonly claims: {
    readonly order: Order;
    readonly vector: VectorOrder;
    /** ‖R₂R₁ v − R₁R₂ v‖. */
    readonly vectorDistance: number;
    readonly shortcut: Shortcut;
    readonly shortcutLost: Lost;
    readonly appLost: Lost;
  };
  /**
   * The scene: the two products' bodies, v and v′, and the short arc from v to v′ about ±n1; v and v′
   * are drawn `drawnScale` times their length (1 when it is already between DRAWN_MIN and DRAWN_MAX).
   */
  readonly scene: { readonly arc: readonly Vec3[]; readonly drawnScale: number };
  /** q1 and −q1 in the S³ view. */
  readonly s3: S3Facts;
  /** The family q(θ) about n₁ at the state's t. */
  readonly family: Family;
}

/** v and v′ are drawn between these lengths (their labels say their real coordinates). */
const DRAWN_MIN = 0.6,
  DRAWN_MAX = 1.5;

const ARC_SAMPLES = 48;
const IDENTITY: Quat = [0, 0, 0, 1];
const pure = (v: Vec3): Quat => [v[0], v[1], v[2], 0];
const vectorPart = (q: Quat): Vec3 => [q[0], q[1], q[2]];
const scaleQuat = (q: Quat, k: number): Quat => [q[0] * k, q[1] * k, q[2] * k, q[3] * k];
const sandwich = (q: Quat, v: Vec3): Vec3 => vectorPart(quat.multiply(quat.multiply(q, pure(v)), quat.conjugate(q)));

function vectorForm(a: Quat, b: Quat): VectorForm {
  const sa = vectorPart(a),
    sb = vectorPart(b);
  return {
    symmetric: vec3.add(vec3.scale(sa, b[3]), vec3.scale(sb, a[3])),
    cross: vec3.cross(sa, sb),
    scalar: a[3] * b[3] - vec3.dot(sa, sb),
  };
}

/** The product both ways, term by term and in vector form. */
function deriveProduct(u1: Quat, u2: Quat): Derived['product'] {
  const [x1, y1, z1, w1] = u1,
    [x2, y2, z2, w2] = u2;
  const p12 = quat.multiply(u1, u2),
    p21 = quat.multiply(u2, u1);
  const twice = vec3.scale(vec3.cross(vectorPart(u1), vectorPart(u2)), 2);
  return {
    p12,
    p21,
    terms12: [
      [x1 * w2, w1 * x2, y1 * z2, z1 * y2],
      [y1 * w2, w1 * y2, z1 * x2, x1 * z2],
      [z1 * w2, w1 * z2, x1 * y2, y1 * x2],
      [w1 * w2, x1 * x2, y1 * y2, z1 * z2],
    ],
    vector12: vectorForm(u1, u2),
    vector21: vectorForm(u2, u1),
    difference: [p12[0] - p21[0], p12[1] - p21[1], p12[2] - p21[2], p12[3] - p21[3]],
    twiceCross: pure(twice),
  };
}

/** q v q* step by step, the lecture's three terms, and the matrix. */
function deriveRotation(u1: Quat, v: Vec3): Derived['rotation'] {
  const w1 = u1[3];
  const s1 = vectorPart(u1);
  const qv = pure(v);
  const left = quat.multiply(u1, qv);
  const result = quat.multiply(left, quat.conjugate(u1));
  const scaled = vec3.scale(v, w1 * w1 - vec3.dot(s1, s1));
  const along = vec3.scale(s1, 2 * vec3.dot(s1, v));
  const turned = vec3.scale(vec3.cross(s1, v), 2 * w1);
  const lecture = vec3.add(vec3.add(scaled, along), turned);
  const matrix = mat3.transformVector(mat3.fromQuat(u1), v);
  const vPrime = vectorPart(result);
  return {
    qv,
    left,
    result,
    vPrime,
    scaled,
    along,
    turned,
    lecture,
    matrix,
    agreement: Math.max(maxAbsDiff(vPrime, lecture), maxAbsDiff(vPrime, matrix), maxAbsDiff(lecture, matrix)),
  };
}

/** The matrix of u1, and back by the shortcut and by the app's branch. */
function deriveMatrix(u1: Quat): Derived['matrix'] {
  const R1 = mat3.fromQuat(u1);
  const shortcut = quat.fromMat3Shortcut(R1);
  const app = quat.fromMat3(R1);
  const exact = quat.canonical(u1);
  return {
    R: R1,
    trace: shortcut.trace,
    r: shortcut.r,
    shortcut: shortcut.q,
    app,
    branch: appBranch(R1),
    exact,
    shortcutError: rotationError(shortcut.q, exact),
    appError: rotationError(app, exact),
  };
}

/** −q1 and −R(q1). */
function deriveNegation(u1: Quat, axis1: Vec3): Derived['negation'] {
  const R1 = mat3.fromQuat(u1);
  const minus = quat.negate(u1);
  const minusR = mat3.fromRows(mat3.toRows(R1).map((row) => row.map((x) => -x)));
  return {
    minus,
    sameR: maxAbsDiff(mat3.fromQuat(minus), R1),
    angleDeg: angleAboutDeg(minus, axis1),
    minusR,
    minusRDeterminant: mat3.determinant(minusR),
  };
}

/** The composition R1 ∘ R2 by vectors and by matrices, and the order the factors come in. */
function deriveComposition(u1: Quat, u2: Quat, p12: Quat, v: Vec3) {
  const R1 = mat3.fromQuat(u1),
    R2 = mat3.fromQuat(u2);
  const R1R2 = mat3.multiply(R1, R2);
  const R2v = quat.rotate(u2, v);
  const R1R2v = quat.rotate(u1, R2v),
    R2R1v = quat.rotate(u2, quat.rotate(u1, v));
  const composition: Derived['composition'] = {
    R2v,
    R1R2v,
    p12v: sandwich(p12, v),
    R2R1v,
    matrixError: maxAbsDiff(mat3.fromQuat(p12), R1R2),
    orderDifference: maxAbsDiff(R1R2, mat3.multiply(R2, R1)),
  };
  return { composition, vectorDistance: vec3.length(vec3.sub(R2R1v, R1R2v)) };
}

/** The predicates of CLAIMS. */
function deriveClaims(
  u1: Quat,
  u2: Quat,
  v: Vec3,
  { composition, vectorDistance }: ReturnType<typeof deriveComposition>,
  m: Derived['matrix'],
): Derived['claims'] {
  const orderOfFactors = order(u1, u2);
  return {
    order: orderOfFactors,
    vector: v.every((x) => x === 0)
      ? 'zero'
      : sameVector(vectorDistance, vec3.length(v), orderOfFactors, composition.orderDifference)
        ? 'same'
        : 'other',
    vectorDistance,
    shortcut: 1 + m.trace < 0 ? 'negativeRoot' : m.r === 0 ? 'divideByZero' : 'result',
    shortcutLost: lost(m.shortcutError),
    appLost: lost(m.appError),
  };
}

export function derive(state: State): Derived {
  const u1 = quat.normalize(state.q1),
    u2 = quat.normalize(state.q2);
  const norm1 = quat.norm(state.q1),
    norm2 = quat.norm(state.q2);
  const v = state.v;
  const product = deriveProduct(u1, u2);
  const rotation = deriveRotation(u1, v);
  const matrix = deriveMatrix(u1);
  const composed = deriveComposition(u1, u2, product.p12, v);
  const unit1 = readsOne(norm1);
  const scalingQ = unit1 ? scaleQuat(u1, 2) : state.q1;
  const vLength = vec3.length(v);
  // the short way from v to v′ (angle ≤ 180°): a picture of the rotation, the same for q1 and −q1
  const arc = Array.from({ length: ARC_SAMPLES + 1 }, (_, i) =>
    quat.rotate(quat.slerp(IDENTITY, matrix.exact, i / ARC_SAMPLES), v),
  );
  return {
    u1,
    u2,
    norm1,
    norm2,
    unit1,
    unit2: readsOne(norm2),
    angle1Deg: angleAboutDeg(u1, state.axis1),
    angle2Deg: angleAboutDeg(u2, state.axis2),
    algebra: {
      conjugate: quat.conjugate(state.q1),
      inverse: scaleQuat(quat.conjugate(u1), 1 / norm1), // q*/‖q‖², as (q/‖q‖)*/‖q‖: no overflow of ‖q‖²
      identity: quat.multiply(state.q1, scaleQuat(quat.conjugate(u1), 1 / norm1)),
    },
    product,
    composition: composed.composition,
    rotation,
    negation: deriveNegation(u1, state.axis1),
    scaling: {
      q: scalingQ,
      typed: !unit1,
      normSquared: quat.dot(scalingQ, scalingQ),
      result: sandwich(scalingQ, v),
      rotated: rotation.vPrime,
    },
    matrix,
    claims: deriveClaims(u1, u2, v, composed, matrix),
    scene: { arc, drawnScale: vLength === 0 ? 1 : Math.min(DRAWN_MAX, Math.max(DRAWN_MIN, vLength)) / vLength },
    s3: s3Of(u1, state.axis1),
    family: familyOf(state.axis1, state.t),
  };
}

// ---- the S³ view (issue 25): q1, −q1 and the family q(θ) by the stereographic projection from −1 ----

const FAMILY_SAMPLES = 192;

/**
 * Where q₁'s point is: the origin (q₁ = 1), 1 to rounding (−q₁ has no image though q₁'s vector part is not 0), no
 * image (q₁ = −1 exactly, or −1 to rounding), on the unit sphere (a half turn), inside, outside.
 */
export type S3Place =
  'identity' | 'identityRounding' | 'minusOne' | 'minusOneRounding' | 'halfTurn' | 'inside' | 'outside';

/**
 * A quaternion's image: a point, none at q = −1 exactly, or none at −1 to rounding (1 + w = 0 in floating point while
 * the vector part is not 0: |s| is below w's rounding, as for (10⁻³⁰⁰, 0, 0, −1)).
 */
export type S3Image = 'point' | 'minusOne' | 'minusOneRounding';

export interface S3Facts {
  /** p(q₁) and p(−q₁) (null at −1), and their lengths. */
  readonly p: Vec3 | null;
  readonly pMinus: Vec3 | null;
  readonly pLength: number | null;
  readonly pMinusLength: number | null;
  /** Which of q₁ and −q₁ have an image (the card says which, and which formula gives the other). */
  readonly image: S3Image;
  readonly minusImage: S3Image;
  /** θ₁ about n₁ (degrees, as the θ slider) and tan(θ₁/4): p(q₁) = tan(θ₁/4) n₁ (no value when q₁ has no image). */
  readonly thetaDeg: number;
  readonly tanQuarter: number;
  readonly place: S3Place;
}

/** `project` returns null exactly when 1 + w = 0 in doubles: −1 itself, or −1 to rounding when s ≠ 0. */
function imageOf(q: Quat, p: Vec3 | null): S3Image {
  if (p !== null) return 'point';
  return q[0] === 0 && q[1] === 0 && q[2] === 0 ? 'minusOne' : 'minusOneRounding';
}

function placeOf(u: Quat, image: S3Image, minusImage: S3Image): S3Place {
  if (image !== 'point') return image;
  if (minusImage === 'minusOne') return 'identity';
  if (minusImage === 'minusOneRounding') return 'identityRounding';
  if (Math.abs(u[3]) <= HALF_TURN_TOLERANCE) return 'halfTurn';
  return u[3] > 0 ? 'inside' : 'outside';
}

const s3Of = memoLast((u1: Quat, axis1: Vec3): S3Facts => {
  const minusU1 = quat.negate(u1);
  const p = s3.project(u1),
    pMinus = s3.project(minusU1);
  const image = imageOf(u1, p),
    minusImage = imageOf(minusU1, pMinus);
  const thetaDeg = angleAboutDeg(u1, axis1);
  return {
    p,
    pMinus,
    pLength: p && vec3.length(p),
    pMinusLength: pMinus && vec3.length(pMinus),
    image,
    minusImage,
    thetaDeg,
    tanQuarter: Math.tan((thetaDeg * DEG) / 4),
    place: placeOf(u1, image, minusImage),
  };
});

/** Along the family: θ = 0 (q = 1), the first turn, 360° (q = −1: the object back, not the point), the second, 720°. */
export type FamilyPhase = 'start' | 'first' | 'objectBack' | 'second' | 'bothBack';

export interface Family {
  readonly thetaDeg: number;
  readonly q: Quat;
  /** p(q(θ)) = tan(θ/4) n₁; null at q = −1. */
  readonly p: Vec3 | null;
  readonly pLength: number | null;
  readonly phase: FamilyPhase;
  /** The line of n₁ the family runs along, within S3_RADIUS (broken where it leaves the picture). */
  readonly line: readonly (Vec3 | null)[];
}

/** The points of the family's line (its whole 720°), as the S³ view draws them: memoized by the axis alone. */
const familyLine = memoLast((axis: Vec3) =>
  s3.projectPath(
    Array.from({ length: FAMILY_SAMPLES + 1 }, (_, i) => quat.fromAxisAngle(axis, (4 * Math.PI * i) / FAMILY_SAMPLES)),
    S3_RADIUS,
  ),
);

function phaseOf(q: Quat, thetaDeg: number): FamilyPhase {
  const back = Math.hypot(q[0], q[1], q[2]) <= FAMILY_TOLERANCE;
  if (back && q[3] < 0) return 'objectBack';
  if (back) return thetaDeg > 360 ? 'bothBack' : 'start';
  return thetaDeg > 360 ? 'second' : 'first';
}

export const familyOf = memoLast((axis1: Vec3, t: number): Family => {
  const thetaDeg = FAMILY_TURN_DEG * t;
  // sin 360° = 2.4 × 10⁻¹⁶: a component that small is cos/sin's rounding, shown and projected as 0 (as withAngle does)
  const q = quat.fromAxisAngle(axis1, thetaDeg * DEG).map((x) => (Math.abs(x) < NOISE ? 0 : x) + 0) as unknown as Quat;
  const p = s3.project(q);
  return { thetaDeg, q, p, pLength: p && vec3.length(p), phase: phaseOf(q, thetaDeg), line: familyLine(axis1) };
});
