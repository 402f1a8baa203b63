/**
 * The order of transformations: one rotation R (Euler angles of a convention), a translation t, a
 * uniform scale s and a pivot p₀, shown in one of four modes: TR against RT, the rotation about p₀,
 * the rotation about a mesh's barycenter, and the inverse of M = [sR t; 0 1]. Each mode's M is
 * animated as the product of its elementary steps, applied right to left; and the code that hands
 * it to three.js is generated here (pure strings, run against three.js in the unit tests).
 */
import {
  DEG,
  euler,
  mat3,
  mat4,
  quat,
  vec3,
  type EulerConvention,
  type Mat3,
  type Mat4,
  type Quat,
  type Vec3,
} from '../../math';
import { threeOrderOf } from '../../interop/three';
import { meshData } from '../../render/meshes';
import { ParamReader, urlNumber, urlNumbers } from '../../ui/url';
import { LAYOUTS, type Layout } from '../../ui/readout';
import { convertAnglesDeg, toRad, withAngle as withEulerAngle, eulerAnglesParam } from '../../ui/euler-params';
import { memoLast } from '../../ui/memo';
import type { Parsed } from '../../ui/page';
import { DECIMALS, type Translate } from '../../i18n';
import { maxAbsDiff } from '../../ui/numeric';
import { claims } from '../../ui/claims';

export const MODES = ['order', 'pivot', 'barycenter', 'inverse'] as const;
export type Mode = (typeof MODES)[number];

export interface State {
  readonly mode: Mode;
  readonly convention: EulerConvention;
  readonly anglesDeg: Vec3;
  /** The translation t (order, barycenter: where the teapot sits, inverse). */
  readonly trans: Vec3;
  /** The uniform scale s of M = [sR t; 0 1] (inverse mode); never 0. */
  readonly s: number;
  /** The pivot p₀ (pivot mode). */
  readonly p0: Vec3;
  /** How far the animation has gone through the steps, 0…1. */
  readonly t: number;
  /** The layout the storage card shows M in. */
  readonly layout: Layout;
}

/**
 * A turn of 60° about z: the turns stay in the xy plane, which the home view sees at a slant; t and p₀ well off the
 * origin.
 */
export const DEFAULT_STATE: State = {
  mode: 'order',
  convention: 'XYZ',
  anglesDeg: [0, 0, 60],
  trans: [2, 0, 0],
  s: 0.5,
  p0: [1.5, 1, 0],
  t: 1,
  layout: 'lecture',
};

/** The vectors a field or a URL takes (the scene stays drawable). */
export const VECTOR_RANGE = [-100, 100] as const;
/** |s| within these: 0 has no inverse; beyond, the picture is a dot or fills the sky. */
export const SCALE_MIN = 0.01;
export const SCALE_MAX = 100;

export type ScaleProblem = 'zero' | 'range';

/** Why an s is refused, or null. */
export function scaleProblem(s: number): ScaleProblem | null {
  if (s === 0) return 'zero';
  return Number.isFinite(s) && Math.abs(s) >= SCALE_MIN && Math.abs(s) <= SCALE_MAX ? null : 'range';
}

// ---- URL ----

/** Mode not named: the pivot when p₀ is named, the inverse when s is, else TR against RT. */
function inferredMode(params: URLSearchParams): Mode {
  if (params.has('p0')) return 'pivot';
  if (params.has('s')) return 'inverse';
  return DEFAULT_STATE.mode;
}

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const mode = params.get('mode') === null ? inferredMode(params) : read.oneOf('mode', MODES, DEFAULT_STATE.mode);
  const convention = read.oneOf('conv', euler.CONVENTIONS, DEFAULT_STATE.convention);
  const anglesDeg = eulerAnglesParam(read, 'euler', DEFAULT_STATE.anglesDeg);
  const vector = (name: string, fallback: Vec3) =>
    read.numbers(name, 3, fallback, VECTOR_RANGE[0], VECTOR_RANGE[1]) as unknown as Vec3;
  const trans = vector('trans', DEFAULT_STATE.trans);
  const p0 = vector('p0', DEFAULT_STATE.p0);
  let [s] = read.numbers('s', 1, [DEFAULT_STATE.s], -SCALE_MAX, SCALE_MAX);
  const problem = scaleProblem(s!);
  if (problem) {
    read.ignored.push({
      name: 's',
      reason: {
        key: problem === 'zero' ? 'transforms.reasonScaleZero' : 'transforms.reasonScaleRange',
        vars: { min: SCALE_MIN, max: SCALE_MAX },
      },
    });
    s = DEFAULT_STATE.s;
  }
  const [t] = read.numbers('t', 1, [DEFAULT_STATE.t], 0, 1);
  const layout = read.oneOf('layout', LAYOUTS, DEFAULT_STATE.layout);
  // an input the mode does not use is said to be ignored (not dropped silently from the URL), and not kept
  const unused = (name: 'trans' | 'p0' | 's', usedBy: readonly Mode[]) => {
    if (!params.has(name) || usedBy.includes(mode) || read.ignored.some((i) => i.name === name)) return false;
    read.ignored.push({ name, reason: { key: 'transforms.reasonOtherMode', vars: { modes: usedBy.join(', ') } } });
    return true;
  };
  const state: State = {
    mode,
    convention,
    anglesDeg,
    t: t!,
    layout,
    trans: unused(
      'trans',
      MODES.filter((m) => m !== 'pivot'),
    )
      ? DEFAULT_STATE.trans
      : trans,
    p0: unused('p0', ['pivot']) ? DEFAULT_STATE.p0 : p0,
    s: unused('s', ['inverse']) ? DEFAULT_STATE.s : s!,
  };
  return { state, ignored: read.ignored };
}

