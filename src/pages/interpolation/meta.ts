import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'interpolation',
  title: 'interpolation.title',
  goal: 'interpolation.goal',
  section: 'interpolation.section',
  lecture: { part: 'part.interpolation', step: 5 },
};
