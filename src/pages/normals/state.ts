/**
 * Normals under a model matrix M: the same mesh with its normals transformed by M (wrong) and by
 * N = (M⁻¹)ᵀ (right; when M is singular, the cofactor matrix det(M)·(M⁻¹)ᵀ, which exists for every M).
 * M = K · R_y(θ): K built from scales (its diagonal) and shears (above it), or typed whole as m;
 * the mesh is turned by θ about y first. Everything shown is derived here, purely.
 */
import { mat3, mat4, vec3, type Mat3, type Mat4, type Vec3 } from '../../math';
import { MESH_IDS, meshData, type MeshData, type MeshId } from '../../render/meshes';
import { ParamReader, urlNumbers } from '../../ui/url';
import { wrapDeg } from '../../ui/euler-params';
import { memoLast } from '../../ui/memo';
import { codeNumber, formatMatrix } from '../../ui/readout';
import type { Parsed } from '../../ui/page';
import { DECIMALS, type Lang } from '../../i18n';
import { maxAbs, maxAbsDiff } from '../../ui/numeric';
import { claims } from '../../ui/claims';

export interface State {
  /** K's diagonal: sx, sy, sz. */
  readonly scale: Vec3;
  /** K's entries above the diagonal: xy (row x, column y), xz, yz. */
  readonly shear: Vec3;
  /** The linear part typed whole (row by row): wins over scale and shear when given. */
  readonly m: Mat3 | null;
  /** The turn about y applied first: M = K · R_y(θ). Degrees, within ±180°. */
  readonly turnDeg: number;
  readonly mesh: MeshId;
  /** Flip the front face when det M < 0, as three.js does: off, a renderer culls the mesh's outside. */
  readonly flip: boolean;
  /** The arrows n′ and t′ at a few vertices (off: the shading alone, for a slide). */
  readonly arrows: boolean;
}

export const NEUTRAL_SCALE: Vec3 = [1, 1, 1];
export const NEUTRAL_SHEAR: Vec3 = [0, 0, 0];

export const DEFAULT_STATE: State = {
  scale: [2, 0.5, 1],
  shear: NEUTRAL_SHEAR,
  m: null,
  turnDeg: 0,
  mesh: 'sphere',
  flip: true,
  arrows: true,
};

/** Scales, shears and the entries of m stay within this: the scene shows the mesh at its true size up to ~2. */
export const ENTRY_RANGE = [-10, 10] as const;
export const TURN_URL_RANGE = [-1e4, 1e4] as const;

/** K: scales on the diagonal, shears above it; so x′ = sx·x + xy·y + xz·z, y′ = sy·y + yz·z, z′ = sz·z. */
export function buildK(scale: Vec3, shear: Vec3): Mat3 {
  return mat3.fromRows([
    [scale[0], shear[0], shear[1]],
    [0, scale[1], shear[2]],
    [0, 0, scale[2]],
  ]);
}

/** The linear part before the turn: m when given, else K. */
export const linearOf = (s: State): Mat3 => s.m ?? buildK(s.scale, s.shear);

/** M = L · R_y(θ). */
export function modelOf(s: State): Mat3 {
  return mat3.multiply(linearOf(s), mat3.rotationY((s.turnDeg * Math.PI) / 180));
}

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const [lo, hi] = ENTRY_RANGE;
  const mValues = params.get('m') === null ? null : read.numbers('m', 9, [], lo, hi);
  const m =
    mValues && mValues.length === 9 ? mat3.fromRows([0, 1, 2].map((r) => mValues.slice(3 * r, 3 * r + 3))) : null;
  // with m given, scale and shear are not in use: neutral unless named
  const scale = read.numbers('scale', 3, m ? NEUTRAL_SCALE : DEFAULT_STATE.scale, lo, hi) as unknown as Vec3;
  const shear = read.numbers('shear', 3, m ? NEUTRAL_SHEAR : DEFAULT_STATE.shear, lo, hi) as unknown as Vec3;
  const [turn] = read.numbers('turn', 1, [DEFAULT_STATE.turnDeg], TURN_URL_RANGE[0], TURN_URL_RANGE[1]);
  const mesh = read.oneOf<MeshId>('mesh', MESH_IDS, DEFAULT_STATE.mesh);
  const flip = read.flag('flip', DEFAULT_STATE.flip);
  const arrows = read.flag('arrows', DEFAULT_STATE.arrows);
  return { state: { scale, shear, m, turnDeg: wrapDeg(turn!), mesh, flip, arrows }, ignored: read.ignored };
}

/** m when given (scale and shear are then not written: m wins), else scale and shear. */
export function serialize(s: State): URLSearchParams {
  const p = new URLSearchParams();
  if (s.m) p.set('m', urlNumbers(s.m));
  else {
    p.set('scale', urlNumbers(s.scale));
    p.set('shear', urlNumbers(s.shear));
  }
  p.set('turn', urlNumbers([s.turnDeg]));
  p.set('mesh', s.mesh);
  p.set('flip', s.flip ? '1' : '0');
  p.set('arrows', s.arrows ? '1' : '0');
  return p;
}