/** The mode and its own inputs (as the camera page): a link says what makes M, nothing stale from another mode. */
export function serialize(state: State): URLSearchParams {
  const p = new URLSearchParams();
  p.set('mode', state.mode);
  p.set('conv', state.convention);
  p.set('euler', urlNumbers(state.anglesDeg));
  if (state.mode === 'pivot') p.set('p0', urlNumbers(state.p0));
  else p.set('trans', urlNumbers(state.trans));
  if (state.mode === 'inverse') p.set('s', urlNumbers([state.s]));
  p.set('t', urlNumbers([state.t]));
  if (state.layout !== DEFAULT_STATE.layout) p.set('layout', state.layout);
  return p;
}

// ---- transitions (pure, tested) ----

export function withAngle(state: State, index: 0 | 1 | 2, deg: number): State {
  return withEulerAngle(state, index, deg);
}

/** Another convention for the same rotation, as the select does. */
export function withConvention(state: State, convention: EulerConvention): State {
  return { ...state, convention, anglesDeg: convertAnglesDeg(state.anglesDeg, state.convention, convention) };
}

/** s typed: refused (the state kept) when 0 or out of range. */
export function withScale(state: State, s: number): State | { readonly problem: ScaleProblem } {
  const problem = scaleProblem(s);
  return problem ? { problem } : { ...state, s };
}

/**
 * A set-state message changes what it names, and only that: `conv` alone keeps the orientation (as
 * the select does); `p0` alone opens the pivot, `s` alone the inverse, unless a mode is named too.
 */
export function applyNamed(current: State, next: State, named: ReadonlySet<string>): State {
  let state = current;
  if (named.has('conv')) state = withConvention(state, next.convention);
  if (named.has('euler')) state = { ...state, anglesDeg: next.anglesDeg };
  const mode = named.has('mode') ? next.mode : named.has('p0') ? 'pivot' : named.has('s') ? 'inverse' : state.mode;
  return {
    ...state,
    mode,
    trans: named.has('trans') ? next.trans : state.trans,
    p0: named.has('p0') ? next.p0 : state.p0,
    s: named.has('s') ? next.s : state.s,
    t: named.has('t') ? next.t : state.t,
    layout: named.has('layout') ? next.layout : state.layout,
  };
}

// ---- the rotation and its elementary factors ----

export type Axis = 'X' | 'Y' | 'Z';
export interface Factor {
  readonly axis: Axis;
  readonly deg: number;
}

/**
 * R as a product of turns about x, y, z, left to right as the matrices multiply (intrinsic XYZ: Rx Ry Rz; extrinsic
 * xyz: Rz Ry Rx); zero turns left out.
 */
export function rotationFactors(convention: EulerConvention, anglesDeg: Vec3): Factor[] {
  const info = euler.conventionInfo(convention);
  const factors = [0, 1, 2].map((i) => ({ axis: 'XYZ'[info.axes[i]!] as Axis, deg: anglesDeg[i]! }));
  return (info.intrinsic ? factors : factors.reverse()).filter((f) => f.deg !== 0);
}

// ---- the animation: each mode's M as steps applied one after the other ----

export type Step =
  | { readonly kind: 'translate'; readonly v: Vec3; readonly name: StepName }
  | { readonly kind: 'rotate'; readonly q: Quat; readonly name: StepName }
  | { readonly kind: 'scale'; readonly s: number; readonly name: StepName };

/** What a step does, for its caption: T(t), R, T(−p₀), R about the origin, S(s)… */
export type StepName = 'R' | 'Rt' | 'T' | 'Tminus' | 'Tp0' | 'Tminusp0' | 'Tbar' | 'Tminusbar' | 'S' | 'Sinv';

const IDENTITY_QUAT: Quat = [0, 0, 0, 1];

/**
 * The step carried out a fraction f ∈ [0, 1] of the way: a translation by f v, a turn by f θ about R's axis, a scale 1
 * + f (s − 1).
 */
