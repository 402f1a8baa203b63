/**
 * The page's state: one rotation, held as the Euler angles (degrees) of the chosen convention, so
 * that the angles a student types stay as typed (at gimbal lock too); and, while the fields show it,
 * what the student typed when it is not the rotation's canonical form (a matrix that is not a
 * rotation, θ past 180°, a non-unit quaternion). What was typed never goes in the URL. Everything
 * else is derived.
 */
import {
  axisAngle,
  euler,
  mat3,
  quat,
  vec3,
  type AxisAngle,
  type EulerConvention,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../math';
import { ParamReader, urlNumbers } from '../../ui/url';
import { LAYOUTS, type Layout } from '../../ui/readout';
import { convertAnglesDeg, toDeg, toRad, withAngle as withEulerAngle, eulerAnglesParam } from '../../ui/euler-params';
import type { Parsed } from '../../ui/page';
import { claims } from '../../ui/claims';

/**
 * Where the scalar goes: `[x, y, z, w]` (the lecture, three.js, gl-matrix) or `(w, x, y, z)` (scipy's scalar_first,
 * Eigen's constructor).
 */
export type QuatOrder = 'xyzw' | 'wxyz';
const QUAT_ORDERS: readonly QuatOrder[] = ['xyzw', 'wxyz'];

/** What the student typed, kept while the fields show it as typed. */
export type Typed =
  /** A matrix that is not a rotation: the page turns by its nearest rotation. */
  | { readonly kind: 'matrix'; readonly m: Mat3 }
  /** The axis (unit) and θ (degrees, 0…360°) as asked: the same rotation as the canonical (n, θ ≤ 180°). */
  | { readonly kind: 'axisAngle'; readonly axis: Vec3; readonly angleDeg: number }
  /** A quaternion that is not unit, `[x, y, z, w]`: the page uses q/‖q‖. */
  | { readonly kind: 'quat'; readonly q: Quat };

export interface State {
  readonly convention: EulerConvention;
  readonly anglesDeg: Vec3;
  readonly passive: boolean;
  readonly layout: Layout;
  readonly qOrder: QuatOrder;
  readonly typed: Typed | null;
}

export const DEFAULT_STATE: State = {
  convention: 'XYZ',
  anglesDeg: [30, 20, 45],
  passive: false,
  layout: 'lecture',
  qOrder: 'xyzw',
  typed: null,
};

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const convention = read.oneOf('conv', euler.CONVENTIONS, DEFAULT_STATE.convention);
  const anglesDeg = eulerAnglesParam(read, 'euler', DEFAULT_STATE.anglesDeg);
  const state: State = {
    convention,
    anglesDeg,
    passive: read.flag('passive', DEFAULT_STATE.passive),
    layout: read.oneOf('layout', LAYOUTS, DEFAULT_STATE.layout),
    qOrder: read.oneOf('qorder', QUAT_ORDERS, DEFAULT_STATE.qOrder),
    typed: null,
  };
  return { state, ignored: read.ignored };
}

export function serialize(state: State): URLSearchParams {
  const p = new URLSearchParams();
  p.set('conv', state.convention);
  p.set('euler', urlNumbers(state.anglesDeg));
  if (state.passive) p.set('passive', '1');
  if (state.layout !== DEFAULT_STATE.layout) p.set('layout', state.layout);
  if (state.qOrder !== DEFAULT_STATE.qOrder) p.set('qorder', state.qOrder);
  return p;
}

// ---- quaternion order: the API is [x, y, z, w]; the fields may put w first ----

/** q `[x, y, z, w]` in the reader's order. */
export function quatInOrder(q: Quat, order: QuatOrder): number[] {
  return order === 'xyzw' ? [...q] : [q[3], q[0], q[1], q[2]];
}

/** Four numbers typed in the reader's order, as `[x, y, z, w]`. */
export function quatFromOrder(values: readonly number[], order: QuatOrder): Quat {
  const [a = 0, b = 0, c = 0, d = 0] = values;
  return order === 'xyzw' ? [a, b, c, d] : [b, c, d, a];
}

