import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = {
  id: 'arcball',
  title: 'arcball.title',
  goal: 'arcball.goal',
  section: 'arcball.section',
};