/** A scale or a shear typed: M is built from them again (m dropped). */
export function withBuild(s: State, part: 'scale' | 'shear', values: Vec3): State {
  return { ...s, [part]: values, m: null };
}

/** A whole linear part typed: it wins; scale and shear go back to neutral (they are not in use). */
export function withMatrix(s: State, rows: readonly (readonly number[])[]): State {
  return { ...s, m: mat3.fromRows(rows), scale: NEUTRAL_SCALE, shear: NEUTRAL_SHEAR };
}

/** A set-state naming scale or shear (not m) builds M from them, as their fields do. */
export function applyNamed(_current: State, next: State, named: ReadonlySet<string>): State {
  return (named.has('scale') || named.has('shear')) && !named.has('m') ? { ...next, m: null } : next;
}

export const PRESETS = ['stretch', 'shear', 'rotation', 'uniform', 'mirror', 'flat'] as const;
export type Preset = (typeof PRESETS)[number];

/** A rotation with short exact entries: R_z(53.13°) R_x(53.13°) (cos 0.6, sin 0.8), so MᵀM = I to the last digit. */
const ROTATION_ROWS = [
  [0.6, -0.48, 0.64],
  [0.8, 0.36, -0.48],
  [0, 0.8, 0.6],
];

const PRESET_LINEAR: Record<Preset, Pick<State, 'scale' | 'shear' | 'm'>> = {
  stretch: { scale: [2, 0.5, 1], shear: NEUTRAL_SHEAR, m: null },
  shear: { scale: NEUTRAL_SCALE, shear: [1, 0, 0], m: null },
  rotation: { scale: NEUTRAL_SCALE, shear: NEUTRAL_SHEAR, m: mat3.fromRows(ROTATION_ROWS) },
  uniform: { scale: [1.5, 1.5, 1.5], shear: NEUTRAL_SHEAR, m: null },
  mirror: { scale: [-1.5, 0.75, 1], shear: NEUTRAL_SHEAR, m: null },
  flat: { scale: [1, 1, 0], shear: NEUTRAL_SHEAR, m: null },
};

/** A preset sets the linear part only: θ, the mesh and the winding fix are kept. */
export function withPreset(s: State, preset: Preset): State {
  return { ...s, ...PRESET_LINEAR[preset] };
}

export function presetOf(s: State): Preset | null {
  const same = (a: readonly number[] | null, b: readonly number[] | null) =>
    a === null || b === null ? a === b : a.every((x, i) => x === b[i]);
  return (
    PRESETS.find((p) => {
      const l = PRESET_LINEAR[p];
      return same(l.m, s.m) && (s.m !== null || (same(l.scale, s.scale) && same(l.shear, s.shear)));
    }) ?? null
  );
}

// ---------------------------------------------------------------------------------------------
// Where the home view looks from (src/render/viewport.ts HOME_DIRECTION; a unit test keeps them equal)

const BACK = vec3.normalize([3.2, 2.4, 4.2]);
/** The home view's right and up: the two lanes sit side by side along `right`. */
export const SCREEN_RIGHT: Vec3 = vec3.normalize([BACK[2], 0, -BACK[0]]);
export const SCREEN_UP: Vec3 = vec3.cross(BACK, SCREEN_RIGHT);
/** Towards the camera of the home view: a vertex whose transformed normal points this way is on the visible side. */
export const TOWARDS_VIEWER: Vec3 = BACK;

// ---------------------------------------------------------------------------------------------

/** Degrees per radian: the inverse of src/math's DEG, as a factor (`rad / DEG` may differ in the last bit). */
const DEGREES_PER_RADIAN = 180 / Math.PI;
/** The angle between two vectors, degrees, accurate at 0°, 90° and 180° (atan2 of |a × b| and a · b). */
export function angleDeg(a: Vec3, b: Vec3): number {
  return Math.atan2(vec3.length(vec3.cross(a, b)), vec3.dot(a, b)) * DEGREES_PER_RADIAN;
}

/** a · b of the unit vectors along a and b (the cosine of their angle); NaN when one is zero. */
const unitDot = (a: Vec3, b: Vec3) => vec3.dot(a, b) / (vec3.length(a) * vec3.length(b));

/**
 * A singular M (or its cofactor matrix) sends some normals and tangents to 0, and rounding leaves them at
 * ~1e−17: shorter than this (the matrix over its largest |entry|, unit n) counts as 0. An invertible M sends
 * no vector to 0, however short it comes out (diag(1e−20, 1, 1) makes e_x 1e−20 long): there, only 0 is 0.
 */
const VANISHES = 1e-12;

export type Kind = 'regular' | 'mirror' | 'singular';

