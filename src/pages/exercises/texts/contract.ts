/**
 * The texts of the contract's 14 exercises (exercises-api.md), by id: 4×4 transforms, Euler angles, quaternions and
 * axis-angle.
 */
import { EULER_TEXTS } from './contract-euler';
import { ROTATION_TEXTS } from './contract-rotations';
import { TRANSFORM_TEXTS } from './contract-transforms';
import type { ExerciseText } from './types';

export const CONTRACT_TEXTS: Readonly<Record<string, ExerciseText>> = {
  ...TRANSFORM_TEXTS,
  ...EULER_TEXTS,
  ...ROTATION_TEXTS,
};
