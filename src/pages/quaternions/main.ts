import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, applyNamed, parse, serialize, type Derived, type State } from './state';
import { stageCard } from './cards/stage';
import { inputsCard } from './cards/inputs';
import { algebraCard } from './cards/algebra';
import { productCard } from './cards/product';
import { rotationCard } from './cards/rotation';
import { compositionCard } from './cards/composition';
import { negationCard } from './cards/negation';
import { unitCard } from './cards/unit';
import { matrixCard } from './cards/matrix';
import { pictureCard } from './cards/picture';
import { s3Card } from './cards/s3';

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  applyNamed,
  cards: (ctx) => ({
    stage: stageCard(ctx),
    panels: [
      inputsCard(ctx),
      algebraCard(ctx),
      productCard(ctx),
      rotationCard(ctx),
      compositionCard(ctx),
      negationCard(ctx),
      unitCard(ctx),
      matrixCard(ctx),
      pictureCard(ctx),
      s3Card(ctx),
    ],
  }),
});
