import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'affine',
  title: 'affine.title',
  goal: 'affine.goal',
  section: 'affine.section',
  lecture: { part: 'part.interpolation', step: 6 },
};
