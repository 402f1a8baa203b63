import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, parse, serialize, type Derived, type State } from './state';
import { methodsCard } from './cards/methods';
import { keyCard } from './cards/key';
import { stepsCard } from './cards/steps';
import { detOverTCard } from './cards/det-over-t';
import { polarCard } from './cards/polar';
import { orderCard } from './cards/order';
import { screwCard } from './cards/screw';

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  cards: (ctx) => ({
    stage: methodsCard(ctx),
    panels: [
      keyCard(ctx, 'm1'),
      keyCard(ctx, 'm2'),
      screwCard(ctx),
      stepsCard(ctx),
      detOverTCard(ctx),
      polarCard(ctx),
      orderCard(ctx),
    ],
  }),
});
