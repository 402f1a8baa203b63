import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = {
  id: 'normals',
  title: 'normals.title',
  goal: 'normals.goal',
  section: 'normals.section',
};
