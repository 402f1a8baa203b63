import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = { id: 'affine', title: 'affine.title', goal: 'affine.goal', section: 'affine.section' };
