import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'camera',
  title: 'camera.title',
  goal: 'camera.goal',
  section: 'camera.section',
  lecture: { part: 'part.transforms', step: 8 },
};
