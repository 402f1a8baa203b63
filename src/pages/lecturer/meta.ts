import type { RegisteredMeta } from '../../registry';

/** Registered, but no step of the lecture (no `lecture`): the gallery's parts and previous/next leave it out. */
export const meta: RegisteredMeta = {
  id: 'lecturer',
  title: 'lecturer.title',
  goal: 'lecturer.goal',
  section: 'lecturer.section',
};
