import type { Definition } from './catalog';

export const MORE_ROTATIONS: readonly Definition[] = [];
