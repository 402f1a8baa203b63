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
  angleParams: ['euler'],
  mount(ctx) {
    const view = createView(ctx);
    const controls = createControls(ctx);
    view.scrubSlot.append(controls.scrub);
    ctx.demo.append(
      view.stage,
      h('div', { class: 'panels' }, controls.main, view.modeCard, view.storageCard, view.exercisesCard),
    );
    return {
      update(state, derived) {
        controls.update(state);
        view.update(state, derived);
      },
    };
  },
});
