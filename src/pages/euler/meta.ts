import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = { id: 'euler', title: 'euler.title', goal: 'euler.goal', section: 'euler.section' };
