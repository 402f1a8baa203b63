/** The two comparisons every page's checks print ("agrees to 1e-16"): pure, over plain arrays of numbers. */

/** max |aᵢ − bᵢ|: how far apart two matrices or vectors of the same size are, entry by entry. */
export const maxAbsDiff = (a: readonly number[], b: readonly number[]): number =>
  Math.max(...a.map((x, i) => Math.abs(x - b[i]!)));

/** max |vᵢ|: the largest entry of a residual (e.g. of M M⁻¹ − I). */
export const maxAbs = (values: readonly number[]): number => Math.max(...values.map(Math.abs));
