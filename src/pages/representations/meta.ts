import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'representations',
  title: 'representations.title',
  goal: 'representations.goal',
  section: 'representations.section',
  lecture: { part: 'part.rotations', step: 1 },
};
