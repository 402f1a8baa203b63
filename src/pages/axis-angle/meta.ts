import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = {
  id: 'axis-angle',
  title: 'axisAngle.title',
  goal: 'axisAngle.goal',
  section: 'axisAngle.section',
};