export interface Sample {
  readonly index: number;
  readonly p: Vec3;
  readonly n: Vec3;
  /** The tangent at p, ⟂ n, where M n is furthest from perpendicular to M t. */
  readonly t: Vec3;
  readonly Mp: Vec3;
  readonly Mt: Vec3;
  readonly Mn: Vec3;
  /**
   * Where p is drawn (k M p, before the lane's offset); M t, M n and N n (or C n) with M and N (or C) over their
   * largest |entry|: the directions, never under- or overflowed.
   */
  readonly Nn: Vec3;
  /** t′ = M t with M itself (not over its largest entry): the numbers the derivation prints. */
  readonly tPrime: Vec3;
  /** n′ · t′ of the unit vectors, and their angle (degrees): by M, and by N. NaN where a vector vanishes. */
  readonly wrong: { readonly dot: number; readonly angleDeg: number };
  readonly right: { readonly dot: number; readonly angleDeg: number };
  /** |n′ · t′| by M below ZERO_COS (shown 0.0000): M n is normal at this vertex. */
  readonly wrongPerpendicular: boolean;
  /** The decimals that show the angle by M below 90° when it is not perpendicular (null: "< 90°"; see digitsBelow). */
  readonly wrongDigits: number | null;
}

/** What the special-cases card says about this M (one sentence, chosen by the predicates of CLAIMS). */
export type CaseHere =
  'singular' | 'rotation' | 'orthogonalMirror' | 'uniform' | 'eigenCube' | 'eigen' | 'nearlyEigen' | 'general';

export interface Derived {
  readonly mesh: MeshData;
  readonly M: Mat3;
  readonly det: number;
  readonly kind: Kind;
  /** (M⁻¹)ᵀ, null when M is singular. */
  readonly N: Mat3 | null;
  /** The cofactor matrix det(M)·(M⁻¹)ᵀ: defined for every M. */
  readonly C: Mat3;
  /** The right lane's normal matrix: N, or C when M is singular. */
  readonly rightNormal: Mat3;
  /** Nᵀ M (= I), or Cᵀ M (= det M · I) when singular; and the wrong choice's Mᵀ M. */
  readonly NtM: Mat3;
  readonly MtM: Mat3;
  /** Mᵀ M = c I (M a rotation or a reflection times a uniform scale √c): c, else null. N = M / c then. */
  readonly similarity: number | null;
  /** √c, computed without under- or overflow (c itself may underflow: 1e−300 I): the uniform scale s of M = s Q. */
  readonly uniformScale: number | null;
  /** Largest entry of |N − M|: how far M is from its own normal matrix (0 for a rotation). */
  readonly nMinusM: number | null;
  /** The largest angle between M n and N n over all vertices, and where: null when none has both. */
  readonly maxError: { readonly deg: number; readonly index: number; readonly Mp: Vec3 } | null;
  /** Vertices where M n or N n vanishes (a singular M): left out of the largest error. */
  readonly vanished: number;
  readonly samples: readonly Sample[];
  /**
   * The scene: both lanes draw k·M (k fits a large or a tiny M into the view), moved by ∓offset along the screen's
   * right.
   */
  readonly layout: {
    readonly k: number;
    readonly offset: Vec3;
    readonly halfHeight: number;
    readonly halfWidth: number;
    readonly box: { readonly min: Vec3; readonly max: Vec3 };
  };
  /**
   * The right lane's uModel (4×4, row by row), its (uModel⁻¹)ᵀ (null when singular) and w of (uModel⁻¹)ᵀ (n, 0) at
   * sample 1.
   */
  /** What both lanes draw: k · M, computed without under- or overflow. */
  readonly drawn: Mat3;
  /**
   * The lanes' normal matrices as the shader gets them: M and N (or C), each over its largest |entry| (the same
   * directions).
   */
  readonly laneNormals: { readonly wrong: Mat3; readonly right: Mat3 };
  readonly model4: Mat4;
  readonly model4NormalT: Mat4 | null;
  readonly w: number | null;
  /**
   * Singular M of rank 2: the unit normal of the plane it flattens onto (C's columns lie along it); null otherwise or
   * when C = 0.
   */
  readonly plane: Vec3 | null;
  /** What the page may claim, decided from the numbers (the predicates of CLAIMS). */
  readonly claims: {
    /**
     * M invertible: (M n)·(N n) = nᵀ Mᵀ (M⁻¹)ᵀ n = n · n > 0, under 90° (det < 0 too). Singular: (M n)·(C n) = det(M) n
     * · n = 0, exactly 90°.
     */
    readonly wrongVsRight: 'under90' | 'exactly90';
    /**
     * Under 90°: the decimals that show the largest error below 90° (null: none up to MAX_BOUND_DIGITS, "< 90°" is
     * shown).
     */
    readonly maxErrorDigits: number | null;
    /** At arrow 1, |cos(M n, M t)| < ZERO_COS (shown 0.0000): M n is normal there (n is an eigenvector of Mᵀ M). */
    readonly wrongNormalAtFirst: boolean;
    /** The largest error is below NO_ERROR_DEG (shown 0.00°). */
    readonly noVisibleError: boolean;
    /**
     * Every normal of the mesh is an eigenvector of Mᵀ M (M as shown, the turn included), to EIGEN_TOLERANCE: M n ∥ N n
     * everywhere.
     */
    readonly eigenNormals: boolean;
    /** The special case this M is. */
    readonly caseHere: CaseHere;
    /** The note under (M n)ᵀ(M t): M similar (Mᵀ M = s² I), M n normal at arrow 1 all the same, or not normal there. */
    readonly wrongNote: 'similar' | 'normalHere' | 'notNormal';
    /** Both lanes are drawn at k·M with k ≠ 1 (a large or a tiny M fitted into the view). */
    readonly drawnScaled: boolean;
    /** Singular M of rank 2 (C ≠ 0: a plane's normal) or rank ≤ 1 (C = 0: no normal left). */
    readonly flattened: 'plane' | 'lineOrPoint' | null;
  };
}

