import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'representations',
  title: 'rep.title',
  goal: 'rep.goal',
  section: 'rep.section',
  lecture: { part: 'part.rotations', step: 1 },
};
