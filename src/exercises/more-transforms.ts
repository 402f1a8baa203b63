import type { Definition } from './catalog';

export const MORE_TRANSFORMS: readonly Definition[] = [];
