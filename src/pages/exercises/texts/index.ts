/** Every exercise's statement, hints, solution and concept link, by id (tests: tests/unit/exercise-texts.test.ts). */
import { CONTRACT_TEXTS } from './contract';
import { BEYOND_CONTRACT_TEXTS } from './beyond-contract';
import { SYMBOLIC_TEXTS } from './symbolic';
import type { ExerciseText } from './types';

export type { Bilingual, ConceptLink, ExerciseText, Params } from './types';

export const TEXTS: Readonly<Record<string, ExerciseText>> = {
  ...CONTRACT_TEXTS,
  ...BEYOND_CONTRACT_TEXTS,
  ...SYMBOLIC_TEXTS,
};