export function stepAt(step: Step, f: number): Mat4 {
  switch (step.kind) {
    case 'translate':
      return mat4.fromTranslation(vec3.scale(step.v, f));
    case 'rotate':
      return mat4.fromMat3(mat3.fromQuat(f === 1 ? step.q : quat.slerp(IDENTITY_QUAT, step.q, f)));
    case 'scale': {
      const k = 1 + f * (step.s - 1);
      return mat4.fromMat3(
        mat3.fromRows([
          [k, 0, 0],
          [0, k, 0],
          [0, 0, k],
        ]),
      );
    }
  }
}

/** Where the animation is: step `index` (0-based) of the lane's, `fraction` (0…1) of the way through it. */
export function phaseAt(count: number, t: number): { readonly index: number; readonly fraction: number } {
  const u = Math.min(1, Math.max(0, t)) * count;
  const index = u === 0 ? 0 : Math.ceil(u) - 1; // at a step's end, that step (done), not the next one (not begun)
  return { index, fraction: u - index };
}

/** The product of the steps done by t, the last one applied first… on the left: M(t) = Sₖ(f) Sₖ₋₁ ⋯ S₁. */
export function stepsProduct(steps: readonly Step[], t: number): Mat4 {
  const { index, fraction } = phaseAt(steps.length, t);
  let m = mat4.identity();
  for (let k = 0; k < index; k++) m = mat4.multiply(stepAt(steps[k]!, 1), m);
  return mat4.multiply(stepAt(steps[index]!, fraction), m);
}

export type LaneId = 'm1' | 'm2' | 'pivot' | 'barycenter' | 'inverse';

export interface Lane {
  readonly id: LaneId;
  /** Where the object is before the first step (the teapot placed at t in barycenter mode). */
  readonly start: Mat4;
  readonly steps: readonly Step[];
  /**
   * The path of the object's own origin over t ∈ [0, 1]: straight for a translation, an arc about the world's origin
   * for a turn.
   */
  readonly path: readonly Vec3[];
}

const PATH_SAMPLES_PER_STEP = 32;

function lane(id: LaneId, start: Mat4, steps: Step[]): Lane {
  const count = steps.length * PATH_SAMPLES_PER_STEP;
  const path = Array.from({ length: count + 1 }, (_, i) =>
    mat4.transformPoint(mat4.multiply(stepsProduct(steps, i / count), start), [0, 0, 0]),
  );
  return { id, start, steps, path };
}

// ---- the teapot's vertices: the pᵢ of the exercise ----

export interface MeshCentres {
  /** N, the number of vertices (each once). */
  readonly count: number;
  /** p̄ = (1/N) Σ pᵢ, in the mesh's own coordinates. */
  readonly barycenter: Vec3;
  /** The centre of the bounding box, ½ (min + max) per axis. */
  readonly boxCentre: Vec3;
  readonly boxMin: Vec3;
  readonly boxMax: Vec3;
}

export const MESH = 'teapot' as const;

/** The teapot's vertex mean and box centre: from meshData, the very vertices the view draws. */
export const meshCentres = memoLast((): MeshCentres => {
  const { positions } = meshData(MESH);
  const sum: [number, number, number] = [0, 0, 0];
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const p of positions) {
    for (let k = 0; k < 3; k++) {
      sum[k]! += p[k]!;
      min[k] = Math.min(min[k]!, p[k]!);
      max[k] = Math.max(max[k]!, p[k]!);
    }
  }
  const n = positions.length;
  // the teapot is symmetric in z: its z mean is 0 but for rounding (1e-18), which the code would print
  const clean = (x: number): number => (Math.abs(x) < 1e-12 ? 0 : x);
  return {
    count: n,
    barycenter: [clean(sum[0] / n), clean(sum[1] / n), clean(sum[2] / n)],
    boxCentre: [clean((min[0] + max[0]) / 2), clean((min[1] + max[1]) / 2), clean((min[2] + max[2]) / 2)],
    boxMin: min,
    boxMax: max,
  };
});

// ---- derive ----

const IDENTITY4 = mat4.identity();

/**
 * Why R leaves a point v in place (Rt = t: TR = RT; R p₀ = p₀: M = R), when it does: v = 0, no turn, v on R's
 * axis, or v and R v equal at every decimal the page prints ('digits'); null when R moves it.
 */
export type Commute = 'zero' | 'identity' | 'axis' | 'digits' | null;

/**
 * Rt = t within this fraction of ‖t‖ (t on the axis up to the shown decimals, and rounding): TR = RT. R = I within this
 * angle (radians).
 */
export const COMMUTE_TOLERANCE = 1e-6;
/**
 * The decimals the page prints t, Rt, p₀ and R p₀ with (an entry's), and the most it goes to so that two that differ
 * read apart.
 */
export const VECTOR_DIGITS: number = DECIMALS.entry;
export const MAX_VECTOR_DIGITS = 12;
/** The decimals R's angle is printed with, and the most it goes to so that a turn that is not I never reads 0. */
export const ANGLE_DIGITS: number = DECIMALS.angle;
export const MAX_ANGLE_DIGITS = 6;

