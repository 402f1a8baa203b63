/**
 * The page's state: one rotation, held as the Euler angles (degrees) of the chosen convention, so
 * that the angles a student types stay as typed (at gimbal lock too). Everything else is derived.
 */
import { axisAngle, euler, mat3, quat, type AxisAngle, type EulerConvention, type Mat3, type Quat, type Vec3 } from '../../math';
import { ParamReader, urlNumbers } from '../../ui/url';
import { LAYOUTS, type Layout } from '../../ui/readout';
import { canonicalAnglesDeg, convertAnglesDeg, toDeg, toRad } from '../../ui/euler-params';
import type { Parsed } from '../../ui/page';

export interface State {
  readonly convention: EulerConvention;
  readonly anglesDeg: Vec3;
  readonly passive: boolean;
  readonly layout: Layout;
}

export const DEFAULT_STATE: State = { convention: 'XYZ', anglesDeg: [30, 20, 45], passive: false, layout: 'lecture' };

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const convention = read.oneOf('conv', euler.CONVENTIONS, DEFAULT_STATE.convention);
  const anglesDeg = canonicalAnglesDeg(read.numbers('euler', 3, DEFAULT_STATE.anglesDeg, -1e4, 1e4) as unknown as Vec3, convention);
  const state: State = {
    convention,
    anglesDeg,
    passive: read.flag('passive', DEFAULT_STATE.passive),
    layout: read.oneOf('layout', LAYOUTS, DEFAULT_STATE.layout),
  };
  return { state, ignored: read.ignored };
}

export function serialize(state: State): URLSearchParams {
  const p = new URLSearchParams();
  p.set('conv', state.convention);
  p.set('euler', urlNumbers(state.anglesDeg));
  if (state.passive) p.set('passive', '1');
  if (state.layout !== DEFAULT_STATE.layout) p.set('layout', state.layout);
  return p;
}

// ---- transitions: every input gives a new state through one of these (pure, tested) ----

export { withAngle } from '../../ui/euler-params';

export function withRotation(state: State, q: Quat): State {
  return { ...state, anglesDeg: toDeg(euler.fromQuat(q, state.convention)) };
}

/** Another convention for the same rotation. */
export function withConvention(state: State, convention: EulerConvention): State {
  return { ...state, convention, anglesDeg: convertAnglesDeg(state.anglesDeg, state.convention, convention) };
}

export function rotationOf(state: State): Quat {
  return quat.fromEuler(toRad(state.anglesDeg), state.convention);
}

/** A typed matrix: accepted when within 1e-3 of a rotation (then its nearest rotation is used). */
export const MATRIX_TOLERANCE = 1e-3;
export interface MatrixCheck {
  readonly orthogonality: number;
  readonly determinant: number;
  readonly isRotation: boolean;
  readonly nearest: Mat3;
}
export function checkMatrix(m: Mat3): MatrixCheck {
  const orthogonality = mat3.orthogonalityError(m);
  const determinant = mat3.determinant(m);
  return {
    orthogonality, determinant,
    isRotation: orthogonality <= MATRIX_TOLERANCE && Math.abs(determinant - 1) <= MATRIX_TOLERANCE,
    nearest: mat3.polar(m).R,
  };
}

/** A typed quaternion: any non-zero one, normalized; its norm is reported. */
export function quatInput(values: readonly number[]): { q: Quat; norm: number } | null {
  const q = values as unknown as Quat;
  const norm = quat.norm(q);
  return norm > 0 && Number.isFinite(norm) ? { q: quat.normalize(q), norm } : null;
}

// ---- derive: everything shown, from the state alone ----

export interface Derived {
  readonly q: Quat;
  readonly R: Mat3;
  /** The matrix shown: R (active) or Rᵀ (passive). */
  readonly shown: Mat3;
  readonly axisAngle: AxisAngle;
  readonly checks: { readonly orthogonality: number; readonly determinant: number; readonly norm: number };
  /** At gimbal lock, the only combination of the outer angles that matters; else null. */
  readonly lockedCombination: 'α + γ' | 'α − γ' | null;
  readonly intrinsic: boolean;
  readonly properEuler: boolean;
  /** The factors of R in application-independent written order, e.g. ['Rx(α)', 'Ry(β)', 'Rz(γ)']. */
  readonly product: readonly { axis: 'x' | 'y' | 'z'; index: 0 | 1 | 2 }[];
}

/** At gimbal lock, the only combination of the outer angles that matters. */
export function lockedCombination(state: State): 'α + γ' | 'α − γ' | null {
  const sign = euler.lockedCombination(toRad(state.anglesDeg), state.convention, 1e-9);
  return sign === null ? null : sign > 0 ? 'α + γ' : 'α − γ';
}

export function derive(state: State): Derived {
  const R = mat3.fromEuler(toRad(state.anglesDeg), state.convention);
  const q = rotationOf(state);
  const info = euler.conventionInfo(state.convention);
  const letters = [...state.convention.toLowerCase()] as ('x' | 'y' | 'z')[];
  const factors = letters.map((axis, index) => ({ axis, index: index as 0 | 1 | 2 }));
  return {
    q, R,
    shown: state.passive ? mat3.transpose(R) : R,
    axisAngle: axisAngle.fromQuat(q),
    checks: { orthogonality: mat3.orthogonalityError(R), determinant: mat3.determinant(R), norm: quat.norm(q) },
    lockedCombination: lockedCombination(state),
    intrinsic: info.intrinsic,
    properEuler: info.properEuler,
    product: info.intrinsic ? factors : [...factors].reverse(),
  };
}

