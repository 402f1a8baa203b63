import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, applyNamed, parse, serialize, type Derived, type State } from './state';
import { stageCard } from './cards/stage';
import { eulerAnglesCard } from './cards/euler-angles';
import { matrixInputCard } from './cards/matrix-input';
import { axisAngleCard } from './cards/axis-angle';
import { quaternionCard } from './cards/quaternion';
import { passiveCard } from './cards/passive';
import { readoutsCard } from './cards/readouts';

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
    panels: [
      eulerAnglesCard(ctx),
      matrixInputCard(ctx),
      axisAngleCard(ctx),
      quaternionCard(ctx),
      passiveCard(ctx),
      readoutsCard(ctx),
    ],
  }),
});
