import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'transforms',
  title: 'transforms.title',
  goal: 'transforms.goal',
  section: 'transforms.section',
  lecture: { part: 'part.transforms', step: 7 },
};
