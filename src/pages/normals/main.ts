import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, applyNamed, parse, serialize, type Derived, type State } from './state';
import { rendersCard } from './cards/renders';
import { modelMatrixCard } from './cards/model-matrix';
import { arrowsCard } from './cards/arrows';
import { derivationCard } from './cards/derivation';
import { specialCasesCard } from './cards/special-cases';
import { mirrorSingularCard } from './cards/mirror-singular';
import { codeCard } from './cards/code';

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  applyNamed,
  angleParams: ['turn'],
  cards: (ctx) => ({
    stage: rendersCard(ctx),
    panels: [
      modelMatrixCard(ctx),
      arrowsCard(ctx),
      derivationCard(ctx),
      specialCasesCard(ctx),
      mirrorSingularCard(ctx),
      codeCard(ctx),
    ],
  }),
});
