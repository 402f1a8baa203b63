/** The texts of the exercises beyond the contract's table (src/exercises/beyond-contract.ts). */
import { MORE_ROTATIONS_TEXTS } from './more-rotations';
import { MORE_TRANSFORMS_TEXTS } from './more-transforms';
import type { ExerciseText } from './types';

export const BEYOND_CONTRACT_TEXTS: Readonly<Record<string, ExerciseText>> = {
  ...MORE_ROTATIONS_TEXTS,
  ...MORE_TRANSFORMS_TEXTS,
};
