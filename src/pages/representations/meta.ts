import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = { id: 'representations', title: 'rep.title', goal: 'rep.goal', section: 'rep.section' };
