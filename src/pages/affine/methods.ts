/** The four ways from M₁ to M₂, as every card names and colours them. */
import { METHOD_COLOURS } from '../../ui/palette';
import type { MessageKey } from '../../i18n';
import type { Method } from './state';

export const METHOD_COLOUR: Record<Method, string> = {
  naive: METHOD_COLOURS.componentwise,
  steps: METHOD_COLOURS.slerp,
  rigid: METHOD_COLOURS.rigid,
  screw: METHOD_COLOURS.screw,
};
export const METHOD_NAME: Record<Method, MessageKey> = {
  naive: 'affine.naive',
  steps: 'affine.steps',
  rigid: 'affine.rigid',
  screw: 'affine.screw',
};
export const METHOD_WHAT: Record<Method, MessageKey> = {
  naive: 'affine.naiveWhat',
  steps: 'affine.stepsWhat',
  rigid: 'affine.rigidWhat',
  screw: 'affine.screwWhat',
};
