/**
 * Each lane's colour: M₁ = TR blue, M₂ = RT purple (Okabe-Ito, darkened for text on white); the pivot's and the
 * centres'.
 */
export const COLOURS = {
  m1: '#0a5fa0',
  m2: '#9e3d7a',
  p0: '#a15c00',
  barycenter: '#007a5a',
  box: '#9e3d7a',
  reference: '#6b7280',
} as const;
