import type { ExerciseText } from './types';

export const MORE_TRANSFORMS_TEXTS: Readonly<Record<string, ExerciseText>> = {};
