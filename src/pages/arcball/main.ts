import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, applyNamed, parse, serialize, type Derived, type State } from './state';
import { stageCard } from './cards/stage';
import { objectCard } from './cards/object';
import { cursorsCard } from './cards/cursors';
import { algorithmCard } from './cards/algorithm';
import { driftCard } from './cards/drift';
import { invarianceCard } from './cards/invariance';
import { beyondCard } from './cards/beyond';

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  applyNamed,
  cards(ctx) {
    const stage = stageCard(ctx);
    return {
      stage,
      panels: [
        objectCard(ctx, stage),
        cursorsCard(ctx),
        algorithmCard(ctx),
        driftCard(ctx),
        invarianceCard(ctx),
        beyondCard(ctx),
      ],
    };
  },
});