/** How many arrows each lane shows. */
export const SAMPLE_COUNT = 5;
/**
 * The transformed mesh is drawn at its size up to this radius, scaled down beyond (normals do not change under a
 * uniform scale).
 */
const FIT_RADIUS = 2.2;
/** Room between the two lanes (the arrows stick out of the mesh). */
const LANE_GAP = 0.7;

/**
 * The tangent ⟂ n where the wrong normal M n is furthest from perpendicular to M t (36 directions of the tangent
 * plane).
 */
function worstTangent(M: Mat3, n: Vec3, zero: number): Vec3 {
  // a tangent M sends to (nearly) 0 has no direction: it is not a candidate (a flattening M)
  const cosine = (a: Vec3, b: Vec3) => (vec3.length(b) > zero ? unitDot(a, b) : NaN);
  const e1 = vec3.normalize(vec3.anyPerpendicular(n));
  const e2 = vec3.cross(n, e1);
  const Mn = mat3.transformVector(M, n);
  let best = e1,
    worst = -1;
  for (let i = 0; i < 36; i++) {
    const a = (i * Math.PI) / 36;
    const t = vec3.add(vec3.scale(e1, Math.cos(a)), vec3.scale(e2, Math.sin(a)));
    const c = Math.abs(cosine(Mn, mat3.transformVector(M, t)));
    if (c > worst + 1e-12) {
      worst = c;
      best = t;
    }
  }
  // the sign that makes the angle between M n and M t at most 90°: its distance from 90° is the lie
  return cosine(Mn, mat3.transformVector(M, best)) < 0 ? vec3.scale(best, -1) : best;
}

/** Vertices on the visible side (N n towards the viewer), spread apart: farthest-point sampling of M p. */
function pickSamples(Mp: readonly Vec3[], Nn: readonly Vec3[], zero: number): number[] {
  const facing = (i: number) => {
    const l = vec3.length(Nn[i]!);
    return l > zero ? vec3.dot(Nn[i]!, TOWARDS_VIEWER) / l : -1;
  };
  // well inside the visible side (arrows seen, not edge-on), else as far as it goes
  const all = Mp.map((_, i) => i);
  let candidates = all.filter((i) => facing(i) > 0.6);
  if (candidates.length < SAMPLE_COUNT) candidates = all.filter((i) => facing(i) > 0.2);
  if (candidates.length < SAMPLE_COUNT) candidates = all.filter((i) => facing(i) > 0);
  if (candidates.length === 0) return [];
  const first = candidates.reduce((a, b) => (facing(b) > facing(a) + 1e-12 ? b : a));
  const chosen = [first];
  const nearest = candidates.map((i) => vec3.length(vec3.sub(Mp[i]!, Mp[first]!)));
  while (chosen.length < Math.min(SAMPLE_COUNT, candidates.length)) {
    let at = 0;
    nearest.forEach((d, j) => {
      if (d > nearest[at]! + 1e-12) at = j;
    });
    if (!(nearest[at]! > 1e-9)) break; // the rest coincide with those chosen (a flattened or zero M)
    const pick = candidates[at]!;
    chosen.push(pick);
    candidates.forEach((i, j) => {
      nearest[j] = Math.min(nearest[j]!, vec3.length(vec3.sub(Mp[i]!, Mp[pick]!)));
    });
  }
  return chosen;
}

const transposeTimes = (a: Mat3, b: Mat3) => mat3.multiply(mat3.transpose(a), b);

/** Mᵀ M = c I to rounding: c, else null. */
function similarityOf(MtM: Mat3): number | null {
  const c = (MtM[0]! + MtM[4]! + MtM[8]!) / 3;
  if (!(c > 0)) return null;
  return maxAbsDiff(
    MtM,
    mat3.fromRows([
      [c, 0, 0],
      [0, c, 0],
      [0, 0, c],
    ]),
  ) <=
    SIMILAR_TOLERANCE * c
    ? c
    : null;
}

/** The largest |entry| (0 for the zero matrix). */
/**
 * m over its largest |entry|: the same directions (a positive factor), entries within ±1, so nothing under- or
 * overflows.
 */
const unitScaled = (m: Mat3): Mat3 => {
  const s = maxAbs(m);
  return s > 0 ? mat3.fromRows(mat3.toRows(m).map((r) => r.map((x) => x / s))) : m;
};

