import type { ExerciseText } from './types';

export const CONTRACT_TEXTS: Readonly<Record<string, ExerciseText>> = {};
