/**
 * The camera page: Cam = [right up back eye] and View = Cam⁻¹, built by src/math from one of three
 * inputs: look-at (eye, target, up), the spherical camera (θ, φ, radius about the target), or the
 * spherical camera plus its missing third angle, the roll. The state keeps each mode's inputs; what
 * the camera *is* (and what the other modes' controls show) is derived from the mode's own inputs.
 */
import { camera, DEG, mat4, quat, vec3, type Mat4, type Quat, type Vec3 } from '../../math';
import { ParamReader, snapNoise, urlNumbers } from '../../ui/url';
import { wrapDeg } from '../../ui/euler-params';
import type { Ignored, Parsed } from '../../ui/page';
import type { MessageKey } from '../../i18n';
import { maxAbs } from '../../ui/numeric';
import { claims } from '../../ui/claims';

export type Mode = 'lookat' | 'spherical' | 'roll' | 'yawpitch';
export const MODES: readonly Mode[] = ['lookat', 'spherical', 'roll', 'yawpitch'];

export interface State {
  readonly mode: Mode;
  /** Look-at's inputs (mode 'lookat'). */
  readonly eye: Vec3;
  readonly up: Vec3;
  /** What the camera looks at, in every mode (the spherical camera turns about it). */
  readonly target: Vec3;
  /** A world point, shown in world and in view coordinates. */
  readonly p: Vec3;
  /**
   * The spherical camera's inputs (modes 'spherical' and 'roll'), degrees: θ the azimuth, φ the polar angle from +y.
   */
  readonly thetaDeg: number;
  readonly phiDeg: number;
  readonly radius: number;
  /** The third angle (mode 'roll' only): the camera turned about its own back axis. */
  readonly rollDeg: number;
  /**
   * The first-person camera's inputs (mode 'yawpitch', at `eye`), degrees: LearnOpenGL's yaw and pitch of the
   * front vector. The pitch is kept as typed (95 stays 95); the camera uses it held within ±PITCH_LIMIT_DEG.
   */
  readonly yawDeg: number;
  readonly pitchDeg: number;
}

export const DEFAULT_STATE: State = {
  mode: 'spherical',
  eye: [3.2, 2.4, 4.2],
  up: [0, 1, 0],
  target: [0, 0, 0],
  p: [0.9, 0.9, 0.55],
  thetaDeg: -30,
  phiDeg: 70,
  radius: 4,
  rollDeg: 0, // seen side-on from the world view's home direction
  // from the default eye, about towards the house: (−0.55, −0.41, −0.72) is yaw −127.3°, pitch −24.4°
  yawDeg: -127,
  pitchDeg: -24,
};

export const THETA_RANGE_DEG = [-180, 180] as const;
export const PHI_RANGE_DEG = [0, 180] as const;
export const ROLL_RANGE_DEG = [-180, 180] as const;
export const YAW_RANGE_DEG = [-180, 180] as const;
/**
 * LearnOpenGL's limit: at pitch ±90° front is parallel to up y, and lookAt's right = normalize(up × back) has no
 * direction (the poles). A pitch beyond it, typed or in a URL, is held at it, and said.
 */
export const PITCH_LIMIT_DEG = 89;
export const PITCH_RANGE_DEG = [-PITCH_LIMIT_DEG, PITCH_LIMIT_DEG] as const;
/**
 * What a pitch may be, typed in the field (any finite angle, as every angle field takes), in a URL or a set-state: the
 * one range both read, so that a pitch the field takes survives a reload. Kept as given, held in use.
 */
export const PITCH_TYPED_RANGE_DEG = [-Number.MAX_VALUE, Number.MAX_VALUE] as const;
/** A pitch within this of ±PITCH_LIMIT_DEG (degrees) is at the limit: the rounding of a typed 89. */
export const PITCH_LIMIT_TOLERANCE_DEG = 1e-9;
/**
 * The radius slider's range; a camera carried over from look-at keeps its own distance, whatever it is (the slider
 * widens to it).
 */
export const RADIUS_RANGE = [1.5, 8] as const;
/** What a URL's radius may be: positive, up to the distance of two look-at points of the URL (±10⁶ each). */
const RADIUS_URL_MAX = 1e7;
/**
 * At the pole: |sin φ| ≤ this. The eye is then within 10⁻¹² r of the vertical through the target (θ moves
 * it by less), and camera.lookAt's own test refuses up = y (|y × back| ≤ 10⁻¹²). On sin φ, not φ = 0 or
 * 180 exactly: sin(180°) is 1.2 × 10⁻¹⁶ in floating point, not 0.
 */
export const POLE_SIN_TOLERANCE = 1e-12;
/** Within this of a pole (not at it), θ and the roll almost become one angle: said. */
export const NEAR_POLE_DEG = 5;
/**
 * The house is upright when its up is within this of the picture's up (degrees; the tilt is shown otherwise, never as
 * 0.00).
 */
export const UPRIGHT_TOLERANCE_DEG = 1e-6;
/**
 * The camera looks along the house's up when its up's projection on the picture is shorter than this (it has no
 * direction there).
 */
export const ALONG_TOLERANCE = 1e-6;
/** p is in the camera's plane when |z_view| ≤ this × max(1, ‖p‖, ‖eye‖): the rounding of View · p. */
export const PLANE_TOLERANCE = 1e-12;
const WORLD_UP: Vec3 = [0, 1, 0];

/**
 * The badly oriented model (the slide's "mauvaise orientation de la forme"): a house tipped 35° about
 * its own front axis, then turned 30° about y. Its up is not the world's: a spherical camera, whose up
 * always leans towards +y, sees it tipped from its front whatever θ and φ.
 */
export const MODEL_TILT_DEG = 35;
export const MODEL_ORIENTATION: Quat = quat.multiply(
  quat.fromAxisAngle([0, 1, 0], 30 * DEG),
  quat.fromAxisAngle([0, 0, 1], MODEL_TILT_DEG * DEG),
);
export const MODEL_UP: Vec3 = quat.rotate(MODEL_ORIENTATION, [0, 1, 0]);
export const MODEL_FRONT: Vec3 = quat.rotate(MODEL_ORIENTATION, [0, 0, 1]);

// ---- the camera, from each mode's inputs ----

