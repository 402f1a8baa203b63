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
  angleParams: ['turn'],
  mount(ctx) {
    const view = createView(ctx);
    const controls = createControls(ctx);
    view.flipSlot.append(controls.flip);
    ctx.demo.append(
      view.stage,
      h(
        'div',
        { class: 'panels' },
        controls.main,
        view.tableCard,
        view.derivationCard,
        view.casesCard,
        view.mirrorCard,
        view.codeCard,
      ),
    );
    return {
      update(state, derived) {
        controls.update(state);
        view.update(state, derived);
      },
    };
  },
});
