import type { RegisteredMeta } from '../../registry';

export const meta: RegisteredMeta = {
  id: 'axis-angle',
  title: 'axisAngle.title',
  goal: 'axisAngle.goal',
  section: 'axisAngle.section',
  lecture: { part: 'part.rotations', step: 3 },
};
