import { h } from './dom';

/**
 * One colour per interpolation method, the same on every page and in every plot (Okabe-Ito hues,
 * darkened where needed for text on white): the naive component-wise lerp is always vermillion, the
 * right answer (SLERP, the lecture's seven steps) always blue. Colour is never the only cue: each
 * method is also named next to what it draws.
 */
export const METHOD_COLOURS = {
  /** (1 − t) A + t B on the entries of a 3×3 or 4×4 matrix */
  componentwise: '#c34a00',
  /** linear interpolation of Euler angles */
  eulerLerp: '#9e3d7a',
  /** LERP of quaternions, normalized (nlerp) */
  nlerp: '#007a5a',
  /** SLERP; on the affine page, the lecture's seven steps (SLERP of the polar rotations) */
  slerp: '#0a5fa0',
  /** rigid only: translation lerp + SLERP, the rest dropped */
  rigid: '#8a6d00',
  /** key frames and other references */
  reference: '#6b7280',
  /** the affine page's screw (issue 25, part 3): the rigid parts as one turn about an axis and a slide along it */
  screw: '#6a3d9a',
} as const;

/** A method's name in its colour after a swatch of it: the same tag in every table, legend and readout. */
export function methodTag(name: string, colour: string): HTMLElement {
  return h(
    'span',
    { class: 'method-tag' },
    h('span', { class: 'swatch', style: `background: ${colour}`, 'aria-hidden': 'true' }),
    h('span', { class: 'method-name', style: `color: ${colour}`, text: name }),
  );
}
