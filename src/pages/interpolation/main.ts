import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, applyNamed, parse, serialize, type Derived, type State } from './state';
import { methodsCard } from './cards/at-t';
import { endsCard } from './cards/ends';
import { plotsCard } from './cards/plots';
import { shortestCard } from './cards/shortest';
import { slerpCard } from './cards/slerp';
import { numbersCard } from './cards/numbers';
import { keysCard, twoKeysOnly } from './cards/keys';
import { s3Card } from './cards/s3';

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  applyNamed,
  angleParams: ['from', 'to'],
  cards: (ctx) => {
    // built before the stage, as always: the ends' fields take their element ids before the t slider's
    const ends = endsCard(ctx);
    return {
      stage: methodsCard(ctx),
      panels: [
        ends,
        keysCard(ctx),
        plotsCard(ctx),
        ...[shortestCard(ctx), slerpCard(ctx), numbersCard(ctx), s3Card(ctx)].map(twoKeysOnly),
      ],
    };
  },
});