// ---- transitions: every input gives a new state through one of these (pure, tested) ----

/** A new rotation from anywhere: what was typed is forgotten, the fields show the canonical forms. */
export function withRotation(state: State, q: Quat): State {
  return { ...state, anglesDeg: toDeg(euler.fromQuat(q, state.convention)), typed: null };
}

/** One Euler angle moved. */
export function withAngle(state: State, index: 0 | 1 | 2, deg: number): State {
  return { ...withEulerAngle(state, index, deg), typed: null };
}

/** Another convention for the same rotation (what was typed still describes it). */
export function withConvention(state: State, convention: EulerConvention): State {
  return { ...state, convention, anglesDeg: convertAnglesDeg(state.anglesDeg, state.convention, convention) };
}

/**
 * A set-state message: naming `conv` without `euler` keeps the orientation, as the select does; what
 * was typed stays while the rotation does (a lecturer turning on the passive view keeps the typed M).
 */
export function applyNamed(current: State, next: State, named: ReadonlySet<string>): State {
  if (named.has('euler')) return next;
  const anglesDeg = named.has('conv') ? withConvention(current, next.convention).anglesDeg : current.anglesDeg;
  return { ...next, anglesDeg, typed: current.typed };
}

/** A typed matrix is taken as a rotation when within this of one (then its nearest rotation replaces it). */
export const MATRIX_TOLERANCE = 1e-3;

/**
 * A typed matrix: a rotation (within MATRIX_TOLERANCE) is cleaned up; anything else is kept as typed, and its nearest
 * rotation used.
 */
export function withMatrix(state: State, m: Mat3): State {
  const next = withRotation(state, quat.fromMat3(mat3.polar(m).R));
  const nearlyRotation =
    mat3.orthogonalityError(m) <= MATRIX_TOLERANCE && Math.abs(mat3.determinant(m) - 1) <= MATRIX_TOLERANCE;
  return nearlyRotation ? next : { ...next, typed: { kind: 'matrix', m } };
}

/**
 * An axis (any non-zero length) and θ in degrees, kept as asked within [0°, 360°] (270° stays 270°; 400° is 40°, −90°
 * is 270°).
 */
export function withAxisAngle(state: State, axis: Vec3, angleDeg: number): State {
  const n = vec3.normalize(axis, 'rotation axis');
  const asked = angleDeg >= 0 && angleDeg <= 360 ? angleDeg : ((angleDeg % 360) + 360) % 360;
  return {
    ...withRotation(state, quat.fromAxisAngle(n, (asked * Math.PI) / 180)),
    typed: { kind: 'axisAngle', axis: n, angleDeg: asked },
  };
}

/** A rotation vector θn in radians (scipy's rotvec; any length). */
export function withRotationVector(state: State, v: Vec3): State {
  const { axis, angle } = axisAngle.fromRotationVector(v);
  return withRotation(state, quat.fromAxisAngle(axis, angle));
}

/** A typed quaternion is unit when its norm is within this of 1 (else its norm is shown and q/‖q‖ used). */
export const UNIT_TOLERANCE = 1e-9;
/**
 * Four numbers typed in the reader's order: any non-zero, finite-norm quaternion (normalized, its norm shown); else
 * null.
 */
export function withQuat(state: State, values: readonly number[]): State | null {
  const q = quatFromOrder(values, state.qOrder);
  const norm = quat.norm(q);
  if (!(norm > 0) || !Number.isFinite(norm)) return null;
  const next = withRotation(state, quat.normalize(q));
  return Math.abs(norm - 1) > UNIT_TOLERANCE ? { ...next, typed: { kind: 'quat', q } } : next;
}

export function rotationOf(state: State): Quat {
  return quat.fromEuler(toRad(state.anglesDeg), state.convention);
}

// ---- a typed matrix that is not a rotation: what it is, and what its nearest rotation means ----

