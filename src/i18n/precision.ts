/**
 * How many digits a number gets, by what it is: one table for every page. A readout names its number's
 * role (`format.number(x, 'entry')`), never a digit count, so that changing a role here changes it on
 * every page, in text and in formulas alike. Each role keeps the digits its numbers had when the pages
 * chose them by hand; where a sentence's truth needs more (two values that must read apart), derive
 * chooses the count and the card asks `format.withDecimals(role, count)`.
 */

/** Fixed decimals, by role. An angle's decimals are for degrees: in radians it gets two more. */
export const DECIMALS = {
  // Entries of matrices, vectors and quaternions
  /** an entry of a matrix, a vector or a quaternion in a formula or a readout sentence */
  entry: 3,
  /** an entry written out in full: a matrix readout's lecture layout, a table of numbers */
  entryFull: 4,
  /** an entry of matrices set side by side in one formula: two or more must fit a card's width */
  entryCompact: 2,
  /** a quaternion's components, typed or normalized: one decimal more than an entry written in full */
  quaternion: 5,
  /** a dot product or a cosine that a sentence calls 0 or not (normals' ZERO_COS is half its last digit) */
  dot: 4,
  /** a matrix's trace near −1, whose last digits decide what the shortcut loses */
  trace: 6,
  /** a value that only rounding moves from its exact one (det R = 1, ‖q‖ = 1): enough decimals to show it */
  exact: 12,

  // Angles (degrees; radians two more)
  /** an angle (degrees) */
  angle: 1,
  /** an angle that is whole by construction: a lock at 90°, a preset */
  angleWhole: 0,
  /** an angle read to the hundredth: measured rather than set (θ of q and −q, a tilt, an error between directions) */
  angleFine: 2,
  /** the most decimals an angle the reader typed is written with (fewer when it has fewer: 60°, 12.35°) */
  angleTyped: 2,
  /** a distance in angle whose smallness is the point (how far from a gimbal lock) */
  angleDistance: 2,
  /** an angle written out in full: a preset just short of a half turn (179.9999°) */
  angleFull: 4,
  /** an angle left over that should be small, its size the point: a closed gesture's end drift */
  angleResidual: 4,
  /** an angle that may be tiny (between nearly parallel vectors): many decimals, and m × 10ⁿ below them */
  angleTiny: 6,
  /** a rate of change: degrees of the angles per degree turned */
  rate: 2,

  // Lengths, determinants, parameters
  /** the interpolation parameter t, and a fraction of a path */
  t: 2,
  /** a length or a distance in the scene's units */
  length: 2,
  /** a length from a fixed list, tenths by construction (the drift's loop sizes) */
  lengthPreset: 1,
  /** a length beside entries written out in full (‖p̄ − c_box‖ beside p̄ and c_box) */
  lengthFull: 4,
  /** a determinant, a singular value, a scale factor */
  det: 3,
  /** a determinant written out in full: a typed matrix's, one whose sign or 0 a sentence rests on */
  detFull: 4,
  /** a number said in passing: the 3D view's one-line description, an aside in a warning */
  brief: 2,
  /** a number whole by construction: a tick, a count, a percentage, a seed */
  whole: 0,
} as const;
export type DecimalsRole = keyof typeof DECIMALS;

/** Significant figures, by role: magnitudes whose scale matters (shown as m × 10ⁿ when tiny or huge). */
export const SIGNIFICANT = {
  /** an error, a residual, a distance that should be 0, a ratio of errors */
  error: 2,
  /** a norm or a singular value whose scale is the point (σ_min near a lock) */
  magnitude: 3,
  /** a matrix's stretches (singular values) listed side by side, to compare them */
  stretch: 4,
  /** a length that may be tiny (a chord, a radius, how far a point moves): 1.745 × 10⁻⁶ rather than 0.000 */
  tinyLength: 4,
  /** a uniform scale factor s (M = s Q), which may be 10⁻³⁰⁰ as well as 10³⁰⁰ */
  scaleFactor: 4,
  /** a norm near 1 whose distance from 1 is the point (a typed quaternion or axis off unit: 1.000002) */
  nearOne: 7,
  /** every figure a double holds (one angle computed in three ways, to see the digits one loses) */
  double: 16,
} as const;
export type SignificantRole = keyof typeof SIGNIFICANT;
