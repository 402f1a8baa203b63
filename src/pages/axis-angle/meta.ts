import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'axis-angle',
  title: 'axis-angle.title',
  goal: 'axis-angle.goal',
  section: 'axis-angle.section',
  lecture: { part: 'part.rotations', step: 3 },
};
