import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = {
  id: 'transforms',
  title: 'transforms.title',
  goal: 'transforms.goal',
  section: 'transforms.section',
};
