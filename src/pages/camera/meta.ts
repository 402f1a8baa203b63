import type { PageMeta } from '../../ui/page';

export const meta: PageMeta = { id: 'camera', title: 'camera.title', goal: 'camera.goal', section: 'camera.section' };
