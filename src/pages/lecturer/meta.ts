import type { PageMeta } from '../../ui/page';

/** Not one of the lecture's pages: the gallery and the previous/next links leave it out (src/catalog.ts's PARTS). */
export const meta: PageMeta = {
  id: 'lecturer',
  title: 'lecturer.title',
  goal: 'lecturer.goal',
  section: 'lecturer.section',
};
