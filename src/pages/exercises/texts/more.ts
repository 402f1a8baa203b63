import { MORE_ROTATIONS_TEXTS } from './more-rotations';
import { MORE_TRANSFORMS_TEXTS } from './more-transforms';
import type { ExerciseText } from './types';

export const MORE_TEXTS: Readonly<Record<string, ExerciseText>> = { ...MORE_ROTATIONS_TEXTS, ...MORE_TRANSFORMS_TEXTS };