/** The fewest decimals (min…max) at which a and b print apart, as toFixed rounds them; null: equal at every one. */
export function digitsApart(a: readonly number[], b: readonly number[], min: number, max: number): number | null {
  for (let d = min; d <= max; d++) if (a.some((x, i) => Number(x.toFixed(d)) !== Number(b[i]!.toFixed(d)))) return d;
  return null;
}

/**
 * The decimals that print a turn of angleDeg (≠ 0) as non-zero, in degrees (d) and in radians (d + 2, as formatAngle
 * does).
 */
function angleDigitsOf(angleDeg: number): number {
  for (let d = ANGLE_DIGITS; d < MAX_ANGLE_DIGITS; d++) {
    if (Number(angleDeg.toFixed(d)) !== 0 && Number((angleDeg * DEG).toFixed(d + 2)) !== 0) return d;
  }
  return MAX_ANGLE_DIGITS;
}

export interface OrderParts {
  readonly TR: Mat4;
  readonly RT: Mat4;
  readonly Rt: Vec3;
  readonly commute: Commute;
  /** R's unit axis n (the turn is by angleDeg about it; z when R = I). */
  readonly axis: Vec3;
  /**
   * t swings to Rt on a circle about R's axis: its centre (t·n) n and radius ‖t − (t·n) n‖, by angleDeg; the chord ‖Rt
   * − t‖.
   */
  readonly centre: Vec3;
  readonly radius: number;
  readonly chord: number;
  /** The decimals t and Rt are printed with: VECTOR_DIGITS, or more so that they read apart when TR ≠ RT. */
  readonly digits: number;
  /**
   * The products of the factors, T(t)·R and R·T(t), against the closed forms [R t] and [R Rt]: their largest
   * difference.
   */
  readonly productError: number;
}

export interface PivotParts {
  /** The fixed point: p₀, or the teapot's p̄ (placed at t). */
  readonly point: Vec3;
  /** T(p) R T(−p), multiplied out, and its closed form [R, p − R p; 0 1]. */
  readonly M: Mat4;
  readonly offset: Vec3;
  readonly productError: number;
  /** M p: p again. */
  readonly Mp: Vec3;
  readonly fixedError: number;
  /** R alone moves p to R p, by ‖R p − p‖. */
  readonly Rp: Vec3;
  readonly moved: number;
  /** Why R leaves p in place (then R p = p and M = R), or null when it moves it. */
  readonly fixed: Commute;
  /** The decimals p and R p are printed with: VECTOR_DIGITS, or more so that they read apart when R moves p. */
  readonly digits: number;
  /** The arc from p to R p about the origin: where R alone carries p. */
  readonly aloneArc: readonly Vec3[];
}

export interface InverseParts {
  readonly M: Mat4;
  readonly det: number;
  /** The lecture's answer [(1/s) Rᵀ, −(1/s) Rᵀ t; 0 1]. */
  readonly inverse: Mat4;
  /** mat4.invert(M), numerically, and its largest difference from the closed form. */
  readonly numeric: Mat4;
  readonly inverseError: number;
  readonly product: Mat4;
  /** max |M M⁻¹ − I|. */
  readonly productError: number;
  readonly reflection: boolean;
}

export interface BarycenterParts extends PivotParts {
  readonly mesh: MeshCentres;
  /** p̄ and the box centre where the teapot is (placed at t). */
  readonly barycenter: Vec3;
  readonly boxCentre: Vec3;
  readonly distance: number;
}

export interface Derived {
  readonly R: Mat3;
  readonly q: Quat;
  /** R's angle (degrees, 0…180) and axis: the rotation the animation turns by. */
  readonly angleDeg: number;
  /** The decimals the angle is printed with: ANGLE_DIGITS, or more so that a turn R ≠ I never reads 0. */
  readonly angleDigits: number;
  readonly factors: readonly Factor[];
  readonly order: OrderParts;
  readonly pivot: PivotParts;
  readonly barycenter: BarycenterParts;
  readonly inverse: InverseParts;
  /** The mode's M: M₁ = TR in order mode. */
  readonly M: Mat4;
  readonly lanes: readonly Lane[];
  /** Each lane's M(t) (after its start). */
  readonly at: readonly Mat4[];
  readonly phase: { readonly index: number; readonly fraction: number; readonly count: number };
}

const ARC_SAMPLES = 48;

function pivotParts(R: Mat3, q: Quat, angleRad: number, point: Vec3): PivotParts {
  const Rp = mat3.transformVector(R, point);
  const offset = vec3.sub(point, Rp);
  const M = mat4.compose(offset, R);
  const product = mat4.multiply(
    mat4.multiply(mat4.fromTranslation(point), mat4.fromMat3(R)),
    mat4.fromTranslation(vec3.scale(point, -1)),
  );
  const Mp = mat4.transformPoint(M, point);
  const { commute: fixed, digits } = orbit(q, angleRad, point, Rp);
  return {
    point,
    M,
    offset,
    productError: maxAbsDiff(product, M),
    Mp,
    fixedError: maxAbsDiff(Mp, point),
    Rp,
    moved: vec3.length(vec3.sub(Rp, point)),
    fixed,
    digits,
    aloneArc: Array.from({ length: ARC_SAMPLES + 1 }, (_, i) =>
      quat.rotate(quat.slerp(IDENTITY_QUAT, q, i / ARC_SAMPLES), point),
    ),
  };
}