/**
 * zero: every rotation is equally near (the one shown is arbitrary); rank1: rows all parallel,
 * infinitely many nearest rotations; flat: det 0 (rank 2), one nearest rotation; reflection: det < 0;
 * stretch: det > 0, M = R D with D positive definite. Rank 1 and flat are judged to the rounding of
 * the typed entries (`1 2 3; 4 5 6; 7 8 9` is flat), by directions only: a row `1e300, 0, 0` or
 * `1e-300, 0, 0` does not make M flat.
 */
export type MatrixKind = 'zero' | 'rank1' | 'flat' | 'reflection' | 'stretch';

export interface TypedMatrix {
  readonly kind: MatrixKind;
  /** The largest entry of |MᵀM − I| (Infinity when MᵀM overflows). */
  readonly orthogonality: number;
  /**
   * det M as a double: ±Infinity past 1.8 × 10³⁰⁸, and 0 below 5 × 10⁻³²⁴ even when M is not flat (see
   * kind); 0 when M is flat or rank 1 (what a double computes then is the rounding of the entries).
   */
  readonly determinant: number;
  /**
   * The eigenvalues of D in M = R D, largest first: the stretches (the last one negative for a reflection, 0 where M
   * flattens).
   */
  readonly stretches: Vec3;
  /**
   * A reflection whose two smallest stretches are equal (|σ₂| − |σ₃| ≤ REFLECTION_TIE σ₁, a mirror diag(1, 1, −1)):
   * infinitely many rotations are then equally near M, none is "the" nearest.
   */
  readonly tie: boolean;
}

/** Two stretches of a reflection this close (relative to the largest) are equal: see TypedMatrix.tie. */
export const REFLECTION_TIE = 1e-12;

const rowOf = (m: Mat3, r: number): Vec3 => [m[3 * r]!, m[3 * r + 1]!, m[3 * r + 2]!];
/** v / ‖v‖ (the zero vector stays zero): how M's rows and columns lie, whatever their lengths. */
const direction = (v: Vec3): Vec3 => {
  const length = Math.hypot(...v);
  return length > 0 ? [v[0] / length, v[1] / length, v[2] / length] : v;
};
/** Within the rounding of their entries (sin of the angle below 10⁻¹⁴, as mat3.SINGULAR for a volume). */
const parallel = (u: Vec3, v: Vec3) => vec3.dot(vec3.cross(u, v), vec3.cross(u, v)) <= mat3.SINGULAR;
const volume = ([a, b, c]: Vec3[]) => vec3.dot(a!, vec3.cross(b!, c!));
const logLengths = (vs: Vec3[]) => vs.reduce((sum, v) => sum + Math.log(Math.hypot(...v)), 0);

export function typedMatrix(m: Mat3): TypedMatrix {
  const rows = [0, 1, 2].map((r) => rowOf(m, r));
  const columns = [0, 1, 2].map((c) => rowOf(mat3.transpose(m), c));
  // det M over the product of the lengths (Hadamard), by rows and by columns: either one not ~0 proves
  // det M ≠ 0 (a row 1e300, 0, 0 scales one row; [[1, 10⁻²⁰], [1, −10⁻²⁰]] one column).
  const [byRows, byColumns] = [rows, columns].map((vs) => volume(vs.map(direction)));
  const signed = Math.abs(byRows!) >= Math.abs(byColumns!) ? byRows! : byColumns!;
  const allParallel = (vs: Vec3[]) =>
    (
      [
        [0, 1],
        [0, 2],
        [1, 2],
      ] as const
    ).every(([i, j]) => parallel(direction(vs[i]!), direction(vs[j]!)));
  const kind: MatrixKind = m.every((x) => x === 0)
    ? 'zero'
    : allParallel(rows) && allParallel(columns)
      ? 'rank1'
      : signed * signed <= mat3.SINGULAR
        ? 'flat'
        : signed < 0
          ? 'reflection'
          : 'stretch';
  // σ from the side that polar works on (rows when their lengths' product is the smaller): accurate when graded.
  const sigma = [...mat3.svd(logLengths(rows) < logLengths(columns) ? mat3.transpose(m) : m).sigma].sort(
    (a, b) => b - a,
  ) as [number, number, number];
  if (kind === 'reflection') sigma[2] = -sigma[2];
  if (kind === 'flat' || kind === 'rank1') sigma[2] = 0;
  if (kind === 'rank1') sigma[1] = 0;
  // Past 10¹⁵⁴ MᵀM overflows, and past 10¹⁰³ det M does (where ∞ − ∞ would give NaN): both are then ∞.
  const orthogonality = mat3.orthogonalityError(m);
  const determinant = mat3.determinant(m);
  return {
    kind,
    orthogonality: Number.isNaN(orthogonality) ? Infinity : orthogonality,
    determinant:
      kind === 'reflection' || kind === 'stretch'
        ? Number.isFinite(determinant)
          ? determinant
          : Math.sign(signed) * Infinity
        : 0,
    stretches: sigma,
    tie: kind === 'reflection' && sigma[1] + sigma[2] <= REFLECTION_TIE * sigma[0], // σ₃ is negative here
  };
}

