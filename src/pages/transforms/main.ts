import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, applyNamed, parse, serialize, type Derived, type State } from './state';
import { stageCard } from './cards/stage';
import { controlsCard } from './cards/controls';
import { formulasCard } from './cards/formulas';
import { storageCard } from './cards/storage';
import { exercisesCard } from './cards/exercises';

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  applyNamed,
  angleParams: ['euler'],
  cards: (ctx) => ({
    stage: stageCard(ctx),
    panels: [controlsCard(ctx), formulasCard(ctx), storageCard(ctx), exercisesCard(ctx)],
  }),
});