export interface Camera {
  readonly eye: Vec3;
  readonly target: Vec3;
  /** Cam's first three columns: the camera's axes in world coordinates (the lecture's names). */
  readonly right: Vec3;
  readonly up: Vec3;
  readonly back: Vec3;
  /** Cam (view → world) = camera.frame, View (world → view) = camera.lookAt. */
  readonly Cam: Mat4;
  readonly View: Mat4;
}

/** Why look-at refuses its inputs: the lecture's cases, each with its message. */
export type Problem = 'nonFinite' | 'sameEyeTarget' | 'zeroUp' | 'upParallel';
export const PROBLEM_TEXT: Readonly<Record<Problem, MessageKey>> = {
  nonFinite: 'camera.problemNonFinite',
  sameEyeTarget: 'camera.problemSame',
  zeroUp: 'camera.problemZeroUp',
  upParallel: 'camera.problemParallel',
};

export type LookAt =
  | { readonly ok: true; readonly camera: Camera }
  | { readonly ok: false; readonly problem: Problem; readonly message: string };

/** camera.frame and camera.lookAt of (eye, target, up), or which case they refuse and the math module's own message. */
export function lookAtCamera(eye: Vec3, target: Vec3, up: Vec3): LookAt {
  try {
    const Cam = camera.frame(eye, target, up);
    const View = camera.lookAt(eye, target, up);
    const column = (c: number): Vec3 => [Cam[c]!, Cam[4 + c]!, Cam[8 + c]!];
    return { ok: true, camera: { eye, target, right: column(0), up: column(1), back: column(2), Cam, View } };
  } catch (e) {
    const message = e instanceof Error ? e.message : String(e);
    const problem: Problem = ![...eye, ...target, ...up].every(Number.isFinite)
      ? 'nonFinite'
      : vec3.length(vec3.sub(eye, target)) === 0
        ? 'sameEyeTarget'
        : !(vec3.length(up) > 0)
          ? 'zeroUp'
          : 'upParallel';
    return { ok: false, problem, message };
  }
}

/**
 * The spherical camera's up hint: the direction of decreasing φ on the sphere, (−cos φ sin θ, sin φ, −cos φ cos θ).
 * For 0 < φ < 180° it gives the very camera that up = y gives (y lies between it and back); at the poles,
 * where y is parallel to the view direction, it is the limit φ → 0⁺ (or 180°⁻) at this θ.
 */
export function sphericalUpHint(thetaDeg: number, phiDeg: number): Vec3 {
  const t = thetaDeg * DEG,
    f = phiDeg * DEG;
  return [-Math.cos(f) * Math.sin(t), Math.sin(f), -Math.cos(f) * Math.cos(t)];
}

/** The camera turned by `rollDeg` about its back axis: right and up turn in their plane, back and eye stay. */
function rolledUp(right: Vec3, up: Vec3, rollDeg: number): Vec3 {
  const r = rollDeg * DEG;
  return vec3.add(vec3.scale(right, -Math.sin(r)), vec3.scale(up, Math.cos(r)));
}

export interface SphericalCamera {
  readonly camera: Camera;
  /**
   * camera.lookAt(eye, target, y), as a naive spherical camera calls it: null when it works, its message at the poles.
   */
  readonly refusal: string | null;
}

/** The spherical camera at (θ, φ, radius) about target, turned by roll (0 in mode 'spherical'). */
export function sphericalCamera(
  thetaDeg: number,
  phiDeg: number,
  radius: number,
  target: Vec3,
  rollDeg: number,
): SphericalCamera {
  const eye = camera.spherical(thetaDeg * DEG, phiDeg * DEG, radius, target);
  const straight = lookAtCamera(eye, target, sphericalUpHint(thetaDeg, phiDeg));
  if (!straight.ok) throw new RangeError(straight.message); // radius > 0: never
  const rolled =
    rollDeg === 0 ? straight : lookAtCamera(eye, target, rolledUp(straight.camera.right, straight.camera.up, rollDeg));
  if (!rolled.ok) throw new RangeError(rolled.message);
  const naive = lookAtCamera(eye, target, WORLD_UP);
  return { camera: rolled.camera, refusal: naive.ok ? null : naive.message };
}

export interface Angles {
  readonly thetaDeg: number;
  readonly phiDeg: number;
  readonly radius: number;
  readonly rollDeg: number;
}

/**
 * Any camera written as the spherical camera plus roll: θ, φ, radius of its eye about its target, and the
 * roll that takes the spherical camera's right to its right. θ is kept as given at the poles (it has no value there).
 */
export function anglesOf(c: Camera, thetaDeg: number): Angles {
  const d = vec3.sub(c.eye, c.target);
  const radius = vec3.length(d);
  const phiDeg = Math.acos(Math.max(-1, Math.min(1, d[1] / radius))) / DEG;
  const horizontal = Math.hypot(d[0], d[2]);
  const theta = horizontal > 1e-12 * radius ? Math.atan2(d[0], d[2]) / DEG + 0 : thetaDeg;
  const t = theta * DEG;
  const sphericalRight: Vec3 = [Math.cos(t), 0, -Math.sin(t)];
  const sphericalUp = sphericalUpHint(theta, phiDeg);
  const rollDeg = Math.atan2(vec3.dot(c.right, sphericalUp), vec3.dot(c.right, sphericalRight)) / DEG + 0;
  return { thetaDeg: snapNoise(theta), phiDeg: snapNoise(phiDeg), radius, rollDeg: snapNoise(rollDeg) };
}

/** The pitch the yaw/pitch camera uses: the state's, held within ±PITCH_LIMIT_DEG. */
export const heldPitchDeg = (pitchDeg: number): number =>
  Math.min(PITCH_LIMIT_DEG, Math.max(-PITCH_LIMIT_DEG, pitchDeg));

/** The yaw/pitch camera's front (unit), its pitch held. */
export const frontOf = (yawDeg: number, pitchDeg: number): Vec3 =>
  camera.yawPitchFront(yawDeg * DEG, heldPitchDeg(pitchDeg) * DEG);

/**
 * The first-person camera: at eye, looking along front, up y, its target radius ahead: View = lookAt(eye, eye + radius
 * front, y), the same View as LearnOpenGL's lookAt(eye, eye + front, y) (View depends on the target's direction only),
 * and the Radius shown is the camera's distance to its target, as in the other modes.
 */
