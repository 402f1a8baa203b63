import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = {
  id: 'exercises',
  title: 'exercises.title',
  goal: 'exercises.goal',
  section: 'exercises.section',
};
