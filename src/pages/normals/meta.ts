import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'normals',
  title: 'normals.title',
  goal: 'normals.goal',
  section: 'normals.section',
  lecture: { part: 'part.transforms', step: 10 },
};
