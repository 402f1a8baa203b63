/**
 * The ArcBall page: the lecture's ProjectionArcBall of two cursor positions p1, p2 (normalized screen
 * units: the unit circle is the ball, y up) and the rotation between their projections; an object
 * turned by dragging it, incrementally (the trackball) or by (θ, φ) from the cursor (the spherical
 * camera); and a closed gesture played through both, to measure the trackball's twist drift.
 * The screen here is the world's plane z = 0 seen from +z: x right, y up, z towards the viewer.
 * Everything shown is derived here, purely.
 */
import { arcball, camera, DEG, mat3, mat4, quat, vec3, type Quat, type Vec2, type Vec3 } from '../../math';
import { DECIMALS } from '../../i18n';
import { angleAboutDeg, axisOf } from '../../ui/quat-params';
import { arcballStep } from '../../render/arcball-control';
import { ParamReader, snapNoise, urlNumbers } from '../../ui/url';
import type { Parsed } from '../../ui/page';
import { memoLast } from '../../ui/memo';
import { claims } from '../../ui/claims';

/** How a drag turns the object: the lecture's ArcBall move by move; (θ, φ) or Shoemake's turn, from the press. */
export type Mode = 'arcball' | 'spherical' | 'shoemake';
export const MODES: readonly Mode[] = ['arcball', 'spherical', 'shoemake'];
/** The closed gestures: a circle about the ball's centre, a square, and left-right-left strokes. */
export type Gesture = 'circle' | 'square' | 'lrl';
export const GESTURES: readonly Gesture[] = ['circle', 'square', 'lrl'];

export interface State {
  readonly p1: Vec2;
  readonly p2: Vec2;
  /** The object's orientation, kept as typed (any non-zero length; turned by q/‖q‖). */
  readonly q: Quat;
  /** The axis the θ slider turns q about: q's own axis, kept through θ = 0 (where q has none). Not in the URL. */
  readonly axis: Vec3;
  /** How a drag of the object turns it. */
  readonly mode: Mode;
  readonly gesture: Gesture;
  /** The gesture's size, in the screen's units (the circle's radius, the square's half side). */
  readonly size: number;
  /** How much of the gesture is played, 0 to 1 (0: the object as q says). */
  readonly t: number;
}

/** A cursor is typed or dragged within this square (screen units): past it the hyperbola is flat. */
export const P_LIMIT = 3;
/** How far the screen is drawn and a cursor dragged (screen units): the hyperbola is nearly flat there. */
export const SCREEN_RADIUS = 1.5;
export const SIZE_RANGE = [0.1, 0.9] as const;
/** The spherical camera's gain: radians of θ or φ per screen unit (the trackball's, at the centre). */
export const SPHERICAL_GAIN = 1;
/** φ is kept this far from the poles, where the spherical camera's frame has no right vector. */
const POLE_MARGIN_RAD = 1 * DEG;
/** Samples of a gesture: the moves a mouse reports along it. */
export const GESTURE_STEPS = 240;
/** The second start of the invariance check: the first, turned 90° about x. */
export const SECOND_START_DEG = 90;
export const SECOND_START: Quat = quat.fromAxisAngle([1, 0, 0], SECOND_START_DEG * DEG);
/**
 * Below this fraction of the largest, a component computed from sin and cos is their rounding (cos 90° = 6 × 10⁻¹⁷): 0.
 * A typed 1e-300 is kept.
 */
const NOISE = 1e-15;
/** ‖q‖ within this of 1 is unit (a typed q with 7 digits is 10⁻⁷ off). */
export const UNIT_TOLERANCE = 1e-6;
/** ‖ProjectionArcBall(p)‖ within this of 1 is 1: its rounding (on the sphere it is exactly 1, on the hyperbola ≥ 1). */
export const LENGTH_TOLERANCE = 1e-12;
/** Below this ‖q̂₁ × q̂₂‖ (the sine of R's angle), R's axis is its rounding: R is the identity to that (rad). */
export const AXIS_TOLERANCE = 1e-9;
/** Shoemake's turn within this of twice the arc (rad) is twice it: their rounding (10⁻¹⁵ rad here). */
export const DOUBLE_TOLERANCE = 1e-9;
/** The arc within this of 90° (rad) is a right angle: Shoemake's turn is a half turn (w = 0 to rounding). */
export const RIGHT_ANGLE_TOLERANCE = 1e-9;
/**
 * What Shoemake's sentence says of a drag p₁ → p₂: no turn (the same direction: no arc, no axis); twice the arc, below
 * a half turn, a half turn (the arc 90°), or past it (w < 0, far on the hyperbola); or the turn alone (only if rounding
 * parted them).
 */
