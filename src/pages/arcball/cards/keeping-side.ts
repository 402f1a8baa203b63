/**
 * d and ‖q‖ with the decimals their projection chose (Projection.dDigits, lengthDigits): an entry's in full, or more
 * where fewer would cross the bound (d against 1/√2, ‖q‖ against 1). The page's formats with that one role widened.
 */
import { formats, type Formats } from '../../../ui/format';
import { DECIMALS } from '../../../i18n';
import type { PageContext } from '../../../ui/page';
import type { State } from '../state';

export const keepingSide = (ctx: PageContext<State>, decimals: number): Formats =>
  formats(ctx.lang, ctx.angleUnit, { ...DECIMALS, entryFull: decimals });
