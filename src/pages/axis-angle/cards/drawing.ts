/** What the 3D view and its legend share: the vectors' colours and names. */

/**
 * Dark enough for their labels to read on the view's near-white (contrast ≥ 4.5), and apart from the world axes' hues.
 */
export const COLORS = {
  n: 0x222222,
  v: 0x5a6270,
  par: 0x5e3c99,
  perp: 0x9a5b00,
  cross: 0x00697a,
  prime: 0xb2186b,
} as const;
export const U1_COLOR = COLORS.perp;
export const U2_COLOR = COLORS.prime;
export const GUIDE_COLOR = 0xa9afb8;
export const css = (color: number) => `#${color.toString(16).padStart(6, '0')}`;

export const NAMES = {
  par: 'v∥',
  perp: 'v⊥',
  prime: 'v′',
  cross: 'n×v',
  terms: ['cos θ v', 'sin θ n×v', '(1 − cos θ)(v·n) n'],
} as const;