export type ShoemakeCase = 'none' | 'double' | 'halfTurn' | 'pastHalfTurn' | 'turn';
function shoemakeCase(hasAxis: boolean, turnIsDouble: boolean, arcRad: number): ShoemakeCase {
  if (!hasAxis) return 'none';
  if (!turnIsDouble) return 'turn';
  if (Math.abs(arcRad - Math.PI / 2) <= RIGHT_ANGLE_TOLERANCE) return 'halfTurn';
  return arcRad > Math.PI / 2 ? 'pastHalfTurn' : 'double';
}
/** A residual angle (rad) at most this is rounding (the spherical camera's is 6 × 10⁻¹⁷): no axis is shown. */
export const RESIDUAL_TOLERANCE = 1e-9;
/**
 * The fewest and most decimals a distance d (or ‖q‖) is shown with: an entry's in full, more when fewer would cross
 * 1/√2 (or read 1), up to all a double holds.
 */
const D_DIGITS = [DECIMALS.entryFull, 17] as const;

const IDENTITY: Quat = [0, 0, 0, 1];
const rounded = <T extends readonly number[]>(values: T): T => {
  const noise = NOISE * Math.max(...values.map(Math.abs));
  return values.map((x) => (Math.abs(x) < noise ? 0 : x + 0)) as unknown as T; // + 0: as the URL gives it back, −0 is 0
};
/**
 * Numbers computed from a pointer or a key (a ray met with the screen, a product of turns, sin and cos): also without
 * their rounding noise against `scale`, the size of what they were computed from (snapNoise): a press at the centre is
 * 0, not 3.99e-15, and 0.49999999999999994 is 0.5. Never for what was typed: that is kept as typed.
 */
const computed = <T extends readonly number[]>(values: T, scale: number): T =>
  rounded(values).map((x) => snapNoise(x, scale)) as unknown as T;

// about the view axis: the θ slider rolls the object
const DEFAULT_Q: Quat = rounded(quat.fromAxisAngle([0, 0, 1], 30 * DEG));
export const DEFAULT_STATE: State = {
  p1: [-0.3, 0.2],
  p2: [0.75, 0.35], // one on the sphere, one on the hyperbola
  q: DEFAULT_Q,
  axis: axisOf(DEFAULT_Q, [0, 0, 1]),
  mode: 'arcball',
  gesture: 'circle',
  size: 0.5,
  t: 0,
};

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const p1 = read.numbers('p1', 2, DEFAULT_STATE.p1, -P_LIMIT, P_LIMIT) as unknown as Vec2;
  const p2 = read.numbers('p2', 2, DEFAULT_STATE.p2, -P_LIMIT, P_LIMIT) as unknown as Vec2;
  let q = rounded(read.numbers('q', 4, DEFAULT_STATE.q) as unknown as Quat);
  if (!(quat.norm(q) > 0)) {
    read.ignored.push({ name: 'q', reason: { key: 'arcball.reasonZero' } });
    q = DEFAULT_STATE.q;
  }
  const mode = read.oneOf('mode', MODES, DEFAULT_STATE.mode);
  const gesture = read.oneOf('gesture', GESTURES, DEFAULT_STATE.gesture);
  const [size] = read.numbers('size', 1, [DEFAULT_STATE.size], SIZE_RANGE[0], SIZE_RANGE[1]);
  const [t] = read.numbers('t', 1, [DEFAULT_STATE.t], 0, 1);
  return {
    state: { p1, p2, q, axis: axisOf(q, DEFAULT_STATE.axis), mode, gesture, size: size!, t: t! },
    ignored: read.ignored,
  };
}

export function serialize(state: State): URLSearchParams {
  const p = new URLSearchParams();
  p.set('p1', urlNumbers(state.p1));
  p.set('p2', urlNumbers(state.p2));
  p.set('q', urlNumbers(state.q));
  p.set('mode', state.mode);
  p.set('gesture', state.gesture);
  p.set('size', urlNumbers([state.size]));
  p.set('t', urlNumbers([state.t]));
  return p;
}

