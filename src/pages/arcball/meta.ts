import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'arcball',
  title: 'arcball.title',
  goal: 'arcball.goal',
  section: 'arcball.section',
  lecture: { part: 'part.transforms', step: 9 },
};