/** A cosine below this shows as 0.0000 (4 decimals): M n then counts as normal, and is not called "≠ 0". */
export const ZERO_COS = 5e-5;
/** An angle below this shows as 0.00°: no error is claimed. */
export const NO_ERROR_DEG = 0.005;
/**
 * Mᵀ M = c I when its largest distance from c I is at most this times c (rounding of a product of unit-sized entries).
 */
export const SIMILAR_TOLERANCE = 1e-12;
/** A similarity with |c − 1| ≤ this is orthogonal: a rotation, or a rotation and a mirror. */
export const ORTHOGONAL_TOLERANCE = 1e-12;
/**
 * n is an eigenvector of Mᵀ M when |Mᵀ M n × n| ≤ this · |Mᵀ M n| (n unit; M over its largest entry): rounding only.
 */
export const EIGEN_TOLERANCE = 1e-9;
/** The most decimals a bounded angle is shown with; beyond, "< 90°" is written (an angle within 10⁻⁶° of 90°). */
export const MAX_BOUND_DIGITS = 6;
/** The decimals the table and the largest error are shown with, when nothing forces more: their role's. */
export const ANGLE_DIGITS = DECIMALS.angleFine;

/**
 * The decimals (at least `min`) that show `deg` strictly below `boundDeg`, both as formatAngle writes it in degrees
 * (`d` decimals) and in radians (`d + 2`): 89.998° shown as 90.00° beside "less than 90°" would be false at the
 * digits shown. null when none up to MAX_BOUND_DIGITS does (the value is then written "< bound").
 */
export function digitsBelow(deg: number, boundDeg: number, min: number): number | null {
  if (!(deg < boundDeg)) return deg > boundDeg || Number.isNaN(deg) ? min : null;
  for (let d = min; d <= MAX_BOUND_DIGITS; d++) {
    if (
      Number(deg.toFixed(d)) < boundDeg &&
      Number(((deg * Math.PI) / 180).toFixed(d + 2)) < (boundDeg * Math.PI) / 180
    )
      return d;
  }
  return null;
}

/** Every normal an eigenvector of A (= Mᵀ M over a positive factor): A n ∥ n, to EIGEN_TOLERANCE. */
function normalsAreEigenvectors(A: Mat3, normals: readonly Vec3[]): boolean {
  return normals.every((n) => {
    const An = mat3.transformVector(A, n);
    return vec3.length(vec3.cross(An, n)) <= EIGEN_TOLERANCE * vec3.length(An);
  });
}
/**
 * A mesh drawn smaller than this radius is scaled up to it (a tiny M: 1e−300 I is a uniform scale, the normals do not
 * change).
 */
const MIN_RADIUS = 0.5;

/** M's normal matrix N = (M⁻¹)ᵀ (null when M is singular), its cofactor matrix C, and which one the right lane uses. */
function normalMatricesOf(M: Mat3): Pick<Derived, 'det' | 'kind' | 'N' | 'C' | 'rightNormal'> {
  const det = mat3.determinant(M);
  // mat3.normalMatrix decides, with its scale-free test (|det| against the rows' lengths): a tiny but
  // well-shaped M inverts, a flat one throws, and then the cofactor matrix takes over
  let N: Mat3 | null;
  try {
    N = mat3.normalMatrix(mat4.fromMat3(M));
  } catch (e) {
    if (!(e instanceof RangeError)) throw e;
    N = null;
  }
  const C = mat3.cofactor(M);
  const kind: Kind = N === null ? 'singular' : det < 0 ? 'mirror' : 'regular';
  return { det, kind, N, C, rightNormal: N ?? C };
}

/**
 * Directions and shapes from M and its normal matrix scaled to entries within ±1 (any M, no under- or overflow),
 * and what both lanes draw: drawn = kUnit · unitM = k · M, fitted into the view, larger than MIN_RADIUS and smaller
 * than FIT_RADIUS.
 */
function drawnOf(mesh: MeshData, M: Mat3, N: Mat3 | null) {
  const scaleM = maxAbs(M);
  const unitM = unitScaled(M);
  const unitRight = unitScaled(N ?? mat3.cofactor(unitM));
  const radius = Math.max(...mesh.positions.map((p) => vec3.length(mat3.transformVector(unitM, p))));
  const trueRadius = radius * scaleM; // may over- or underflow: it is only compared
  const kUnit =
    trueRadius > FIT_RADIUS
      ? FIT_RADIUS / radius
      : radius > 0 && trueRadius < MIN_RADIUS
        ? MIN_RADIUS / radius
        : radius > 0
          ? scaleM
          : 1;
  const k = scaleM > 0 ? kUnit / scaleM : 1;
  const drawn = mat3.fromRows(mat3.toRows(unitM).map((r) => r.map((x) => kUnit * x)));
  return { scaleM, unitM, unitRight, k, drawn };
}

/** Every vertex drawn: where (k M p), and its normal by M and by N (or C), each matrix over its largest entry. */
interface Drawn {
  readonly mesh: MeshData;
  readonly M: Mat3;
  readonly unitM: Mat3;
  readonly Mp: readonly Vec3[];
  readonly Mn: readonly Vec3[];
  readonly Nn: readonly Vec3[];
  /** Shorter than this is 0: 0 for an invertible M, VANISHES for a singular one. */
  readonly zero: number;
}