function inverseParts(R: Mat3, t: Vec3, s: number): InverseParts {
  const M = mat4.compose(t, mat3.fromRows(mat3.toRows(R).map((row) => row.map((x) => s * x))));
  const Rt = mat3.transpose(R);
  const linear = mat3.fromRows(mat3.toRows(Rt).map((row) => row.map((x) => x / s)));
  const inverse = mat4.compose(vec3.scale(mat3.transformVector(linear, t), -1), linear);
  const numeric = mat4.invert(M);
  const product = mat4.multiply(M, inverse);
  const det = mat3.determinant(mat4.linearPart(M));
  return {
    M,
    det,
    inverse,
    numeric,
    inverseError: maxAbsDiff(inverse, numeric),
    product,
    productError: maxAbsDiff(product, IDENTITY4),
    reflection: det < 0,
  };
}

/**
 * Where R carries t: about its axis n, on the circle of centre (t·n) n; and whether it stays (TR = RT), at the digits
 * printed.
 */
function orbit(
  q: Quat,
  angleRad: number,
  trans: Vec3,
  Rt: Vec3,
): Pick<OrderParts, 'commute' | 'axis' | 'centre' | 'radius' | 'chord' | 'digits'> {
  const v: Vec3 = q[3] < 0 ? [-q[0], -q[1], -q[2]] : [q[0], q[1], q[2]];
  const sin = vec3.length(v);
  const axis: Vec3 = sin === 0 ? [0, 0, 1] : vec3.scale(v, 1 / sin);
  const centre = vec3.scale(axis, vec3.dot(trans, axis));
  const radius = vec3.length(vec3.sub(trans, centre));
  const chord = vec3.length(vec3.sub(Rt, trans));
  const length = vec3.length(trans);
  const apart = digitsApart(trans, Rt, VECTOR_DIGITS, MAX_VECTOR_DIGITS);
  const commute: Commute =
    length === 0
      ? 'zero'
      : angleRad <= COMMUTE_TOLERANCE
        ? 'identity'
        : radius <= COMMUTE_TOLERANCE * length
          ? 'axis'
          : apart === null
            ? 'digits'
            : null;
  return { commute, axis, centre, radius, chord, digits: commute === null ? apart! : VECTOR_DIGITS };
}

/**
 * The lecture's three affine exercises on the exercises page, in numbers and then as formulas: the sheet this page
 * links to.
 */
export const LECTURE_EXERCISES = [
  'rotate-about-point',
  'rotate-about-barycenter',
  'inverse-srt',
  'rotate-about-point-expr',
  'rotate-about-barycenter-expr',
  'inverse-srt-expr',
] as const;

/** Each mode's lanes: TR and RT side by side, or the one M of the mode, as its steps. */
function lanesOf(mode: Mode, q: Quat, trans: Vec3, s: number, p0: Vec3, barycenter: Vec3): Lane[] {
  const minus = (v: Vec3) => vec3.scale(v, -1);
  const I = mat4.identity();
  return mode === 'order'
    ? [
        lane('m1', I, [
          { kind: 'rotate', q, name: 'R' },
          { kind: 'translate', v: trans, name: 'T' },
        ]),
        lane('m2', I, [
          { kind: 'translate', v: trans, name: 'T' },
          { kind: 'rotate', q, name: 'R' },
        ]),
      ]
    : mode === 'pivot'
      ? [
          lane('pivot', I, [
            { kind: 'translate', v: minus(p0), name: 'Tminusp0' },
            { kind: 'rotate', q, name: 'R' },
            { kind: 'translate', v: p0, name: 'Tp0' },
          ]),
        ]
      : mode === 'barycenter'
        ? [
            lane('barycenter', mat4.fromTranslation(trans), [
              { kind: 'translate', v: minus(barycenter), name: 'Tminusbar' },
              { kind: 'rotate', q, name: 'R' },
              { kind: 'translate', v: barycenter, name: 'Tbar' },
            ]),
          ]
        : [
            lane('inverse', I, [
              { kind: 'scale', s, name: 'S' },
              { kind: 'rotate', q, name: 'R' },
              { kind: 'translate', v: trans, name: 'T' },
              { kind: 'translate', v: minus(trans), name: 'Tminus' },
              { kind: 'rotate', q: quat.conjugate(q), name: 'Rt' },
              { kind: 'scale', s: 1 / s, name: 'Sinv' },
            ]),
          ];
}

