import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = {
  id: 'interpolation',
  title: 'interpolation.title',
  goal: 'interpolation.goal',
  section: 'interpolation.section',
};