// ---- derive: everything shown, from the state alone ----

export interface Check {
  readonly value: number;
  readonly pass: boolean;
}

export interface Derived {
  /** The rotation the page turns by (the nearest one when a non-rotation was typed), w ≥ 0. */
  readonly q: Quat;
  readonly R: Mat3;
  /** The matrix of the readout: R (active) or Rᵀ (passive). */
  readonly shown: Mat3;
  /** What the matrix fields hold: the typed matrix M, or R. */
  readonly fields: Mat3;
  readonly typedMatrix: TypedMatrix | null;
  /**
   * Why a typed M is not a rotation (at least one is true, as withMatrix kept it): MᵀM ≠ I, det M ≠ 1, each beyond
   * MATRIX_TOLERANCE.
   */
  readonly fails: { readonly orthogonality: boolean; readonly determinant: boolean } | null;
  /** The canonical axis-angle, θ ∈ [0, π]. */
  readonly axisAngle: AxisAngle;
  /** What the axis and θ fields show: as asked when typed, else the canonical one (θ in degrees). */
  readonly asked: { readonly axis: Vec3; readonly angleDeg: number };
  /**
   * θ = 180° (to 10⁻⁹°): n and −n give the same rotation, and the canonical axis is the one whose first non-zero
   * component is > 0.
   */
  readonly halfTurn: boolean;
  /** At a half turn, which of n (as asked) and −n the canonical axis is. */
  readonly halfTurnAxis: 'n' | '−n';
  /** θ asked in (180°, 360°) (past the half turn's tolerance): the same rotation is 360° − θ about −n. */
  readonly otherWay: boolean;
  /** θn in radians, ‖θn‖ ≤ π (scipy's rotvec). */
  readonly rotationVector: Vec3;
  /** q in the reader's order, as the field shows it. */
  readonly quatShown: readonly number[];
  /** A typed non-unit quaternion: its norm and the normalized one (in the reader's order); else null. */
  readonly nonUnit: { readonly norm: number; readonly normalized: readonly number[] } | null;
  /** What the live checks test: the typed M when there is one, else R; and ‖q‖ of the rotation used. */
  readonly checks: {
    readonly of: 'R' | 'M';
    readonly orthogonality: Check;
    readonly determinant: Check;
    readonly norm: Check;
  };
  /** At gimbal lock, the only combination of the outer angles that matters; else null. */
  readonly lockedCombination: 'α + γ' | 'α − γ' | null;
  readonly intrinsic: boolean;
  readonly properEuler: boolean;
  /** The factors of R in application-independent written order, e.g. ['Rx(α)', 'Ry(β)', 'Rz(γ)']. */
  readonly product: readonly { axis: 'x' | 'y' | 'z'; index: 0 | 1 | 2 }[];
}

/** Within this distance (radians) of the lock the middle angle counts as locked, as on the Euler page. */
export const LOCK_TOLERANCE_RAD = 1e-9;

/** At gimbal lock, the only combination of the outer angles that matters. */
export function lockedCombination(state: State): 'α + γ' | 'α − γ' | null {
  const sign = euler.lockedCombination(toRad(state.anglesDeg), state.convention, LOCK_TOLERANCE_RAD);
  return sign === null ? null : sign > 0 ? 'α + γ' : 'α − γ';
}