const FIELDS: Readonly<Record<string, readonly (keyof State)[]>> = {
  p1: ['p1'],
  p2: ['p2'],
  q: ['q', 'axis'],
  mode: ['mode'],
  gesture: ['gesture'],
  size: ['size'],
  t: ['t'],
};

/** A set-state message changes what it names and nothing else: `q` alone keeps p1, p2, the gesture, exactly. */
export function applyNamed(current: State, next: State, named: ReadonlySet<string>): State {
  const changed: Partial<Record<keyof State, unknown>> = {};
  for (const name of named) for (const field of FIELDS[name] ?? []) changed[field] = next[field];
  return { ...current, ...changed } as State;
}

// ---- transitions: every input gives a new state through one of these (pure, tested) ----

const within = (p: Vec2) => p.every((x) => Number.isFinite(x) && Math.abs(x) <= P_LIMIT);

/** p1 or p2 typed (kept as typed): null outside ±P_LIMIT (the field's range; the state stays). */
export function withCursor(state: State, which: 'p1' | 'p2', p: Vec2): State | null {
  return within(p) ? { ...state, [which]: rounded(p) } : null;
}

/** p1 or p2 dragged (computed from the pointer's ray): without the rounding noise; null outside ±P_LIMIT. */
export function withCursorDragged(state: State, which: 'p1' | 'p2', p: Vec2): State | null {
  return within(p) ? { ...state, [which]: computed(p, P_LIMIT) } : null;
}

/** A typed q: null for the zero quaternion (no rotation). The gesture starts again from it. */
export function withQuat(state: State, typed: Quat): State | null {
  const q = rounded(typed);
  if (!(quat.norm(q) > 0) || !q.every(Number.isFinite)) return null;
  return { ...state, q, axis: axisOf(q, state.axis), t: 0 };
}

/** The θ slider: θ about the slider's axis (180° is exactly (n, 0)). */
export function withAngle(state: State, deg: number): State {
  return { ...state, q: computed(quat.fromAxisAngle(state.axis, deg * DEG), 1), t: 0 };
}

/** The object turned by a drag (or the keyboard's cursor): q as the control gives it; the gesture starts again. */
export function withTurn(state: State, next: Quat): State {
  const q = computed(next, 1);
  return { ...state, q, axis: axisOf(q, state.axis), t: 0 };
}

/**
 * Where a drag was pressed: the cursor there and the orientation then (the spherical camera reads its offset from it).
 */
export interface Press {
  readonly from: Vec2;
  readonly q0: Quat;
}

/**
 * The cursor of a drag moved from `last` to `next` (screen units, the screen of this page: z towards
 * the viewer): the ArcBall composes the step's rotation with what was turned before; the spherical
 * camera sets (θ, φ) from the offset since the press.
 */
export function withCursorMove(state: State, press: Press, last: Vec2, next: Vec2): State {
  const q =
    state.mode === 'arcball'
      ? arcballStep(quat.normalize(state.q), last, next, IDENTITY)
      : quat.multiply(turnFromPress(state.mode, press.from, next), press.q0);
  return withTurn(state, q);
}

/**
 * The turn of a drag read from where it was pressed to where the cursor is (screen units), to apply to the
 * orientation at the press: the spherical camera's, or Shoemake's (twice the arc û_press → û). Path-independent.
 */
export function turnFromPress(mode: 'spherical' | 'shoemake', from: Vec2, to: Vec2): Quat {
  return mode === 'spherical' ? sphericalTurn(from, to).turn : arcball.shoemake(from, to);
}

export const withMode = (state: State, mode: Mode): State => ({ ...state, mode });
export const withGesture = (state: State, gesture: Gesture): State => ({ ...state, gesture, t: 0 });
export const withSize = (state: State, size: number): State => ({
  ...state,
  size: Math.min(SIZE_RANGE[1], Math.max(SIZE_RANGE[0], size)),
});
export const withT = (state: State, t: number): State => ({ ...state, t: Math.min(1, Math.max(0, t)) });

// ---- the projection ----

/** The lecture's height of the projection surface at distance d from the centre: the sphere, then the hyperbola. */
export function surfaceHeight(d: number): number {
  return arcball.project([d, 0])[2];
}

