/** The exercises beyond the contract's table, one or more per lecture section (their order: order.ts). */
import { MORE_ROTATIONS } from './more-rotations';
import { MORE_TRANSFORMS } from './more-transforms';
import type { Definition } from './catalog';

export const MORE: readonly Definition[] = [...MORE_ROTATIONS, ...MORE_TRANSFORMS];
