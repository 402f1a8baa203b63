/** The four methods' colours and names, as every card of the interpolation page shows them. */
import { METHOD_COLOURS } from '../../../ui/palette';
import type { MessageKey } from '../../../i18n';
import type { KeyMethod, Method } from '../state';

export const METHOD_COLOUR: Readonly<Record<Method, string>> = {
  matrix: METHOD_COLOURS.componentwise,
  euler: METHOD_COLOURS.eulerLerp,
  lerp: METHOD_COLOURS.nlerp,
  slerp: METHOD_COLOURS.slerp,
};
export const METHOD_NAME: Readonly<Record<Method, MessageKey>> = {
  matrix: 'interpolation.matrix',
  euler: 'interpolation.euler',
  lerp: 'interpolation.lerp',
  slerp: 'interpolation.slerp',
};
/** The names over the four spheres and in the table: short enough for two side by side, and for a compact embed. */
export const METHOD_LABEL: Readonly<Record<Method, MessageKey>> = {
  matrix: 'interpolation.matrixLabel',
  euler: 'interpolation.eulerLabel',
  lerp: 'interpolation.lerp',
  slerp: 'interpolation.slerp',
};

/**
 * Many keys: piecewise SLERP in SLERP's colour; SQUAD in LERP's green, which the multi-key page does not show (its
 * two methods must be told apart at a glance).
 */
export const KEY_METHOD_COLOUR: Readonly<Record<KeyMethod, string>> = {
  keySlerp: METHOD_COLOURS.slerp,
  squad: METHOD_COLOURS.nlerp,
};
export const KEY_METHOD_NAME: Readonly<Record<KeyMethod, MessageKey>> = {
  keySlerp: 'interpolation.keySlerp',
  squad: 'interpolation.squad',
};