/** Everything but t: scrubbing reuses it (the lanes' paths included). */
const partsOf = memoLast(
  (mode: Mode, convention: EulerConvention, anglesDeg: Vec3, trans: Vec3, s: number, p0: Vec3) => {
    const R = mat3.fromEuler(toRad(anglesDeg), convention);
    const q = quat.fromMat3(R);
    const angleDeg = (2 * Math.atan2(Math.hypot(q[0], q[1], q[2]), Math.abs(q[3]))) / DEG;
    const angleRad = angleDeg * DEG;
    const Rt = mat3.transformVector(R, trans);
    const TR = mat4.compose(trans, R),
      RT = mat4.compose(Rt, R);
    const T = mat4.fromTranslation(trans),
      R4 = mat4.fromMat3(R);
    const order: OrderParts = {
      TR,
      RT,
      Rt,
      ...orbit(q, angleRad, trans, Rt),
      productError: Math.max(maxAbsDiff(mat4.multiply(T, R4), TR), maxAbsDiff(mat4.multiply(R4, T), RT)),
    };
    const pivot = pivotParts(R, q, angleRad, p0);
    const mesh = meshCentres();
    const barycenter = vec3.add(mesh.barycenter, trans),
      boxCentre = vec3.add(mesh.boxCentre, trans);
    const bary: BarycenterParts = {
      ...pivotParts(R, q, angleRad, barycenter),
      mesh,
      barycenter,
      boxCentre,
      distance: vec3.length(vec3.sub(barycenter, boxCentre)),
    };
    const inverse = inverseParts(R, trans, s);
    const lanes = lanesOf(mode, q, trans, s, p0, barycenter);
    const M = mode === 'order' ? TR : mode === 'pivot' ? pivot.M : mode === 'barycenter' ? bary.M : inverse.M;
    const angleDigits = angleRad <= COMMUTE_TOLERANCE ? ANGLE_DIGITS : angleDigitsOf(angleDeg);
    return {
      R,
      q,
      angleDeg,
      angleDigits,
      factors: rotationFactors(convention, anglesDeg),
      order,
      pivot,
      barycenter: bary,
      inverse,
      M,
      lanes,
    };
  },
);

export function derive(state: State): Derived {
  const parts = partsOf(state.mode, state.convention, state.anglesDeg, state.trans, state.s, state.p0);
  const at = parts.lanes.map((l) => stepsProduct(l.steps, state.t));
  const count = parts.lanes[0]!.steps.length;
  return { ...parts, at, phase: { ...phaseAt(count, state.t), count } };
}

/**
 * Every conditional sentence of the page and the predicate that chooses it (a field of Derived), with its tolerance:
 * the view only picks the message named here. Tested at their boundaries against gl-matrix, three.js and the
 * test's own lines in tests/unit/claims-transforms.test.ts.
 */
export const CLAIMS = claims([
  {
    predicate: 'order.commute',
    messages: [
      'transforms.orderHeading',
      'transforms.orderHeadingSame',
      'transforms.orderLeft',
      'transforms.orderLeftSame',
      'transforms.done_order',
      'transforms.done_orderSame',
      'transforms.orderArc',
      'transforms.orderSame',
      'transforms.orderWhy_zero',
      'transforms.orderWhy_identity',
      'transforms.orderWhy_axis',
      'transforms.orderWhy_digits',
    ],
    tolerance:
      'TR = RT when t = 0 exactly; R = I when its angle ≤ COMMUTE_TOLERANCE = 10⁻⁶ rad; t on R’s axis when its distance from the axis ≤ 10⁻⁶ ‖t‖; or t and Rt equal at every decimal up to MAX_VECTOR_DIGITS = 12 (never “≠” between two that read alike)',
  },
  {
    predicate: 'order.digits',
    messages: ['transforms.orderArc'],
    tolerance: 'TR ≠ RT: t and Rt printed with the fewest decimals (VECTOR_DIGITS = 3 … 12) at which they read apart',
  },
  {
    predicate: 'pivot.fixed',
    messages: [
      'transforms.pivotAlone',
      'transforms.pivotFixed_zero',
      'transforms.pivotFixed_identity',
      'transforms.pivotFixed_axis',
      'transforms.pivotFixed_digits',
    ],
    tolerance:
      'as order.commute with p₀ for t: R p₀ = p₀ and M = R when p₀ = 0, R = I (≤ 10⁻⁶ rad), p₀ within 10⁻⁶ ‖p₀‖ of R’s axis, or p₀ and R p₀ equal to 12 decimals',
  },
  {
    predicate: 'pivot.digits',
    messages: ['transforms.pivotAlone'],
    tolerance: 'R p₀ ≠ p₀: both printed with the fewest decimals (3 … 12) at which they read apart',
  },
  {
    predicate: 'angleDigits',
    messages: ['transforms.stepR', 'transforms.stepRt', 'transforms.orderArc'],
    tolerance:
      'R ≠ I (angle > 10⁻⁶ rad): its angle printed with the fewest decimals (1 … 6) at which it does not read 0, in ° and in rad',
  },
  {
    predicate: 'inverse.reflection',
    messages: ['transforms.reflection'],
    tolerance: 'det M = s³ < 0, i.e. s < 0: exact (s is never 0)',
  },
  {
    predicate: 'scaleProblem',
    messages: [
      'transforms.scaleZero',
      'transforms.scaleRange',
      'transforms.reasonScaleZero',
      'transforms.reasonScaleRange',
    ],
    tolerance: 's = 0 exactly; |s| outside [SCALE_MIN, SCALE_MAX] = [0.01, 100]',
  },
]);

