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
  /** an angle read to the hundredth of a degree: a URL's angle converted to the unit it was meant in */
  angleFine: 2,
  /** the interpolation parameter t, and a fraction of a path */
  t: 2,
  /** a length or a distance in the scene's units */
  length: 2,
  /** a determinant, a singular value, a scale factor */
  det: 3,
} as const;
export type DecimalsRole = keyof typeof DECIMALS;

/** Significant figures, by role: magnitudes whose scale matters (shown as m × 10ⁿ when tiny or huge). */
export const SIGNIFICANT = {
  /** an error, a residual, a distance that should be 0 */
  error: 2,
  /** a norm or a singular value whose scale is the point (σ_min near a lock) */
  magnitude: 3,
} as const;
export type SignificantRole = keyof typeof SIGNIFICANT;
