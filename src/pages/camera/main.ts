import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, applyNamed, parse, serialize, type Derived, type State } from './state';
import { stageCard } from './cards/stage';
import { controlsCard } from './cards/controls';
import { stuckCard } from './cards/stuck';
import { matricesCard } from './cards/matrices';
import { identitiesCard } from './cards/identities';
import { pointCard } from './cards/point';
import { librariesCard } from './cards/libraries';
import { yawPitchCard } from './cards/yawpitch';

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  applyNamed,
  angleParams: ['theta', 'phi', 'roll', 'yaw', 'pitch'],
  cards: (ctx) => ({
    stage: stageCard(ctx),
    panels: [
      controlsCard(ctx),
      stuckCard(ctx),
      yawPitchCard(ctx),
      matricesCard(ctx),
      identitiesCard(ctx),
      pointCard(ctx),
      librariesCard(ctx),
    ],
  }),
});