/** The largest angle between M n and N n, over the vertices where neither vanishes, and how many vanish. */
function largestErrorOf({ Mp, Mn, Nn, zero }: Drawn): Pick<Derived, 'maxError' | 'vanished'> {
  let maxError: Derived['maxError'] = null;
  let vanished = 0;
  Mn.forEach((a, i) => {
    const b = Nn[i]!;
    if (!(vec3.length(a) > zero) || !(vec3.length(b) > zero)) {
      vanished++;
      return;
    }
    const deg = angleDeg(a, b);
    if (!maxError || deg > maxError.deg) maxError = { deg, index: i, Mp: Mp[i]! };
  });
  return { maxError: maxError as Derived['maxError'], vanished }; // assigned in the forEach: TypeScript still sees null
}

/** One arrow's vertex: its tangent where M is worst, both normals against M t. */
function sampleAt(i: number, { mesh, M, unitM, Mp, Mn, Nn, zero }: Drawn): Sample {
  const n = mesh.normals[i]!;
  const t = worstTangent(unitM, n, zero);
  const Mt = mat3.transformVector(unitM, t);
  const pair = (nPrime: Vec3) =>
    vec3.length(nPrime) > zero && vec3.length(Mt) > zero
      ? { dot: unitDot(nPrime, Mt), angleDeg: angleDeg(nPrime, Mt) }
      : { dot: NaN, angleDeg: NaN };
  const wrong = pair(Mn[i]!);
  const wrongPerpendicular = Math.abs(wrong.dot) < ZERO_COS;
  return {
    index: i,
    p: mesh.positions[i]!,
    n,
    t,
    Mp: Mp[i]!,
    Mt,
    Mn: Mn[i]!,
    Nn: Nn[i]!,
    tPrime: mat3.transformVector(M, t),
    wrong,
    right: pair(Nn[i]!),
    wrongPerpendicular,
    wrongDigits: wrongPerpendicular ? ANGLE_DIGITS : digitsBelow(wrong.angleDeg, 90, ANGLE_DIGITS),
  };
}

/** The two lanes side by side along the screen's right, ∓offset apart; the drawn mesh's extent and box. */
function layoutOf(Mp: readonly Vec3[], k: number): Derived['layout'] {
  const halfWidth = Math.max(...Mp.map((p) => Math.abs(vec3.dot(p, SCREEN_RIGHT))));
  const halfHeight = Math.max(...Mp.map((p) => Math.abs(vec3.dot(p, SCREEN_UP))));
  const offset = vec3.scale(SCREEN_RIGHT, Math.max(halfWidth, 0.6) + LANE_GAP / 2);
  const box = {
    min: [0, 1, 2].map((i) => Math.min(...Mp.map((p) => p[i]!))) as unknown as Vec3,
    max: [0, 1, 2].map((i) => Math.max(...Mp.map((p) => p[i]!))) as unknown as Vec3,
  };
  return { k, offset, halfHeight, halfWidth, box };
}

/**
 * (uModel⁻¹)ᵀ = [A⁻ᵀ 0; −(A⁻¹t)ᵀ 1] with A = k M, A⁻ᵀ = N / k: from N, no 4×4 inverse to fail; null when
 * its entries overflow (an M whose rows are 10³⁰⁰ apart: A⁻ᵀ has no floating-point value).
 */
function normalModelOf(N: Mat3, k: number, offset: Vec3): Mat4 | null {
  const AinvT = mat3.toRows(N).map((r) => r.map((x) => x / k));
  const last = [0, 1, 2].map(
    (c) => -(AinvT[0]![c]! * offset[0] + AinvT[1]![c]! * offset[1] + AinvT[2]![c]! * offset[2]),
  );
  const rows = [
    [...AinvT[0]!, 0],
    [...AinvT[1]!, 0],
    [...AinvT[2]!, 0],
    [...last, 1],
  ];
  return rows.flat().every(Number.isFinite) ? mat4.fromRows(rows) : null;
}

/** A singular M of rank 2: the unit normal of the plane it flattens onto, along C's longest column. */
function planeOf(unitM: Mat3, kind: Kind): Vec3 | null {
  const unitC = mat3.cofactor(unitM);
  const columns = [0, 1, 2].map((c): Vec3 => [unitC[c]!, unitC[3 + c]!, unitC[6 + c]!]);
  const longest = columns.reduce((a, b) => (vec3.length(b) > vec3.length(a) ? b : a));
  return kind === 'singular' && vec3.length(longest) > VANISHES ? vec3.normalize(longest) : null;
}