// ---- code for three.js: generated here, run against three.js in the unit tests ----

/**
 * A number the reader typed (or the page computed), as code: the URL's shortest exact text, so the code gives M as the
 * page holds it.
 */
const num = (x: number) => urlNumber(x);
const degrees = (deg: number) => (deg === 0 ? '0' : `${num(deg)} * deg`);

/**
 * Code and the matrices it builds: `checks[i].expr` evaluated after `code` is a THREE.Matrix4 equal to
 * `checks[i].matrix`.
 */
export interface Snippet {
  readonly code: string;
  readonly checks: readonly { readonly expr: string; readonly matrix: Mat4 }[];
}

const DEG_LINE = 'const deg = Math.PI / 180;';

/** R as a THREE.Matrix4: a three.js Euler when it has the order, else the product of turns about the axes. */
function threeRotation(convention: EulerConvention, anglesDeg: Vec3): string {
  const twin = threeOrderOf(convention);
  if (twin) {
    const inOrder = twin.reversed ? [anglesDeg[2], anglesDeg[1], anglesDeg[0]] : [...anglesDeg];
    const perAxis = [0, 0, 0];
    [...twin.order].forEach((letter, i) => (perAxis['XYZ'.indexOf(letter)] = inOrder[i]!));
    return `new THREE.Matrix4().makeRotationFromEuler(\n  new THREE.Euler(${perAxis.map(degrees).join(', ')}, '${twin.order}'),\n)`;
  }
  const factors = rotationFactors(convention, anglesDeg);
  if (factors.length === 0) return 'new THREE.Matrix4()';
  return factors
    .map(
      (f, i) =>
        `${i === 0 ? '' : '.multiply('}new THREE.Matrix4().makeRotation${f.axis}(${degrees(f.deg)})${i === 0 ? '' : ')'}`,
    )
    .join('\n  ');
}

const translation = (v: Vec3) => `new THREE.Matrix4().makeTranslation(${v.map(num).join(', ')})`;

/**
 * `a.multiply(b)` is a·b, `a.premultiply(b)` is b·a: the mode's M built both ways where it has several factors. Its
 * comments in the page's language (`t`).
 */
export function productsSnippet(state: State, d: Derived, t: Translate): Snippet {
  const lines = [DEG_LINE, `const R = ${threeRotation(state.convention, state.anglesDeg)};`];
  const minus = (v: Vec3) => vec3.scale(v, -1);
  switch (state.mode) {
    case 'order':
      lines.push(
        `const T = ${translation(state.trans)};`,
        'const TR = T.clone().multiply(R);    // T·R = M₁',
        'const RT = T.clone().premultiply(R); // R·T = M₂',
      );
      return {
        code: lines.join('\n'),
        checks: [
          { expr: 'TR', matrix: d.order.TR },
          { expr: 'RT', matrix: d.order.RT },
        ],
      };
    case 'pivot':
    case 'barycenter': {
      const p = state.mode === 'pivot' ? d.pivot.point : d.barycenter.point;
      const name = state.mode === 'pivot' ? 'p₀' : 'p̄';
      lines.push(
        `// T(${name})·R·T(−${name}), ${t('transforms.codeAsWritten')}`,
        `const M = ${translation(p)}`,
        '  .multiply(R)',
        `  .multiply(${translation(minus(p))});`,
        `// ${t('transforms.codeAsActing')}`,
        `const M2 = ${translation(minus(p))}`,
        '  .premultiply(R)',
        `  .premultiply(${translation(p)});`,
      );
      const M = state.mode === 'pivot' ? d.pivot.M : d.barycenter.M;
      return {
        code: lines.join('\n'),
        checks: [
          { expr: 'M', matrix: M },
          { expr: 'M2', matrix: M },
        ],
      };
    }
    case 'inverse': {
      const s = num(state.s);
      lines.push(
        `const M = ${translation(state.trans)}`,
        '  .multiply(R)',
        `  .multiply(new THREE.Matrix4().makeScale(${s}, ${s}, ${s})); // T·R·S = [sR t; 0 1]`,
        'const inverse = M.clone().invert();',
        `const inverse2 = new THREE.Matrix4().makeScale(1 / ${s}, 1 / ${s}, 1 / ${s})`,
        '  .multiply(R.clone().transpose())',
        `  .multiply(${translation(minus(state.trans))}); // S(1/s)·Rᵀ·T(−t)`,
      );
      return {
        code: lines.join('\n'),
        checks: [
          { expr: 'M', matrix: d.inverse.M },
          { expr: 'inverse', matrix: d.inverse.inverse },
          { expr: 'inverse2', matrix: d.inverse.inverse },
        ],
      };
    }
  }
}