export function yawPitchCamera(eye: Vec3, yawDeg: number, pitchDeg: number, radius: number): Camera {
  const c = lookAtCamera(eye, aheadOf(eye, frontOf(yawDeg, pitchDeg), radius), WORLD_UP);
  if (!c.ok) throw new RangeError(c.message); // |pitch| ≤ 89° and a finite eye: never
  return c.camera;
}

export interface YawPitch {
  readonly yawDeg: number;
  readonly pitchDeg: number;
}

/** The view direction along ±y: its horizontal part within this (it has no yaw of its own there). */
export const ALONG_Y_TOLERANCE = 1e-12;

/** The camera looks along ±y (the spherical camera at a pole): its view direction has no yaw of its own. */
export const looksAlongY = (c: Camera): boolean => Math.hypot(c.back[0], c.back[2]) <= ALONG_Y_TOLERANCE;

/**
 * Any camera's view direction −back as yaw and pitch. Along ±y the direction has no yaw: the yaw is then its limit,
 * read from the camera's right (horizontal there), as the yaw/pitch camera's right = (−sin yaw, 0, cos yaw) has it at
 * every pitch; for the spherical camera at a pole that is yaw = −90° − θ, the same rule as elsewhere.
 */
export function yawPitchOf(c: Camera): YawPitch {
  const [x, y, z] = c.back;
  const pitchDeg = Math.asin(Math.max(-1, Math.min(1, -y))) / DEG + 0;
  const yaw = looksAlongY(c) ? Math.atan2(-c.right[0], c.right[2]) / DEG + 0 : Math.atan2(-z, -x) / DEG + 0;
  return { yawDeg: snapNoise(yaw), pitchDeg: snapNoise(pitchDeg) };
}

/**
 * The pitch the spherical camera takes over from the yaw/pitch one: as given, within ±90° (φ from 0 to 180°). It can
 * look along ±y, which the yaw/pitch camera holds at ±PITCH_LIMIT_DEG: spherical → yaw/pitch → spherical at a pole
 * gives the pole back (pitch −90°, held at −89° while in yaw/pitch, and said).
 */
export const handedOverPitchDeg = (pitchDeg: number): number => Math.min(90, Math.max(-90, pitchDeg));

/**
 * The spherical camera with the same eye and view direction (its target ahead on that line): θ = −90° − yaw,
 * φ = 90° + pitch, since its view direction is −(sin φ sin θ, cos φ, sin φ cos θ).
 */
export const sphericalOfYawPitch = (yp: YawPitch): { thetaDeg: number; phiDeg: number } => ({
  thetaDeg: snapNoise(wrapDeg(-90 - yp.yawDeg), 360),
  phiDeg: snapNoise(90 + yp.pitchDeg, 360),
});

/** eye + radius · front, its rounding noise snapped (a target at the origin reads 0, not 2 × 10⁻¹⁶). */
function aheadOf(eye: Vec3, front: Vec3, radius: number): Vec3 {
  const scale = Math.max(vec3.length(eye), radius);
  return vec3.add(eye, vec3.scale(front, radius)).map((x) => snapNoise(x, scale)) as unknown as Vec3;
}

/**
 * The target the spherical camera turns about when it takes over from the yaw/pitch camera: radius ahead of eye, along
 * the front of the pitch handed over (handedOverPitchDeg).
 */
const aheadTarget = (state: State): Vec3 =>
  aheadOf(state.eye, camera.yawPitchFront(state.yawDeg * DEG, handedOverPitchDeg(state.pitchDeg) * DEG), state.radius);

/** The camera that a state describes: from its mode's inputs only. */
export function currentCamera(state: State): SphericalCamera {
  if (state.mode === 'yawpitch')
    return { camera: yawPitchCamera(state.eye, state.yawDeg, state.pitchDeg, state.radius), refusal: null };
  if (state.mode === 'lookat') {
    const c = lookAtCamera(state.eye, state.target, state.up);
    if (!c.ok) throw new RangeError(c.message); // parse and the transitions keep look-at's inputs valid
    return { camera: c.camera, refusal: null };
  }
  return sphericalCamera(
    state.thetaDeg,
    state.phiDeg,
    state.radius,
    state.target,
    state.mode === 'roll' ? state.rollDeg : 0,
  );
}

// ---- URL ----

/**
 * Mode not named: yaw/pitch when yaw or pitch is named, look-at when eye or up is, the roll when roll is, else the
 * spherical camera.
 */
function inferredMode(params: URLSearchParams): Mode {
  if (params.has('yaw') || params.has('pitch')) return 'yawpitch';
  if (params.has('eye') || params.has('up')) return 'lookat';
  if (params.has('roll')) return 'roll';
  return DEFAULT_STATE.mode;
}

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const mode = params.get('mode') === null ? inferredMode(params) : read.oneOf('mode', MODES, DEFAULT_STATE.mode);
  const vector = (name: string, fallback: Vec3) => read.numbers(name, 3, fallback) as unknown as Vec3;
  let eye = vector('eye', DEFAULT_STATE.eye);
  let target = vector('target', DEFAULT_STATE.target);
  let up = vector('up', DEFAULT_STATE.up);
  const p = vector('p', DEFAULT_STATE.p);
  const [thetaDeg] = read.numbers('theta', 1, [DEFAULT_STATE.thetaDeg], -1e4, 1e4);
  const [phiDeg] = read.numbers('phi', 1, [DEFAULT_STATE.phiDeg], PHI_RANGE_DEG[0], PHI_RANGE_DEG[1]);
  const [rollDeg] = read.numbers('roll', 1, [DEFAULT_STATE.rollDeg], -1e4, 1e4);
  const [yawDeg] = read.numbers('yaw', 1, [DEFAULT_STATE.yawDeg], -1e4, 1e4);
  const [pitchDeg] = read.numbers('pitch', 1, [DEFAULT_STATE.pitchDeg], ...PITCH_TYPED_RANGE_DEG); // held in use
  let [radius] = read.numbers('radius', 1, [DEFAULT_STATE.radius], 0, RADIUS_URL_MAX);
  if (radius === 0) {
    read.ignored.push({ name: 'radius', reason: { key: 'camera.reasonRadius' } });
    radius = DEFAULT_STATE.radius;
  }
  // look-at's three vectors together may be refused (eye = target, up ∥ the view direction): as few of the
  // named ones as make the camera exist are given back their defaults, each reported with what was wrong;
  // eye = target is the eye's (or the target's) fault, not up's: up is kept
  const ignored: Ignored[] = [];
  const refused = lookAtCamera(eye, target, up);
  // the yaw/pitch camera uses the eye only: any finite eye makes it
  if (!refused.ok && mode !== 'yawpitch') {
    const order =
      refused.problem === 'sameEyeTarget' ? (['eye', 'target', 'up'] as const) : (['up', 'eye', 'target'] as const);
    const named = order.filter((name) => params.has(name) && !read.ignored.some((i) => i.name === name));
    const subsets = [
      ...named.map((a) => [a]),
      ...named.flatMap((a, i) => named.slice(i + 1).map((b) => [a, b])),
      named,
    ];
    const given = { eye, target, up };
    const back = subsets.find((names) => lookAtCamera(...vectors(given, names)).ok) ?? ['eye', 'target', 'up'];
    [eye, target, up] = vectors(given, back);
    for (const name of back)
      if (named.includes(name))
        ignored.push({ name, reason: { key: 'camera.reasonCamera', vars: { why: refused.message } } });
  }
  const state: State = {
    mode,
    eye,
    target,
    up,
    p,
    thetaDeg: wrapDeg(thetaDeg!),
    phiDeg: phiDeg!,
    radius: radius!,
    rollDeg: wrapDeg(rollDeg!),
    yawDeg: wrapDeg(yawDeg!),
    pitchDeg: pitchDeg!,
  };
  return { state, ignored: [...read.ignored, ...ignored] };
}

