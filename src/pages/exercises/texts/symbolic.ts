import type { ExerciseText } from './types';

export const SYMBOLIC_TEXTS: Readonly<Record<string, ExerciseText>> = {};