/** The rotation of an Object3D: its Euler when three.js has the order, else its quaternion. */
function objectRotation(name: string, convention: EulerConvention, anglesDeg: Vec3, q: Quat, t: Translate): string {
  const twin = threeOrderOf(convention);
  if (!twin)
    return `${name}.quaternion.set(${q.map(num).join(', ')}); // ${t('transforms.codeNoEulerOrder', { convention })}`;
  const inOrder = twin.reversed ? [anglesDeg[2], anglesDeg[1], anglesDeg[0]] : [...anglesDeg];
  const perAxis = [0, 0, 0];
  [...twin.order].forEach((letter, i) => (perAxis['XYZ'.indexOf(letter)] = inOrder[i]!));
  return `${name}.rotation.set(${perAxis.map(degrees).join(', ')}, '${twin.order}');`;
}

/** Object3D composes matrix = T(position)·R(quaternion)·S(scale): the mode's M, which is always of that form. */
export function object3dSnippet(state: State, d: Derived, t: Translate): Snippet {
  const position = mat4.translationPart(d.M);
  const s = state.mode === 'inverse' ? state.s : 1;
  const code = [
    DEG_LINE,
    'const obj = new THREE.Object3D();',
    `obj.position.set(${position.map(num).join(', ')});`,
    objectRotation('obj', state.convention, state.anglesDeg, d.q, t),
    ...(s === 1 ? [] : [`obj.scale.setScalar(${num(s)});`]),
    `obj.updateMatrix(); // obj.matrix = T·R${s === 1 ? '' : '·S'}`,
  ].join('\n');
  return { code, checks: [{ expr: 'obj.matrix', matrix: d.M }] };
}

/** One local call of an Object3D: each multiplies obj.matrix on the right. */
export type Call =
  | { readonly kind: 'translate'; readonly axis: Axis; readonly amount: number }
  | { readonly kind: 'rotate'; readonly axis: Axis; readonly deg: number };

const translateCalls = (v: Vec3): Call[] =>
  (['X', 'Y', 'Z'] as const)
    .map((axis, i) => ({ kind: 'translate' as const, axis, amount: v[i]! }))
    .filter((c) => c.amount !== 0);
const rotateCalls = (factors: readonly Factor[]): Call[] =>
  factors.map((f) => ({ kind: 'rotate', axis: f.axis, deg: f.deg }));

export interface Chain {
  /** The object's name in the code and its calls, in the code's order (= the product's order). */
  readonly objects: readonly {
    readonly name: string;
    readonly calls: readonly Call[];
    readonly scale: number;
    readonly matrix: Mat4;
    readonly label: 'M' | 'M₁' | 'M₂';
  }[];
}

/** A chain of local calls (translateX, rotateZ…) that builds the mode's M: read left to right, as the product. */
export function chainOf(state: State, d: Derived): Chain {
  const R = rotateCalls(d.factors);
  switch (state.mode) {
    case 'order':
      return {
        objects: [
          { name: 'a', calls: [...translateCalls(state.trans), ...R], scale: 1, matrix: d.order.TR, label: 'M₁' },
          { name: 'b', calls: [...R, ...translateCalls(state.trans)], scale: 1, matrix: d.order.RT, label: 'M₂' },
        ],
      };
    case 'pivot':
    case 'barycenter': {
      const parts = state.mode === 'pivot' ? d.pivot : d.barycenter;
      return {
        objects: [
          {
            name: 'obj',
            calls: [...translateCalls(parts.point), ...R, ...translateCalls(vec3.scale(parts.point, -1))],
            scale: 1,
            matrix: parts.M,
            label: 'M',
          },
        ],
      };
    }
    case 'inverse':
      return {
        objects: [
          {
            name: 'obj',
            calls: [...translateCalls(state.trans), ...R],
            scale: state.s,
            matrix: d.inverse.M,
            label: 'M',
          },
        ],
      };
  }
}

export function chainSnippet(chain: Chain): Snippet {
  const lines = [DEG_LINE];
  for (const o of chain.objects) {
    lines.push(`const ${o.name} = new THREE.Object3D();`);
    for (const c of o.calls)
      lines.push(
        c.kind === 'translate'
          ? `${o.name}.translate${c.axis}(${num(c.amount)});`
          : `${o.name}.rotate${c.axis}(${degrees(c.deg)});`,
      );
    if (o.scale !== 1) lines.push(`${o.name}.scale.setScalar(${num(o.scale)});`);
    lines.push(`${o.name}.updateMatrix(); // ${o.name}.matrix = ${o.label}`);
  }
  return { code: lines.join('\n'), checks: chain.objects.map((o) => ({ expr: `${o.name}.matrix`, matrix: o.matrix })) };
}