/** eye, target, up as given, the ones named in `back` given back their defaults. */
function vectors(
  given: Pick<State, 'eye' | 'target' | 'up'>,
  back: readonly ('eye' | 'target' | 'up')[],
): [Vec3, Vec3, Vec3] {
  const pick = (name: 'eye' | 'target' | 'up') => (back.includes(name) ? DEFAULT_STATE[name] : given[name]);
  return [pick('eye'), pick('target'), pick('up')];
}

/** The mode and its own inputs only: a link says what makes the camera, nothing stale from another mode. */
export function serialize(state: State): URLSearchParams {
  const out = new URLSearchParams();
  out.set('mode', state.mode);
  if (state.mode === 'lookat') {
    out.set('eye', urlNumbers(state.eye));
    out.set('target', urlNumbers(state.target));
    out.set('up', urlNumbers(state.up));
  } else if (state.mode === 'yawpitch') {
    out.set('eye', urlNumbers(state.eye));
    out.set('yaw', urlNumbers([state.yawDeg]));
    out.set('pitch', urlNumbers([state.pitchDeg]));
    out.set('radius', urlNumbers([state.radius])); // the distance to its target, eye + radius front
  } else {
    out.set('theta', urlNumbers([state.thetaDeg]));
    out.set('phi', urlNumbers([state.phiDeg]));
    if (state.mode === 'roll') out.set('roll', urlNumbers([state.rollDeg]));
    out.set('radius', urlNumbers([state.radius]));
    out.set('target', urlNumbers(state.target));
  }
  out.set('p', urlNumbers(state.p));
  return out;
}

// ---- transitions: every input gives a new state through one of these (pure, tested) ----

export type Answer =
  | { readonly ok: true; readonly state: State }
  | { readonly ok: false; readonly problem: Problem; readonly message: string };

/**
 * Look-at's three inputs for the camera as it is (what its fields show): the spherical camera's up is y, the roll's its
 * rolled up.
 */
export function lookAtOf(state: State): Pick<State, 'eye' | 'target' | 'up'> {
  if (state.mode === 'lookat') return state;
  // LearnOpenGL's lookAt(position, position + front, worldUp), its target radius ahead (the same View)
  if (state.mode === 'yawpitch') {
    const c = currentCamera(state).camera;
    return { eye: c.eye, target: c.target, up: WORLD_UP };
  }
  const now = currentCamera(state).camera;
  return { eye: now.eye, target: now.target, up: state.mode === 'roll' ? now.up : WORLD_UP };
}

/**
 * Look-at's eye, target or up typed: the mode becomes look-at, starting from the camera as it is (its
 * eye, and up y from the spherical camera, its rolled up from the roll). Refused with the math module's
 * message when camera.lookAt refuses: the state is kept.
 */
export function withLookAt(state: State, changes: Partial<Pick<State, 'eye' | 'target' | 'up'>>): Answer {
  const now = lookAtOf(state);
  const eye = changes.eye ?? now.eye,
    target = changes.target ?? now.target,
    up = changes.up ?? now.up;
  const c = lookAtCamera(eye, target, up);
  if (!c.ok) return c;
  return { ok: true, state: { ...state, mode: 'lookat', eye, target, up } };
}

/**
 * θ, φ, radius or roll moved (or the spherical camera's target): from look-at, the camera as it is,
 * written as θ, φ, radius and roll; the mode becomes 'roll' when the roll is moved or the camera has one, else
 * 'spherical'.
 */
export function withSpherical(
  state: State,
  changes: Partial<Pick<State, 'thetaDeg' | 'phiDeg' | 'radius' | 'rollDeg' | 'target'>>,
): State {
  const base = sphericalAnglesOf(state, currentCamera(state).camera);
  const rollDeg = wrapDeg(changes.rollDeg ?? base.rollDeg);
  const mode: Mode =
    changes.rollDeg !== undefined || state.mode === 'roll' || Math.abs(rollDeg) > ROLL_TOLERANCE_DEG
      ? 'roll'
      : 'spherical';
  return {
    ...state,
    mode,
    thetaDeg: wrapDeg(changes.thetaDeg ?? base.thetaDeg),
    phiDeg: Math.min(PHI_RANGE_DEG[1], Math.max(PHI_RANGE_DEG[0], changes.phiDeg ?? base.phiDeg)),
    radius: changes.radius ?? base.radius, // kept: a look-at camera 1000 away stays 1000 away (the slider widens to it)
    rollDeg: mode === 'roll' ? rollDeg : 0,
    target: changes.target ?? (state.mode === 'yawpitch' ? aheadTarget(state) : state.target),
  };
}

/**
 * The camera as θ, φ, radius and roll: the spherical modes' own inputs; a look-at camera about its target, a yaw/pitch
 * one about the target radius ahead of its eye (so that switching keeps the camera and the spherical radius).
 */
