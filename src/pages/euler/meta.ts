import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'euler',
  title: 'euler.title',
  goal: 'euler.goal',
  section: 'euler.section',
  lecture: { part: 'part.rotations', step: 2 },
};
