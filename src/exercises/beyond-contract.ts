/**
 * The exercises beyond the contract's table (exercises-api.md), one or more per lecture section: the
 * rotations' and the transforms'. Their order on the page: order.ts.
 */
import { MORE_ROTATIONS } from './more-rotations';
import { MORE_TRANSFORMS } from './more-transforms';
import type { Definition } from './catalog';

export const BEYOND_CONTRACT: readonly Definition[] = [...MORE_ROTATIONS, ...MORE_TRANSFORMS];