function sphericalAnglesOf(state: State, c: Camera): Angles {
  if (state.mode === 'lookat') return anglesOf(c, state.thetaDeg);
  // the spherical camera with the same eye and view direction (its up leans towards y too): the same camera
  if (state.mode === 'yawpitch')
    return {
      ...sphericalOfYawPitch({ yawDeg: state.yawDeg, pitchDeg: handedOverPitchDeg(state.pitchDeg) }),
      radius: state.radius,
      rollDeg: 0,
    };
  return {
    thetaDeg: state.thetaDeg,
    phiDeg: state.phiDeg,
    radius: state.radius,
    rollDeg: state.mode === 'roll' ? state.rollDeg : 0,
  };
}

/**
 * Yaw, pitch or (in mode 'yawpitch') the eye moved: the mode becomes 'yawpitch', from the camera as it is (its eye,
 * the yaw and pitch of its view direction, its distance to its target as the radius a later spherical camera keeps).
 * The pitch is kept as given (held in use, and said, beyond ±PITCH_LIMIT_DEG).
 */
export function withYawPitch(state: State, changes: Partial<Pick<State, 'yawDeg' | 'pitchDeg' | 'eye'>>): State {
  const c = currentCamera(state).camera;
  const scale = vec3.length(c.eye);
  const base =
    state.mode === 'yawpitch'
      ? state
      : {
          eye: c.eye.map((x) => snapNoise(x, scale)) as unknown as Vec3,
          ...yawPitchOf(c),
          radius: vec3.length(vec3.sub(c.eye, c.target)),
        };
  const pitchDeg = changes.pitchDeg ?? base.pitchDeg;
  const [minDeg, maxDeg] = PITCH_TYPED_RANGE_DEG;
  return {
    ...state,
    mode: 'yawpitch',
    eye: changes.eye ?? base.eye,
    yawDeg: wrapDeg(changes.yawDeg ?? base.yawDeg),
    pitchDeg: pitchDeg >= minDeg && pitchDeg <= maxDeg ? pitchDeg : base.pitchDeg, // the URL's range: not NaN, ±∞
    radius: base.radius,
  };
}

/**
 * The small view dragged: θ and φ moved by these (degrees), from the camera as it is (a look-at camera written as θ, φ
 * first), as the sliders would.
 */
export function orbited(state: State, dThetaDeg: number, dPhiDeg: number): State {
  // the yaw/pitch camera turns about its eye: its view direction turns as the orbit's would (yaw = −90° − θ, pitch =
  // φ − 90°), held at the limit by a drag
  if (state.mode === 'yawpitch')
    return withYawPitch(state, {
      yawDeg: state.yawDeg - dThetaDeg,
      pitchDeg: heldPitchDeg(heldPitchDeg(state.pitchDeg) + dPhiDeg),
    });
  const { thetaDeg, phiDeg } = withSpherical(state, {});
  return withSpherical(state, { thetaDeg: thetaDeg + dThetaDeg, phiDeg: phiDeg + dPhiDeg });
}

/** A roll within this of 0 (degrees) is none: the mode stays 'spherical', and none is dropped. */
export const ROLL_TOLERANCE_DEG = 1e-9;

/** The roll that choosing `mode` drops (the spherical camera has none), for the page to say so; null when none is. */
export function droppedRollDeg(state: State, mode: Mode): number | null {
  if ((mode !== 'spherical' && mode !== 'yawpitch') || state.mode === mode) return null;
  // the yaw/pitch camera's up leans towards y as the spherical one's does: a look-at camera's roll is the same for both
  const roll =
    state.mode === 'roll'
      ? state.rollDeg
      : state.mode === 'lookat'
        ? anglesOf(currentCamera(state).camera, state.thetaDeg).rollDeg
        : 0;
  return Math.abs(roll) > ROLL_TOLERANCE_DEG ? roll : null;
}

/**
 * The mode chosen: the camera is carried over as each mode can hold it (the spherical one drops the roll: it has none).
 */
export function withMode(state: State, mode: Mode): State {
  if (mode === state.mode) return state;
  if (mode === 'yawpitch') return withYawPitch(state, {});
  if (mode === 'lookat' && state.mode === 'yawpitch') return { ...state, mode, ...lookAtOf(state) };
  if (mode === 'lookat') {
    const c = currentCamera(state).camera;
    // its own up: at a pole, y would be refused
    return {
      ...state,
      mode,
      eye: c.eye,
      target: c.target,
      up: state.mode === 'roll' || c.up[1] < 0.999999 ? c.up : WORLD_UP,
    };
  }
  const moved = withSpherical(state, {});
  return { ...moved, mode, rollDeg: mode === 'roll' ? moved.rollDeg : 0 };
}

export function withP(state: State, p: Vec3): State | null {
  return p.every(Number.isFinite) ? { ...state, p } : null;
}

/** The named views of the tipped model (its front, its side), spherical: θ, φ towards its front or its side. */
export type Preset = 'front' | 'side' | 'upright' | 'pole';

export function withPreset(state: State, preset: Preset): State {
  const towards = (d: Vec3) => ({
    thetaDeg: snapNoise(Math.atan2(d[0], d[2]) / DEG),
    phiDeg: snapNoise(Math.acos(d[1]) / DEG),
  });
  switch (preset) {
    case 'front':
      return { ...withMode(state, 'spherical'), ...towards(MODEL_FRONT), target: [0, 0, 0] };
    // along the model's right: its up and y then both lie in the picture's plane… seen edge-on
    case 'side':
      return {
        ...withMode(state, 'spherical'),
        ...towards(vec3.normalize(vec3.cross(MODEL_UP, MODEL_FRONT))),
        target: [0, 0, 0],
      };
    case 'upright': {
      // the front view, then the roll that cancels the model's tilt on screen
      const front = { ...withMode(state, 'roll'), ...towards(MODEL_FRONT), target: [0, 0, 0] as Vec3, rollDeg: 0 };
      const tilt = modelTiltDeg(currentCamera(front).camera);
      return { ...front, rollDeg: tilt === null ? 0 : snapNoise(wrapDeg(-tilt)) };
    }
    case 'pole':
      return { ...withMode(state, 'spherical'), phiDeg: 0 };
  }
}