/** The special case this M is (see CLAIMS). */
function caseHereOf(o: {
  kind: Kind;
  det: number;
  similarity: number | null;
  eigenNormals: boolean;
  noVisibleError: boolean;
  meshId: MeshId;
}): CaseHere {
  if (o.kind === 'singular') return 'singular';
  if (o.similarity !== null && Math.abs(o.similarity - 1) <= ORTHOGONAL_TOLERANCE)
    return o.det > 0 ? 'rotation' : 'orthogonalMirror';
  if (o.similarity !== null) return 'uniform';
  if (o.eigenNormals) return o.meshId === 'cube' ? 'eigenCube' : 'eigen';
  return o.noVisibleError ? 'nearlyEigen' : 'general';
}

const deriveFor = memoLast((M: Mat3, meshId: MeshId): Derived => {
  const mesh = meshData(meshId);
  const { det, kind, N, C, rightNormal } = normalMatricesOf(M);
  const { scaleM, unitM, unitRight, k, drawn } = drawnOf(mesh, M, N);
  const vertices: Drawn = {
    mesh,
    M,
    unitM,
    Mp: mesh.positions.map((p) => mat3.transformVector(drawn, p)),
    Mn: mesh.normals.map((n) => mat3.transformVector(unitM, n)),
    Nn: mesh.normals.map((n) => mat3.transformVector(unitRight, n)),
    zero: N ? 0 : VANISHES,
  };
  const { maxError, vanished } = largestErrorOf(vertices);
  const samples = pickSamples(vertices.Mp, vertices.Nn, vertices.zero).map((i) => sampleAt(i, vertices));
  const layout = layoutOf(vertices.Mp, k);
  const model4NormalT = N ? normalModelOf(N, k, layout.offset) : null;
  const first = samples[0];
  const w =
    model4NormalT && first
      ? model4NormalT[12]! * first.n[0] + model4NormalT[13]! * first.n[1] + model4NormalT[14]! * first.n[2]
      : null;
  const plane = planeOf(unitM, kind);

  const unitMtM = transposeTimes(unitM, unitM);
  const similarUnit = similarityOf(unitMtM);
  const similarity = similarUnit === null ? null : similarUnit * scaleM * scaleM;
  const noVisibleError = maxError !== null && maxError.deg < NO_ERROR_DEG;
  // eigenvectors of Mᵀ M make M n ∥ N n: only a mesh with no visible error can have them (and only then is it worth the
  // loop)
  const eigenNormals =
    N !== null && similarUnit === null && noVisibleError && normalsAreEigenvectors(unitMtM, mesh.normals);
  const caseHere = caseHereOf({ kind, det, similarity, eigenNormals, noVisibleError, meshId });
  const wrongNormalAtFirst = !!first && first.wrongPerpendicular;
  return {
    mesh,
    M,
    det,
    kind,
    N,
    C,
    rightNormal,
    plane,
    NtM: transposeTimes(rightNormal, M),
    MtM: transposeTimes(M, M),
    similarity,
    uniformScale: similarUnit === null ? null : Math.sqrt(similarUnit) * scaleM,
    nMinusM: N ? maxAbsDiff(N, M) : null,
    maxError,
    vanished,
    samples,
    layout,
    drawn,
    laneNormals: { wrong: unitM, right: unitRight },
    model4: mat4.compose(layout.offset, drawn),
    model4NormalT,
    w,
    claims: {
      wrongVsRight: N ? 'under90' : 'exactly90',
      maxErrorDigits: maxError && N ? digitsBelow(maxError.deg, 90, ANGLE_DIGITS) : ANGLE_DIGITS,
      wrongNormalAtFirst,
      noVisibleError,
      eigenNormals,
      caseHere,
      wrongNote: similarity !== null ? 'similar' : wrongNormalAtFirst ? 'normalHere' : 'notNormal',
      drawnScaled: k !== 1,
      flattened: kind !== 'singular' ? null : plane ? 'plane' : 'lineOrPoint',
    },
  };
});

export function derive(s: State): Derived {
  return deriveFor(modelOf(s), s.mesh);
}

/**
 * Every conditional sentence of the page and the predicate that chooses it (a field of Derived['claims'] or of a
 * sample), with its tolerance: the view only picks the message named here. Tested at their boundaries against
 * three.js and the test's own lines in tests/unit/claims-normals.test.ts.
 */
