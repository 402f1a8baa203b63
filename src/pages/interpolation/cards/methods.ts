/** The four methods' colours and names, as every card of the interpolation page shows them. */
import { METHOD_COLOURS } from '../../../ui/palette';
import type { MessageKey } from '../../../i18n';
import type { Method } from '../state';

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
