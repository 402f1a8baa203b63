/**
 * The exercises' values, as the contract (exercises-api.md) writes them: angles in degrees (what a
 * student types), vectors of 3 numbers, quaternions [x, y, z, w], matrices as plain row-major arrays
 * of 9 or 16 numbers, an Euler answer as its three angles in degrees for the exercise's `conv`.
 */
export type AnswerKind = 'number' | 'vec3' | 'quat' | 'mat3' | 'mat4' | 'euler' | 'axisAngle' | 'expression';

export interface AxisAngleAnswer {
  readonly axis: readonly number[];
  readonly angleDeg: number;
}

export type Answer = number | readonly number[] | AxisAngleAnswer | string;

export type Mistake =
  | 'transposed'
  | 'reversed-order'
  | 'degrees-radians'
  | 'passive'
  | 'not-normalized'
  | 'long-path'
  | 'not-inverse-transpose'
  | 'translation-sign'
  | 'malformed'
  /** ArcBall: the sphere's z = √(1 − d²) used past d = 1/√2, where the lecture switches to the hyperbola. */
  | 'sphere-only'
  /** Rodrigues: the slide's summary cos θ I + sin θ K + (1 − cos θ) K², where K² = n nᵀ − I is not the n nᵀ meant. */
  | 'slide-k-squared';

export interface Instance {
  readonly id: string;
  readonly seed: number;
  readonly params: Readonly<Record<string, unknown>>;
  /** One correct answer of the exercise's kind. */
  readonly answer: Answer;
}

export interface Verdict {
  readonly correct: boolean;
  readonly mistake?: Mistake;
  readonly message: string;
}

export type Lang = 'en' | 'fr';