/**
 * The fewest decimals (from `min`) at which x, rounded, stays on its side of `bound` (below it, or at
 * least it): a shown d = 0.7071 would read as below 1/√2 = 0.70710678… when d is at or past it.
 */
export function digitsKeeping(x: number, bound: number, [min, max]: readonly [number, number]): number {
  const below = x < bound;
  for (let digits = min; digits < max; digits++) {
    const shown = Number(x.toFixed(digits));
    if (shown < bound === below) return digits;
  }
  return max;
}

export interface Projection {
  readonly p: Vec2;
  readonly d: number;
  /** The decimals d is shown with: enough to stay on its side of 1/√2. */
  readonly dDigits: number;
  /** Which part of the surface p projects on (d < 1/√2: the sphere). */
  readonly branch: 'sphere' | 'hyperbola';
  /** ProjectionArcBall(p), not normalized, its length, and normalized. */
  readonly q: Vec3;
  readonly length: number;
  /**
   * ‖q‖ against 1: 'one' within LENGTH_TOLERANCE (the whole sphere, and the hyperbola at d = 1/√2),
   * else 'longer' (the hyperbola: ‖q‖² = d² + 1/(4d²) ≥ 1). Never shorter.
   */
  readonly lengthVsOne: 'one' | 'longer';
  /** The decimals ‖q‖ is shown with when longer: enough that it reads more than 1. */
  readonly lengthDigits: number;
  readonly unit: Vec3;
}

export function projection(p: Vec2): Projection {
  const q = arcball.project(p);
  const d = Math.hypot(p[0], p[1]);
  const length = vec3.length(q);
  const lengthVsOne = Math.abs(length - 1) <= LENGTH_TOLERANCE ? 'one' : length > 1 ? 'longer' : null;
  if (lengthVsOne === null) throw new RangeError(`‖ProjectionArcBall(p)‖ = ${length} < 1`); // never: the lecture's surface is outside the unit sphere
  return {
    p,
    d,
    dDigits: digitsKeeping(d, Math.SQRT1_2, D_DIGITS),
    branch: d < Math.SQRT1_2 ? 'sphere' : 'hyperbola',
    q,
    length,
    lengthVsOne,
    lengthDigits: lengthVsOne === 'one' ? 0 : digitsKeeping(length, 1 + Number.EPSILON, D_DIGITS),
    unit: vec3.normalize(q),
  };
}

/** The slide's algorithm: q1, q2, then the rotation between (q̂1, q̂2): axis q̂1 × q̂2 / ‖…‖, angle atan2(‖×‖, ·). */
const between = memoLast((p1: Vec2, p2: Vec2) => {
  const a = projection(p1),
    b = projection(p2);
  const cross = vec3.cross(a.unit, b.unit);
  const crossLength = vec3.length(cross);
  const angleRad = Math.atan2(crossLength, vec3.dot(a.unit, b.unit));
  const R = arcball.rotation(p1, p2);
  const S = arcball.shoemake(p1, p2);
  // in [0, 2π]: far on the hyperbola the arc passes 90° and Shoemake's turn 180° (w < 0)
  const turnRad = 2 * Math.atan2(Math.hypot(S[0], S[1], S[2]), S[3]);
  const turnIsDouble = Math.abs(turnRad - 2 * angleRad) <= DOUBLE_TOLERANCE;
  const hasAxis = crossLength > AXIS_TOLERANCE;
  return {
    q1: a,
    q2: b,
    dot: vec3.dot(a.unit, b.unit),
    cross,
    crossLength,
    /** R's axis, null when ‖q̂₁ × q̂₂‖ ≤ AXIS_TOLERANCE (q̂₁ and q̂₂ the same direction to that: R is the identity). */
    axis: hasAxis ? vec3.scale(cross, 1 / crossLength) : null,
    angleRad,
    R,
    matrix: mat3.fromQuat(R),
    /** Shoemake's q = q̂₂ q̂₁* of the same two points, and its angle: twice the arc (angleRad). */
    shoemake: S,
    turnRad,
    /** The turn is twice the arc, to DOUBLE_TOLERANCE (rad). */
    turnIsDouble,
    /** Which of Shoemake's sentences is true of this drag. */
    shoemakeCase: shoemakeCase(hasAxis, turnIsDouble, angleRad),
    /** R q̂1 = q̂2: how far from it. */
    imageError: Math.max(...vec3.sub(quat.rotate(R, a.unit), b.unit).map(Math.abs)),
  };
});

