/** The names the euler page's cards share: the angles' letters, the axes, and what is left at the lock. */
import type { Derived } from '../state';

export const GREEK = ['α', 'β', 'γ'] as const;
export const GREEK_TEX = ['\\alpha', '\\beta', '\\gamma'] as const;
export const AXES = ['x', 'y', 'z'] as const;

/** What is left at the lock: outer ± inner, the outer angle being the leftmost factor's (its indices, outer first). */
export const lockPair = (d: Derived): readonly [0 | 2, 0 | 2] => (d.intrinsic ? [0, 2] : [2, 0]);

/** `α + γ` (or `γ − α`): the one combination the angles still set at the lock. */
export function lockCombination(d: Derived): string {
  const [outer, inner] = lockPair(d);
  return `${GREEK[outer]} ${d.lock.sign > 0 ? '+' : '−'} ${GREEK[inner]}`;
}
