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
  /** An interpolation with t and 1 − t swapped: it starts at q2. */
  | 'swapped-t'
  /** det M · (M⁻¹)ᵀ, the cofactor matrix, where (M⁻¹)ᵀ itself was asked. */
  | 'cofactor'
  /** A quaternion's angle halved: arccos |q1 · q2| without the factor 2. */
  | 'half-angle'
  /**
   * Rodrigues: the slides' cos θ I + sin θ K + (1 − cos θ) K², where K² = n nᵀ − I is not the n nᵀ meant (“Axe Angle en
   * Matrice” labels n nᵀ as K², the summary repeats it).
   */
  | 'slide-k-squared'
  /**
   * Euler angles to a matrix: the product of the first Euler slide's matrices, whose R_x and R_z are printed
   * transposed.
   */
  | 'slide-euler-matrices'
  /** A quaternion typed (w, x, y, z), the real part first, where the lecture writes (x, y, z, w). */
  | 'scalar-first'
  /** The inverse of [sR, t; 0 1] with s where 1/s is meant. */
  | 'scale-not-inverted'
  /** The inverse of [sR, t; 0 1] with its translation −Rᵀt: the 1/s forgotten there (the linear part has it). */
  | 'translation-not-scaled'
  /** NLERP (normalized LERP) given for SLERP: they agree only at t = 0, ½ and 1. */
  | 'nlerp';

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
  /**
   * Partial credit (credit.ts): (entries right − free) / (entries − free), in [0, 1], against the equivalent right
   * answer nearest to the given one; 1 when correct, 0 when malformed. A named mistake scores what its entries give.
   */
  readonly score: number;
  /** How many entries the answer has (9 for a 3×3, 4 for an axis-angle: its axis' 3 components and the angle). */
  readonly entries: number;
  /** Of a wrong answer, the entries an answer of zeros would have right too, not credited (a 4×4's last 0 0 0). */
  readonly free: number;
  /** The entries off (indices into the answer's numbers, row-major; an axis-angle's angle is 3), ascending. */
  readonly off: readonly number[];
  /**
   * Which entries are off, in words ("Row 2: entries 1 and 3 are off."): only for a wrong answer of several entries
   * with no named mistake (a transposed matrix is named as such, not as six entries off).
   */
  readonly offMessage?: string;
}

export type Lang = 'en' | 'fr';
