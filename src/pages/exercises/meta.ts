import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'exercises',
  title: 'exercises.title',
  goal: 'exercises.goal',
  section: 'exercises.section',
  lecture: { part: 'part.exercises', step: 11 },
};