export const CLAIMS = claims([
  {
    predicate: 'claims.wrongVsRight',
    messages: ['normals.neverPast90', 'normals.exactly90'],
    tolerance:
      'M singular when mat3.normalMatrix refuses it: |det M| ≤ 10⁻¹⁴ × the product of its rows’ lengths (scale-free); then the cofactor matrix, and exactly 90°',
  },
  {
    predicate: 'claims.maxErrorDigits',
    messages: ['normals.maxError', 'normals.hereGeneral', 'normals.neverPast90'],
    tolerance:
      'under 90°, the largest error is shown with the fewest decimals (2…6) that read strictly below 90° in ° and in rad (89.998° as 89.998°); none: “< 90.00°”',
  },
  {
    predicate: 'samples[i].wrongPerpendicular, samples[i].wrongDigits',
    messages: ['normals.tableCaption'],
    tolerance:
      '|cos(M n, M t)| < ZERO_COS = 5·10⁻⁵ (shown 0.0000) is perpendicular; otherwise ∠ by M is shown with the decimals that keep it below 90°',
  },
  {
    predicate: 'claims.wrongNote',
    messages: ['normals.wrongNoteSimilar', 'normals.wrongNoteHere', 'normals.wrongNote'],
    tolerance:
      'similar: ‖Mᵀ M − c I‖max ≤ SIMILAR_TOLERANCE = 10⁻¹² c (M over its largest entry); normal at arrow 1: |cos(M n, M t)| < ZERO_COS = 5·10⁻⁵',
  },
  {
    predicate: 'claims.caseHere',
    messages: [
      'normals.hereSingular',
      'normals.hereRotation',
      'normals.hereOrthogonalMirror',
      'normals.hereUniform',
      'normals.hereGeneralNoError',
      'normals.hereEigen',
      'normals.hereNearlyEigen',
      'normals.hereGeneral',
    ],
    tolerance:
      'orthogonal: similar with |c − 1| ≤ ORTHOGONAL_TOLERANCE = 10⁻¹², rotation if det > 0; eigen: |Mᵀ M n × n| ≤ EIGEN_TOLERANCE = 10⁻⁹ |Mᵀ M n| for every normal n of the mesh (the cube’s clause only on the cube); nearly: largest error < NO_ERROR_DEG = 0.005°',
  },
  {
    predicate: 'claims.drawnScaled',
    messages: ['normals.drawnAt'],
    tolerance: 'k ≠ 1 exactly (k = 1 whenever M’s mesh fits between radii 0.5 and 2.2)',
  },
  {
    predicate: 'kind',
    messages: [
      'normals.stageSingular',
      'normals.stageMirror',
      'normals.stageMirrorUnfixed',
      'normals.mirrorNow',
      'normals.mirrorNot',
      'normals.mirrorSingular',
    ],
    tolerance: 'singular as claims.wrongVsRight; mirror: det M < 0, no tolerance (an invertible M has det ≠ 0)',
  },
  {
    predicate: 'claims.flattened',
    messages: ['normals.singularNow', 'normals.singularRank1', 'normals.singularNot'],
    tolerance:
      'rank 2 when a column of the cofactor matrix of M over its largest entry is longer than VANISHES = 10⁻¹²; rank ≤ 1 otherwise',
  },
  {
    predicate: 'maxError',
    messages: ['normals.maxErrorNone'],
    tolerance:
      'no vertex whose M n and N n (or C n) are both longer than VANISHES = 10⁻¹² (singular M; 0 for an invertible one)',
  },
]);

// ---------------------------------------------------------------------------------------------
// What the shader and the libraries take

/**
 * A 3×3 (row by row) as GLSL and WebGL take it: column by column (uniformMatrix3fv, mat3(…), three.js
 * Matrix3.elements).
 */
export function glslMat3(m: Mat3): number[] {
  return [0, 1, 2].flatMap((c) => [m[c]!, m[3 + c]!, m[6 + c]!]);
}

/** The lecture's GLSL. */
export const GLSL_LECTURE =
  'mat4 normalTransform = transpose(inverse(Model));\nvec4 normal = normalTransform * vec4(vertex_normal, 0.0);';
/** What to write instead of the lecture's GLSL (a mat3, .xyz kept, normalized), its comments in the page's language. */
export function glslFixed(lang: Lang): string {
  const once = lang === 'fr' ? 'calculée une fois par objet, sur le CPU :' : 'computed once per draw, on the CPU:';
  return `// ${once}\n// transpose(inverse(mat3(Model)))\nuniform mat3 uNormalMatrix;\n\nvec3 n = normalize(uNormalMatrix * vertex_normal);`;
}

/** The uniform of the right lane for this M: the numbers the page hands to the shader (GLSL mat3, column by column). */
export function uniformSnippet(d: Derived, lang: Lang): string {
  const comment =
    lang === 'fr' ? 'uNormalMatrix pour cette M, écrite en GLSL' : 'uNormalMatrix for this M, as GLSL writes it';
  return `// ${comment}\n${formatMatrix(mat3.toRows(d.rightNormal), 'glsl', 'en')}`;
}

/**
 * three.js: getNormalMatrix of the model matrix, and the Matrix3 it gives for this M (null when singular: three.js
 * gives zeros).
 */
export function threeSnippet(d: Derived, lang: Lang): string {
  const call = 'const normalMatrix = new THREE.Matrix3()\n  .getNormalMatrix(mesh.matrixWorld);';
  if (!d.N) {
    return `${call}\n// ${lang === 'fr' ? 'M est singulière : Matrix3.invert() donne la matrice nulle, toutes les normales sont perdues' : 'M is singular: Matrix3.invert() gives the zero matrix, every normal is lost'}`;
  }
  const rows = mat3.toRows(d.N).map((r) => `//   ${r.map(codeNumber).join(', ')}`);
  return `${call}\n// ${lang === 'fr' ? 'pour cette M :' : 'for this M:'} normalMatrix.set(\n${rows.join(',\n')}\n// );`;
}