// ---- the gestures ----

/** The waypoints of a closed gesture of size s (it ends where it starts). */
function waypoints(gesture: Gesture, s: number): Vec2[] {
  switch (gesture) {
    case 'circle':
      return [];
    case 'square':
      return [
        [s, 0],
        [s, s],
        [-s, s],
        [-s, -s],
        [s, -s],
        [s, 0],
      ];
    case 'lrl':
      return [
        [0, 0],
        [-s, 0.3 * s],
        [s, 0.3 * s],
        [0, 0],
      ]; // left, right, and left again to the start
  }
}

/** The cursor's positions along a gesture, GESTURE_STEPS + 1 of them, evenly spaced along the path; closed. */
export function gesturePath(gesture: Gesture, size: number, steps = GESTURE_STEPS): Vec2[] {
  if (gesture === 'circle') {
    return Array.from({ length: steps + 1 }, (_, i) => {
      const a = (2 * Math.PI * (i % steps)) / steps; // the last one is exactly the first
      return [size * Math.cos(a), size * Math.sin(a)] as Vec2;
    });
  }
  const corners = waypoints(gesture, size);
  const lengths = corners.slice(1).map((c, i) => Math.hypot(c[0] - corners[i]![0], c[1] - corners[i]![1]));
  const total = lengths.reduce((a, b) => a + b, 0);
  return Array.from({ length: steps + 1 }, (_, i) => {
    let at = (i / steps) * total;
    let k = 0;
    while (k < lengths.length - 1 && at > lengths[k]!) at -= lengths[k++]!;
    const f = Math.min(1, at / lengths[k]!);
    const [a, b] = [corners[k]!, corners[k + 1]!];
    return (i === steps ? corners[0]! : [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]) as Vec2;
  });
}

/** The trackball along a path: the rotation done so far after each move, composed move by move (arcballStep). */
export function trackballTurns(path: readonly Vec2[]): Quat[] {
  const turns: Quat[] = [IDENTITY];
  for (let i = 1; i < path.length; i++) turns.push(arcballStep(turns[i - 1]!, path[i - 1]!, path[i]!, IDENTITY));
  return turns;
}

/** Shoemake's ArcBall along a path, as the page drags it: from the press (the path's start) to each cursor. */
export function shoemakeTurns(path: readonly Vec2[]): Quat[] {
  return path.map((p) => arcball.shoemake(path[0]!, p));
}

/**
 * The spherical camera driven by the cursor: θ = −k (x − x0), φ = π/2 + k (y − y0) (φ kept off the
 * poles); the camera Cam = frame(spherical(θ, φ), 0, y), and the object, seen through it, turned by
 * the transpose of its rotation O. A function of where the cursor is, not of the way it came.
 */
export function sphericalTurn(
  from: Vec2,
  to: Vec2,
): { readonly thetaRad: number; readonly phiRad: number; readonly turn: Quat } {
  const thetaRad = -SPHERICAL_GAIN * (to[0] - from[0]);
  const phiRad = Math.min(
    Math.PI - POLE_MARGIN_RAD,
    Math.max(POLE_MARGIN_RAD, Math.PI / 2 + SPHERICAL_GAIN * (to[1] - from[1])),
  );
  const rows = mat4.toRows(camera.frame(camera.spherical(thetaRad, phiRad, 1, [0, 0, 0]), [0, 0, 0], [0, 1, 0]));
  const O = mat3.fromRows(rows.slice(0, 3).map((row) => row.slice(0, 3)));
  return { thetaRad, phiRad, turn: quat.fromMat3(mat3.transpose(O)) };
}

/** A rotation as angle in [0, π] and unit axis; axis null when the angle is at most RESIDUAL_TOLERANCE (rounding). */
export interface Residual {
  readonly angleRad: number;
  readonly axis: Vec3 | null;
}

export function residual(turn: Quat): Residual {
  const c = quat.canonical(turn);
  const s = Math.hypot(c[0], c[1], c[2]);
  const angleRad = 2 * Math.atan2(s, c[3]);
  return { angleRad, axis: angleRad > RESIDUAL_TOLERANCE ? [c[0] / s, c[1] / s, c[2] / s] : null };
}

