import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, applyNamed, parse, serialize, type Derived, type State } from './state';
import { gimbalCard } from './cards/gimbal';
import { anglesCard } from './cards/angles';
import { tryLostCard } from './cards/try-lost';
import { factorsCard } from './cards/factors';
import { lectureCard } from './cards/lecture';
import { pathsCard } from './cards/paths';

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  applyNamed,
  angleParams: ['euler', 'to'],
  cards: (ctx) => ({
    stage: gimbalCard(ctx),
    panels: [anglesCard(ctx), factorsCard(ctx), tryLostCard(ctx), lectureCard(ctx), pathsCard(ctx)],
  }),
});
