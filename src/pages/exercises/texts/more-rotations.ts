import type { ExerciseText } from './types';

export const MORE_ROTATIONS_TEXTS: Readonly<Record<string, ExerciseText>> = {};