/** The sizes at which the residual is also shown: larger loops, larger drift. */
export const DRIFT_SIZES = [0.2, 0.4, 0.6, 0.8] as const;

const drift = memoLast((gesture: Gesture, size: number) => {
  const path = gesturePath(gesture, size);
  const turns = trackballTurns(path);
  const shoemake = shoemakeTurns(path);
  return {
    path,
    turns,
    shoemake,
    trackball: residual(turns.at(-1)!),
    shoemakeEnd: residual(shoemake.at(-1)!),
    spherical: residual(sphericalTurn(path[0]!, path.at(-1)!).turn),
    bySize: DRIFT_SIZES.map((s) => ({
      size: s,
      angleRad: residual(trackballTurns(gesturePath(gesture, s)).at(-1)!).angleRad,
    })),
  };
});

export interface Derived {
  /** The object's orientation (unit) and whether q was typed unit. */
  readonly unitQ: Quat;
  readonly qNorm: number;
  readonly angleDeg: number;
  readonly between: ReturnType<typeof between>;
  readonly gesture: {
    readonly path: readonly Vec2[];
    /** Where the cursor is at t, and how far along (index of the move). */
    readonly cursor: Vec2;
    readonly step: number;
    /** The rotation done so far by each way at t (and as angle, axis), and the object as shown (the page's mode). */
    readonly trackballTurn: Quat;
    readonly sphericalTurn: Quat;
    readonly shoemakeTurn: Quat;
    readonly trackballNow: Residual;
    readonly sphericalNow: Residual;
    readonly shoemakeNow: Residual;
    readonly theta: number;
    readonly phi: number;
    readonly shown: Quat;
    /** After the whole gesture: the cursor is back, the orientation is not (the trackball) or is (spherical). */
    readonly trackball: Residual;
    readonly spherical: Residual;
    readonly shoemake: Residual;
    /** Shoemake's ArcBall brings the object back: its residual at the end has no axis (≤ RESIDUAL_TOLERANCE). */
    readonly shoemakeBack: boolean;
    readonly bySize: readonly { readonly size: number; readonly angleRad: number }[];
    /** Each size of bySize leaves more drift than the one before ("larger loops, larger drift"). */
    readonly bySizeGrows: boolean;
  };
  /**
   * No preferred axis: the same move p1 → p2 from q and from another start; the rotation each one
   * underwent (q′ q⁻¹) is the same, and so is a point's screen motion.
   */
  readonly invariance: {
    readonly starts: readonly [Quat, Quat];
    readonly turns: readonly [Quat, Quat];
    readonly residuals: readonly [Residual, Residual];
    readonly difference: number;
  };
}

export function derive(state: State): Derived {
  const qNorm = quat.norm(state.q);
  const unitQ = quat.normalize(state.q);
  const d = drift(state.gesture, state.size);
  const step = Math.round(state.t * GESTURE_STEPS);
  const cursor = d.path[step]!;
  const trackballTurn = d.turns[step]!;
  const sph = sphericalTurn(d.path[0]!, cursor);
  const shoemakeTurn = d.shoemake[step]!;
  const turnNow = { arcball: trackballTurn, spherical: sph.turn, shoemake: shoemakeTurn }[state.mode];
  const starts = [unitQ, quat.multiply(SECOND_START, unitQ)] as const;
  const turns = starts.map((s) =>
    quat.multiply(arcballStep(s, state.p1, state.p2, IDENTITY), quat.conjugate(s)),
  ) as unknown as [Quat, Quat];
  return {
    unitQ,
    qNorm: Math.abs(qNorm - 1) <= UNIT_TOLERANCE ? 1 : qNorm,
    angleDeg: angleAboutDeg(state.q, state.axis),
    between: between(state.p1, state.p2),
    gesture: {
      path: d.path,
      cursor,
      step,
      trackballTurn,
      sphericalTurn: sph.turn,
      shoemakeTurn,
      trackballNow: residual(trackballTurn),
      sphericalNow: residual(sph.turn),
      shoemakeNow: residual(shoemakeTurn),
      theta: sph.thetaRad,
      phi: sph.phiRad,
      shown: quat.normalize(quat.multiply(turnNow, unitQ)),
      trackball: d.trackball,
      spherical: d.spherical,
      shoemake: d.shoemakeEnd,
      shoemakeBack: d.shoemakeEnd.axis === null,
      bySize: d.bySize,
      bySizeGrows: d.bySize.every((s, i) => i === 0 || s.angleRad > d.bySize[i - 1]!.angleRad),
    },
    invariance: {
      starts,
      turns,
      residuals: [residual(turns[0]), residual(turns[1])],
      difference: quat.angleBetween(turns[0], turns[1]),
    },
  };
}