/** θ this near 180° (degrees) is a half turn, as the θ field shows it. */
export const HALF_TURN_TOLERANCE_DEG = 1e-9;

/**
 * The quaternion of a half turn about ±axis, exactly: w = 0 and the axis whose first non-zero
 * component is > 0, as axisAngle.fromQuat writes it (q from the Euler angles has a w of ±10⁻¹⁶, whose
 * sign would pick n or −n at random). Components at the rounding level of the others are 0, so that
 * the first non-zero one is one that the fields show.
 */
function halfTurn(axis: Vec3): Quat {
  const largest = Math.max(...axis.map(Math.abs));
  const clean = axis.map((x) => (Math.abs(x) <= 1e-12 * largest ? 0 : x)) as unknown as Vec3;
  const first = clean.find((x) => x !== 0)!;
  const n = vec3.normalize(first > 0 ? clean : vec3.scale(clean, -1));
  return [n[0], n[1], n[2], 0];
}

/** A live check passes within this of its target (0 for ‖MᵀM − I‖, 1 for det and ‖q‖). */
export const CHECK_TOLERANCE = 1e-9;
const check = (value: number, target: number): Check => ({ value, pass: Math.abs(value - target) <= CHECK_TOLERANCE });

export function derive(state: State): Derived {
  const R = mat3.fromEuler(toRad(state.anglesDeg), state.convention);
  const fromAngles = rotationOf(state);
  // w ≥ 0, as the formula (n sin θ/2, cos θ/2) writes it
  const nearest = fromAngles[3] < 0 ? quat.negate(fromAngles) : fromAngles;
  const info = euler.conventionInfo(state.convention);
  const letters = [...state.convention.toLowerCase()] as ('x' | 'y' | 'z')[];
  const factors = letters.map((axis, index) => ({ axis, index: index as 0 | 1 | 2 }));
  const typed = state.typed;
  const askedAxis = typed?.kind === 'axisAngle' ? typed : null;
  const isHalfTurn =
    Math.abs((askedAxis ? askedAxis.angleDeg : (axisAngle.fromQuat(nearest).angle * 180) / Math.PI) - 180) <=
    HALF_TURN_TOLERANCE_DEG;
  // At a half turn, the axis typed (exact: its zeros are zeros) or the one of q decides between n and −n.
  const q = isHalfTurn ? halfTurn(askedAxis ? askedAxis.axis : [nearest[0], nearest[1], nearest[2]]) : nearest;
  const canonical = axisAngle.fromQuat(q);
  const matrix = typed?.kind === 'matrix' ? typedMatrix(typed.m) : null;
  const checked = typed?.kind === 'matrix' ? typed.m : R;
  return {
    q,
    R,
    shown: state.passive ? mat3.transpose(R) : R,
    fields: checked,
    typedMatrix: matrix,
    fails: matrix && {
      orthogonality: !(matrix.orthogonality <= MATRIX_TOLERANCE),
      determinant: !(Math.abs(matrix.determinant - 1) <= MATRIX_TOLERANCE),
    },
    axisAngle: canonical,
    asked: askedAxis
      ? { axis: askedAxis.axis, angleDeg: askedAxis.angleDeg }
      : { axis: canonical.axis, angleDeg: (canonical.angle * 180) / Math.PI },
    halfTurn: isHalfTurn,
    halfTurnAxis: askedAxis && vec3.dot(askedAxis.axis, canonical.axis) < 0 ? '−n' : 'n',
    otherWay:
      !isHalfTurn &&
      askedAxis !== null &&
      askedAxis.angleDeg > 180 &&
      askedAxis.angleDeg < 360 - HALF_TURN_TOLERANCE_DEG,
    rotationVector: axisAngle.toRotationVector(q),
    quatShown: quatInOrder(q, state.qOrder),
    nonUnit:
      typed?.kind === 'quat'
        ? { norm: quat.norm(typed.q), normalized: quatInOrder(quat.normalize(typed.q), state.qOrder) }
        : null,
    checks: {
      of: matrix ? 'M' : 'R',
      orthogonality: check(matrix ? matrix.orthogonality : mat3.orthogonalityError(R), 0),
      determinant: check(matrix ? matrix.determinant : mat3.determinant(R), 1),
      norm: check(quat.norm(q), 1),
    },
    lockedCombination: lockedCombination(state),
    intrinsic: info.intrinsic,
    properEuler: info.properEuler,
    product: info.intrinsic ? factors : [...factors].reverse(),
  };
}

