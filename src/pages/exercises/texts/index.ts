/** Every exercise's statement, hints, solution and concept link, by id (tests: tests/unit/exercise-texts.test.ts). */
import { CONTRACT_TEXTS } from './contract';
import { MORE_TEXTS } from './more';
import { SYMBOLIC_TEXTS } from './symbolic';
import type { ExerciseText } from './types';

export type { Bilingual, ConceptLink, ExerciseText, Params } from './types';

export const TEXTS: Readonly<Record<string, ExerciseText>> = { ...CONTRACT_TEXTS, ...MORE_TEXTS, ...SYMBOLIC_TEXTS };
