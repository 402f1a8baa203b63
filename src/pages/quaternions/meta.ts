import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'quaternions',
  title: 'quaternions.title',
  goal: 'quaternions.goal',
  section: 'quaternions.section',
  lecture: { part: 'part.rotations', step: 4 },
};
