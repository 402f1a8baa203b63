import { runPage } from '../../ui/page';
import { h } from '../../ui/dom';
import { meta } from './meta';
import { messages } from './messages';
import { derive, follow, parse, serialize, type Derived, type State } from './state';
import { createView } from './view';
import { createControls } from './controls';

runPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  follow,
  angleParams: ['theta', 'phi', 'roll'],
  mount(ctx) {
    const view = createView(ctx, (dTheta, dPhi) => controls.orbit(dTheta, dPhi));
    const controls = createControls(ctx, { stuck: view.stuckReadout });
    ctx.demo.append(
      view.stage,
      h(
        'div',
        { class: 'panels' },
        controls.main,
        controls.stuck,
        view.matricesCard,
        view.identitiesCard,
        view.pointCard,
      ),
    );
    return {
      update(state, derived) {
        controls.update(state, derived);
        view.update(state, derived);
      },
    };
  },
});
