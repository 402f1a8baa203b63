/**
 * How many digits a number gets, by what it is: one table for every page. A readout names its number's
 * role (`format.number(x, 'entry')`), never a digit count, so that changing a role here changes it on
 * every page, in text and in formulas alike.
 */

/** Fixed decimals, by role. An angle's decimals are for degrees: in radians it gets two more. */
export const DECIMALS = {
  /** an entry of a matrix, a vector or a quaternion in a formula or a readout sentence */
  entry: 3,
  /** an entry written out in full: a matrix readout's lecture layout, a table of numbers */
  entryFull: 4,
  /** an angle (degrees) */
  angle: 1,
  /** an angle that is whole by construction: a lock at 90°, a preset */
  angleWhole: 0,
  /** the interpolation parameter t, and a fraction of a path */
  t: 2,
  /** a length or a distance in the scene's units */
  length: 2,
  /** a determinant, a singular value, a scale factor */
  det: 3,
  /** a determinant written out in full, whose sign or 0 a sentence rests on (det M, det Rᵢ of an iteration) */
  detFull: 4,
  /** an angle read to the hundredth of a degree: the error between two directions (0.00° is none), one near 180° */
  angleFine: 2,
  /** a dot product or a cosine that a sentence calls 0 or not (normals' ZERO_COS is half its last digit) */
  dot: 4,
  /** an entry of matrices set side by side in one formula: two or more must fit a card's width */
  entryCompact: 2,
  /** a number said in passing: the 3D view's one-line description, an aside in a warning */
  brief: 2,
} as const;
export type DecimalsRole = keyof typeof DECIMALS;

/** Significant figures, by role: magnitudes whose scale matters (shown as m × 10ⁿ when tiny or huge). */
export const SIGNIFICANT = {
  /** an error, a residual, a distance that should be 0 */
  error: 2,
  /** a norm or a singular value whose scale is the point (σ_min near a lock) */
  magnitude: 3,
  /** a uniform scale factor s (M = s Q), which may be 10⁻³⁰⁰ as well as 10³⁰⁰ */
  scaleFactor: 4,
} as const;
export type SignificantRole = keyof typeof SIGNIFICANT;