const FIELDS: Readonly<Record<string, keyof State>> = {
  mode: 'mode',
  eye: 'eye',
  target: 'target',
  up: 'up',
  p: 'p',
  theta: 'thetaDeg',
  phi: 'phiDeg',
  roll: 'rollDeg',
  radius: 'radius',
  yaw: 'yawDeg',
  pitch: 'pitchDeg',
};

/**
 * A set-state message changes what it names as the page's controls would: naming only `theta` moves θ
 * (from look-at, the camera as it is, written in θ, φ, radius), and keeps the rest exactly.
 */
export function applyNamed(current: State, next: State, named: ReadonlySet<string>): State {
  let state = named.has('mode') ? withMode(current, next.mode) : current;
  // in mode 'yawpitch' the eye is the yaw/pitch camera's own
  const yawPitchEye = named.has('eye') && state.mode === 'yawpitch';
  const lookAtNames = (['eye', 'up'] as const).filter((n) => named.has(n) && !(n === 'eye' && yawPitchEye));
  if (lookAtNames.length > 0 || (named.has('target') && state.mode === 'lookat')) {
    const answer = withLookAt(
      state,
      Object.fromEntries(
        [...lookAtNames, ...(named.has('target') ? ['target' as const] : [])].map((n) => [n, next[FIELDS[n] as 'eye']]),
      ),
    );
    if (answer.ok) state = answer.state;
  }
  const sphericalNames = (['theta', 'phi', 'radius', 'roll'] as const).filter((n) => named.has(n));
  if (sphericalNames.length > 0 || (named.has('target') && state.mode !== 'lookat')) {
    state = withSpherical(state, {
      ...Object.fromEntries(sphericalNames.map((n) => [FIELDS[n], next[FIELDS[n]!]])),
      ...(named.has('target') && lookAtNames.length === 0 ? { target: next.target } : {}),
    });
  }
  const yawPitchNames = (['yaw', 'pitch'] as const).filter((n) => named.has(n));
  if (yawPitchNames.length > 0 || yawPitchEye) {
    state = withYawPitch(state, {
      ...Object.fromEntries(yawPitchNames.map((n) => [FIELDS[n], next[FIELDS[n]!]])),
      ...(yawPitchEye ? { eye: next.eye } : {}),
    });
  }
  if (named.has('p')) state = { ...state, p: next.p };
  return state;
}

// ---- derive: everything shown, from the state alone ----

/** (x, y, z, w) ↦ M (x, y, z, w): the lecture's identities act on points (w = 1) and directions (w = 0). */
export function apply4(m: Mat4, v: readonly [number, number, number, number]): [number, number, number, number] {
  return [0, 1, 2, 3].map(
    (r) => m[4 * r]! * v[0] + m[4 * r + 1]! * v[1] + m[4 * r + 2]! * v[2] + m[4 * r + 3]! * v[3],
  ) as [number, number, number, number];
}

const IDENTITY4 = mat4.identity();

/**
 * The model's up as the camera sees it: its angle on screen from the picture's up, positive towards the
 * picture's right (degrees); null when the camera looks along it (it has no direction on screen).
 */
export function modelTiltDeg(c: Camera): number | null {
  const x = vec3.dot(MODEL_UP, c.right),
    y = vec3.dot(MODEL_UP, c.up);
  return Math.hypot(x, y) < ALONG_TOLERANCE ? null : Math.atan2(x, y) / DEG + 0;
}

/** |sin φ| ≤ POLE_SIN_TOLERANCE: the eye on the vertical through the target, where θ no longer moves it. */
export const atPoleDeg = (phiDeg: number): boolean => Math.abs(Math.sin(phiDeg * DEG)) <= POLE_SIN_TOLERANCE;

/**
 * At a pole, the θ that sets the house upright: there the spherical camera's up is −cos φ (sin θ, 0, cos θ),
 * which must point along the house's up seen from above (or below).
 */
function uprightThetaAtPoleDeg(phiDeg: number): number {
  const c = Math.sign(Math.cos(phiDeg * DEG));
  return Math.atan2(-c * MODEL_UP[0], -c * MODEL_UP[2]) / DEG + 0;
}

type Vec4 = [number, number, number, number];

export interface Derived {
  readonly camera: Camera;
  /** The camera in every mode's terms: what the sliders show (θ, φ, radius and roll of this camera). */
  readonly angles: Angles;
  /** camera.lookAt(eye, target, y) refused (the spherical camera at a pole): its message, else null. */
  readonly refusal: string | null;
  /** The spherical camera at a pole (atPoleDeg): up y along the view direction, θ a roll; which pole (0 or 180). */
  readonly atPole: boolean;
  readonly poleDeg: 0 | 180;
  /** The spherical camera within NEAR_POLE_DEG of a pole, not at it. */
  readonly nearPole: boolean;
  /** Cam · View and View · Cam, and how far each is from I. */
  readonly camView: Mat4;
  readonly viewCam: Mat4;
  readonly camViewError: number;
  readonly viewCamError: number;
  /**
   * The lecture's four identities: Cam × e₁…e₄ (= right, up, back, eye) and View × (right, up, back, eye) (= e₁…e₄).
   */
  readonly camColumns: readonly Vec4[];
  readonly viewOfFrame: readonly Vec4[];
  readonly identitiesError: number;
  /** p in view coordinates (View · p), and Cam · (View · p), which is p again. */
  readonly pView: Vec3;
  readonly pBack: Vec3;
  /** The tipped model's up on screen (degrees from the picture's up), null when seen along it. */
  readonly modelTiltDeg: number | null;
  /** |tilt| ≤ UPRIGHT_TOLERANCE_DEG. */
  readonly upright: boolean;
  /**
   * Why the picture is as it is, by the mode: 'roll' (the third angle turns it), 'pole' (the spherical camera
   * at a pole, where θ acts as the roll: uprightThetaDeg sets the house upright), 'stuck' (the spherical
   * camera elsewhere, tipped: it cannot cancel the tilt from here), or null (nothing to say).
   */
  readonly tiltWhy: 'roll' | 'pole' | 'stuck' | null;
  readonly uprightThetaDeg: number | null;
  /** p in front (z_view < 0), in the camera's plane (|z_view| within PLANE_TOLERANCE) or behind. */
  readonly pSide: 'front' | 'plane' | 'behind';
  /**
   * The camera's view direction as yaw and pitch (mode 'yawpitch': the state's yaw and its held pitch), and the
   * spherical camera's θ, φ with the same eye and view direction.
   */
  readonly yawPitch: YawPitch;
  readonly sameSpherical: { readonly thetaDeg: number; readonly phiDeg: number };
  /**
   * Mode 'yawpitch', pitch held: the spherical camera the mode switch gives, from the pitch as given within ±90°
   * (handedOverPitchDeg: it can look along ±y); null when it is sameSpherical.
   */
  readonly handedOver: { readonly thetaDeg: number; readonly phiDeg: number } | null;
  /** The camera looks along ±y (looksAlongY): its yaw is the limit, from its right (yaw = −90° − θ at a pole). */
  readonly alongY: boolean;
  /** Not mode 'yawpitch', and the view direction's |pitch| beyond PITCH_LIMIT_DEG: a yaw/pitch camera would hold it. */
  readonly beyondPitchLimit: boolean;
  /** What the pitch field shows: mode 'yawpitch', the state's pitch as typed; else the view direction's. */
  readonly pitchShownDeg: number;
  /** Mode 'yawpitch' and |pitch| > PITCH_LIMIT_DEG (+ tolerance): held at ±PITCH_LIMIT_DEG, and said. */
  readonly pitchHeld: boolean;
  /** Mode 'yawpitch' and the held pitch within PITCH_LIMIT_TOLERANCE_DEG of ±PITCH_LIMIT_DEG: why the limit. */
  readonly pitchAtLimit: boolean;
  /** |up × back| with up = y: cos(pitch), what lookAt's right is normalized from (0 at ±90°). */
  readonly upCrossBack: number;
}