/** Every conditional sentence of the page, the derived value that chooses it, and its tolerance. */
export const CLAIMS = claims([
  {
    predicate: 'typedMatrix',
    messages: [
      'representations.matrixTyped',
      'representations.matrixEdit',
      'representations.matrixNearest',
      'representations.matrixNearestPassive',
      'representations.matrix',
      'representations.matrixPassive',
      'representations.notRotation',
      'representations.checksTyped',
    ],
    tolerance:
      'a typed M is kept (not a rotation) when ‖MᵀM − I‖max > MATRIX_TOLERANCE = 10⁻³ or |det M − 1| > 10⁻³ (withMatrix); else its nearest rotation replaces it',
  },
  {
    predicate: 'fails.orthogonality',
    messages: ['representations.failsOrthogonality'],
    tolerance: '‖MᵀM − I‖max > MATRIX_TOLERANCE = 10⁻³',
  },
  {
    predicate: 'fails.determinant',
    messages: ['representations.failsDeterminant'],
    tolerance: '|det M − 1| > MATRIX_TOLERANCE = 10⁻³',
  },
  {
    predicate: 'typedMatrix.tie',
    messages: ['representations.nearestReflectionTie', 'representations.nearestReflection'],
    tolerance: `a reflection with |σ₂| − |σ₃| ≤ REFLECTION_TIE = ${REFLECTION_TIE} σ₁: no unique nearest rotation`,
  },
  {
    predicate: 'typedMatrix.kind',
    messages: [
      'representations.nearestZero',
      'representations.nearestRank1',
      'representations.nearestFlat',
      'representations.nearestReflection',
      'representations.nearestStretch',
    ],
    tolerance:
      'by directions: rows and columns pairwise parallel to sin² ≤ mat3.SINGULAR = 10⁻²⁸ (rank 1); the det of the normalized rows or columns, squared, ≤ 10⁻²⁸ (flat, rank 2); else its sign',
  },
  {
    predicate: 'halfTurn',
    messages: ['representations.halfTurn'],
    tolerance: '|θ − 180°| ≤ HALF_TURN_TOLERANCE_DEG = 10⁻⁹°',
  },
  {
    predicate: 'halfTurnAxis',
    messages: ['representations.halfTurn'],
    tolerance: 'none: the sign of n_asked · n_canonical',
  },
  {
    predicate: 'otherWay',
    messages: ['representations.otherWay'],
    tolerance: 'θ asked in (180°, 360° − 10⁻⁹°), not a half turn',
  },
  {
    predicate: 'nonUnit',
    messages: ['representations.nonUnit'],
    tolerance: '|‖q‖ − 1| > UNIT_TOLERANCE = 10⁻⁹ (withQuat)',
  },
  {
    predicate: 'checks.*.pass',
    messages: ['representations.checkOrthogonality', 'representations.checkDeterminant', 'representations.checkNorm'],
    tolerance: 'within CHECK_TOLERANCE = 10⁻⁹ of 0 (‖MᵀM − I‖max) or of 1 (det, ‖q‖)',
  },
  {
    predicate: 'lockedCombination',
    messages: ['representations.gimbal'],
    tolerance: 'the middle angle within LOCK_TOLERANCE_RAD = 10⁻⁹ rad of its lock',
  },
  {
    predicate: 'properEuler',
    messages: ['representations.proper', 'representations.tait'],
    tolerance: 'none: first letter = last letter',
  },
  {
    predicate: 'intrinsic',
    messages: ['representations.intrinsic', 'representations.extrinsic'],
    tolerance: 'none: the convention’s case',
  },
]);