/**
 * Every conditional sentence of the page and the predicate that decides it (in derive, or projection
 * and residual above), with its tolerance: the audit list (tests/unit/claims-arcball.test.ts checks
 * each against its own computation at the boundary states).
 */
export const CLAIMS = claims([
  {
    predicate: 'Projection.branch',
    messages: ['arcball.onSphere', 'arcball.onHyperbola'],
    tolerance:
      'none: d < 1/√2 exactly, as ProjectionArcBall chooses; d shown with the decimals that keep it on its side (Projection.dDigits)',
  },
  {
    predicate: 'Projection.lengthVsOne',
    messages: ['arcball.lengthOne', 'arcball.lengthLonger'],
    tolerance:
      '|‖q‖ − 1| ≤ LENGTH_TOLERANCE = 10⁻¹²: 1 (the sphere, and the hyperbola at d = 1/√2), else longer; ‖q‖ shown with the decimals that read more than 1',
  },
  {
    predicate: 'between.axis',
    messages: ['arcball.rotation', 'arcball.rotationNone'],
    tolerance: '‖q̂₁ × q̂₂‖ ≤ AXIS_TOLERANCE = 10⁻⁹: the same direction, R the identity (its angle at most 10⁻⁹ rad)',
  },
  {
    predicate: 'Derived.qNorm',
    messages: ['arcball.nonUnit'],
    tolerance: '|‖q‖ − 1| ≤ UNIT_TOLERANCE = 10⁻⁶: unit (the URL writes 10 digits)',
  },
  {
    predicate: 'Residual.axis',
    messages: ['arcball.turnAbout', 'arcball.turnNone'],
    tolerance:
      'angle ≤ RESIDUAL_TOLERANCE = 10⁻⁹ rad: no rotation, no axis (the spherical camera comes back to 6 × 10⁻¹⁷)',
  },
  {
    predicate: 'Derived.gesture.bySize',
    messages: ['arcball.bySize', 'arcball.bySizePlain'],
    tolerance:
      'none: each of DRIFT_SIZES leaves strictly more drift than the one before (bySizeGrows), or the plain list',
  },
  {
    predicate: 'Derived.gesture.shoemakeBack',
    messages: ['arcball.shoemakeBack', 'arcball.shoemakeNotBack'],
    tolerance:
      'Shoemake’s residual at the end ≤ RESIDUAL_TOLERANCE = 10⁻⁹ rad: back exactly (the cursor ends where it was pressed: exactly the identity)',
  },
  {
    predicate: 'between.shoemakeCase',
    messages: [
      'arcball.shoemakeNone',
      'arcball.shoemakeDouble',
      'arcball.shoemakeHalfTurn',
      'arcball.shoemakePastHalfTurn',
      'arcball.shoemakeTurn',
    ],
    tolerance:
      'no axis (‖q̂₁ × q̂₂‖ ≤ AXIS_TOLERANCE = 10⁻⁹): no turn; else |turn − 2 arc| ≤ DOUBLE_TOLERANCE = 10⁻⁹ rad: twice the arc (the arc shown with the decimals, arcDecimals, at which 2 × it reads the turn), a half turn when |arc − 90°| ≤ RIGHT_ANGLE_TOLERANCE = 10⁻⁹ rad, past it (w < 0) beyond; else the turn alone',
  },
]);

/**
 * The decimals to show Shoemake's arc with, so that the turn reads twice it: from `decimals` (the turn's), one more
 * at a time (up to 3 more) until 2 × the arc as shown, rounded as the turn is, reads as the turn (2 × 66.51 would
 * read 133.02 beside a turn of 133.01: the arc is then shown 66.505). Both in the unit shown.
 */
export function arcDecimals(arc: number, turn: number, decimals: number): number {
  const shownTurn = Number(turn.toFixed(decimals));
  for (let d = decimals; d < decimals + 3; d++)
    if (Number((2 * Number(arc.toFixed(d))).toFixed(decimals)) === shownTurn) return d;
  return decimals + 3;
}