export function derive(state: State): Derived {
  const { camera: c, refusal } = currentCamera(state);
  const angles = sphericalAnglesOf(state, c);
  const camView = mat4.multiply(c.Cam, c.View);
  const viewCam = mat4.multiply(c.View, c.Cam);
  const e = (i: number): Vec4 => [0, 1, 2, 3].map((j) => (j === i ? 1 : 0)) as Vec4;
  const camColumns = [0, 1, 2, 3].map((i) => apply4(c.Cam, e(i)));
  const frameVectors: Vec4[] = [
    [...c.right, 0],
    [...c.up, 0],
    [...c.back, 0],
    [...c.eye, 1],
  ];
  const viewOfFrame = frameVectors.map((v) => apply4(c.View, v));
  const identitiesError = Math.max(
    ...camColumns.map((col, i) => maxAbs(col.map((x, j) => x - frameVectors[i]![j]!))),
    ...viewOfFrame.map((v, i) => maxAbs(v.map((x, j) => x - e(i)[j]!))),
  );
  const pView = mat4.transformPoint(c.View, state.p);
  const spherical = state.mode === 'spherical' || state.mode === 'roll';
  const atPole = spherical && atPoleDeg(state.phiDeg);
  const tilt = modelTiltDeg(c);
  const upright = tilt !== null && Math.abs(tilt) <= UPRIGHT_TOLERANCE_DEG;
  const tiltWhy =
    state.mode === 'roll' ? 'roll' : !spherical ? null : atPole ? 'pole' : tilt !== null && !upright ? 'stuck' : null;
  const planeTolerance = PLANE_TOLERANCE * Math.max(1, vec3.length(state.p), vec3.length(c.eye));
  return {
    camera: c,
    angles,
    refusal,
    atPole,
    poleDeg: state.phiDeg < 90 ? 0 : 180,
    nearPole: spherical && !atPole && Math.min(state.phiDeg, 180 - state.phiDeg) < NEAR_POLE_DEG,
    camView,
    viewCam,
    camViewError: maxAbs(camView.map((x, i) => x - IDENTITY4[i]!)),
    viewCamError: maxAbs(viewCam.map((x, i) => x - IDENTITY4[i]!)),
    camColumns,
    viewOfFrame,
    identitiesError,
    pView,
    pBack: mat4.transformPoint(c.Cam, pView),
    pSide: Math.abs(pView[2]) <= planeTolerance ? 'plane' : pView[2] < 0 ? 'front' : 'behind',
    modelTiltDeg: tilt,
    upright,
    tiltWhy,
    uprightThetaDeg: tiltWhy === 'pole' ? uprightThetaAtPoleDeg(state.phiDeg) : null,
    ...yawPitchDerived(state, c),
  };
}

/** The yaw/pitch part of derive: the view direction's angles, the held pitch and the limit. */
function yawPitchDerived(state: State, c: Camera) {
  const own = state.mode === 'yawpitch';
  const yawPitch = own ? { yawDeg: state.yawDeg, pitchDeg: heldPitchDeg(state.pitchDeg) } : yawPitchOf(c);
  const beyond = Math.abs(yawPitch.pitchDeg) > PITCH_LIMIT_DEG + PITCH_LIMIT_TOLERANCE_DEG;
  const held = own && Math.abs(state.pitchDeg) > PITCH_LIMIT_DEG + PITCH_LIMIT_TOLERANCE_DEG;
  return {
    yawPitch,
    sameSpherical: sphericalOfYawPitch(yawPitch),
    handedOver: held ? sphericalOfYawPitch({ ...yawPitch, pitchDeg: handedOverPitchDeg(state.pitchDeg) }) : null,
    alongY: looksAlongY(c),
    beyondPitchLimit: !own && beyond,
    pitchShownDeg: own ? state.pitchDeg : yawPitch.pitchDeg,
    pitchHeld: held,
    pitchAtLimit: own && Math.abs(yawPitch.pitchDeg) >= PITCH_LIMIT_DEG - PITCH_LIMIT_TOLERANCE_DEG,
    upCrossBack: vec3.length(vec3.cross(WORLD_UP, c.back)),
  };
}

/**
 * Every conditional sentence of the page and the predicate that decides it in derive (or in the
 * transitions), with its tolerance: the audit list, checked by tests/unit/claims-camera.test.ts.
 */
