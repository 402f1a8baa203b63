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
  angleParams: ['angle', 'twist'],
  mount(ctx) {
    const view = createView(ctx, (which, u) => controls.dragTo(which, u));
    const controls = createControls(ctx, {
      main: view.mainReadout,
      equivalences: view.equivalenceReadout,
      between: view.betweenReadout,
    });
    view.stageCard.prepend(controls.viewSelect);
    ctx.demo.append(
      view.stage,
      h(
        'div',
        { class: 'panels' },
        controls.main,
        view.formulaCard,
        view.matrixCard,
        controls.equivalences,
        controls.between,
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
