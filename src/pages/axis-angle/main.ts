import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, applyNamed, parse, serialize, type Derived, type State } from './state';
import { stageCard } from './cards/stage';
import { rotationCard } from './cards/rotation';
import { formulaCard } from './cards/formula';
import { matrixCard } from './cards/matrix';
import { equivalencesCard } from './cards/equivalences';
import { betweenCard } from './cards/between';

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  applyNamed,
  angleParams: ['angle', 'twist'],
  cards: (ctx) => {
    // built in the order of their fields as before (the fields' generated ids follow it)
    const rotation = rotationCard(ctx);
    const stage = stageCard(ctx);
    return {
      stage,
      panels: [rotation, formulaCard(ctx), matrixCard(ctx), equivalencesCard(ctx), betweenCard(ctx)],
    };
  },
});