export const CLAIMS = claims([
  {
    predicate: 'Derived.atPole',
    messages: ['camera.pole', 'camera.tiltPole'],
    tolerance:
      '|sin φ| ≤ POLE_SIN_TOLERANCE = 10⁻¹² (φ = 180° gives 1.2 × 10⁻¹⁶): the eye within 10⁻¹² r of the vertical, θ a roll',
  },
  {
    predicate: 'Derived.refusal',
    messages: ['camera.poleRefusal'],
    tolerance: 'camera.lookAt(eye, target, y) itself: |y × back| ≤ 10⁻¹² ‖y‖, its message quoted',
  },
  {
    predicate: 'Derived.nearPole',
    messages: ['camera.nearPole'],
    tolerance: 'not at the pole, and min(φ, 180° − φ) < NEAR_POLE_DEG = 5°',
  },
  {
    predicate: 'Derived.modelTiltDeg',
    messages: ['camera.tilt', 'camera.tiltNone'],
    tolerance: 'the house’s up projected on the picture shorter than ALONG_TOLERANCE = 10⁻⁶: no direction on screen',
  },
  {
    predicate: 'Derived.upright',
    messages: ['camera.tiltUpright'],
    tolerance:
      '|tilt| ≤ UPRIGHT_TOLERANCE_DEG = 10⁻⁶°; a tilt past it is shown, in × 10ⁿ form if the decimals would read 0',
  },
  {
    predicate: 'Derived.tiltWhy',
    messages: ['camera.tiltRoll', 'camera.tiltPole', 'camera.tiltSpherical'],
    tolerance:
      'the mode; at the pole (atPole) θ is the roll, and uprightThetaDeg sets the house upright; elsewhere the spherical camera, tipped (not upright), cannot cancel it',
  },
  {
    predicate: 'Derived.pSide',
    messages: ['camera.pFront', 'camera.pPlane', 'camera.pBehind'],
    tolerance: '|z_view| ≤ PLANE_TOLERANCE × max(1, ‖p‖, ‖eye‖) = 10⁻¹² ×: in the camera’s plane; else its sign',
  },
  {
    predicate: 'droppedRollDeg',
    messages: ['camera.rollDropped', 'camera.rollDroppedYawPitch'],
    tolerance:
      '|roll| > ROLL_TOLERANCE_DEG = 10⁻⁹°: choosing the spherical or the yaw/pitch camera drops it, said at the mode',
  },
  {
    predicate: 'Derived.pitchHeld',
    messages: ['camera.pitchHeld'],
    tolerance:
      'mode yawpitch and |pitch| > PITCH_LIMIT_DEG + PITCH_LIMIT_TOLERANCE_DEG = 89° + 10⁻⁹°: held at ±89°, the typed value kept and named',
  },
  {
    predicate: 'sceneOutOfSight',
    messages: ['camera.outOfSight'],
    tolerance:
      'every sampled point of the house (9 × 9 × 9 of its box), of the axes (9 each) and p outside the small view’s frustum (40° × 4/3, 0.05 to 100), exactly',
  },
  {
    predicate: 'Derived.alongY',
    messages: ['camera.yawPitchAlongY'],
    tolerance: 'the view direction’s horizontal part ≤ ALONG_Y_TOLERANCE = 10⁻¹²: the yaw read from the camera’s right',
  },
  {
    predicate: 'Derived.beyondPitchLimit',
    messages: ['camera.yawPitchBeyond'],
    tolerance:
      'not mode yawpitch and |pitch| > PITCH_LIMIT_DEG + PITCH_LIMIT_TOLERANCE_DEG: the yaw/pitch camera holds it',
  },
  {
    predicate: 'Derived.handedOver',
    messages: ['camera.yawPitchHandedOver'],
    tolerance: 'Derived.pitchHeld: the spherical camera takes the pitch as given within ±90° (handedOverPitchDeg)',
  },
  {
    predicate: 'Derived.pitchAtLimit',
    messages: ['camera.pitchLimitWhy'],
    tolerance:
      'mode yawpitch and the held |pitch| ≥ PITCH_LIMIT_DEG − PITCH_LIMIT_TOLERANCE_DEG = 89° − 10⁻⁹°: why 89° (at 90° up × back = 0)',
  },
  {
    predicate: 'lookAtCamera → Problem',
    messages: ['camera.problemSame', 'camera.problemZeroUp', 'camera.problemParallel', 'camera.problemNonFinite'],
    tolerance:
      'camera.lookAt’s own tests: eye = target exactly, |up × back| ≤ 10⁻¹² ‖up‖; a URL gives back the defaults of as few named vectors as make the camera exist',
  },
]);

// ---- what the small view sees ----

/** The house's box in its own coordinates (lawn to chimney), sampled on a grid, and the world axes' segments. */
const HOUSE_BOX: readonly [Vec3, Vec3] = [
  [-0.75, -0.39, -0.65],
  [0.75, 0.97, 0.65],
];
/** The world axes drawn (worldAxes(1.8)): from −0.35 × 1.8 to 1.8 on each. */
const AXIS_SPAN = [-0.63, 1.8] as const;
const SAMPLES = 9;
const steps = (a: number, b: number) => Array.from({ length: SAMPLES }, (_, i) => a + ((b - a) * i) / (SAMPLES - 1));
const SCENE_POINTS: readonly Vec3[] = [
  ...steps(HOUSE_BOX[0][0], HOUSE_BOX[1][0]).flatMap((x) =>
    steps(HOUSE_BOX[0][1], HOUSE_BOX[1][1]).flatMap((y) =>
      steps(HOUSE_BOX[0][2], HOUSE_BOX[1][2]).map((z) => quat.rotate(MODEL_ORIENTATION, [x, y, z])),
    ),
  ),
  ...[0, 1, 2].flatMap((axis) =>
    steps(...AXIS_SPAN).map((s) => [0, 1, 2].map((i) => (i === axis ? s : 0)) as unknown as Vec3),
  ),
];

/**
 * Nothing of the scene in sight: the house's points (a 9 × 9 × 9 grid of its box), the axes' (9 on each) and p all
 * outside the small view's frustum (`fovDeg` vertical, `aspect`, from `near` to `far`), so its picture is blank.
 */
export function sceneOutOfSight(
  c: Camera,
  p: Vec3,
  view: { fovDeg: number; aspect: number; near: number; far: number },
) {
  const tanY = Math.tan((view.fovDeg * DEG) / 2),
    tanX = tanY * view.aspect;
  return [...SCENE_POINTS, p].every((point) => {
    const [x, y, z] = mat4.transformPoint(c.View, point);
    const depth = -z;
    return !(depth >= view.near && depth <= view.far && Math.abs(x) <= tanX * depth && Math.abs(y) <= tanY * depth);
  });
}
