import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = {
  id: 'quaternions',
  title: 'quaternions.title',
  goal: 'quaternions.goal',
  section: 'quaternions.section',
};
