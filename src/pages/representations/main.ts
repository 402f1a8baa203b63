import { startPage } from '../run';
import { h } from '../../ui/dom';
import { meta } from './meta';
import { messages } from './messages';
import { derive, follow, parse, serialize, type Derived, type State } from './state';
import { createView } from './view';
import { createControls } from './controls';

startPage<State, Derived>({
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
    ctx.demo.append(
      view.stage,
      h(
        'div',
        { class: 'panels' },
        controls.euler,
        controls.matrix,
        controls.axisAngle,
        controls.quaternion,
        controls.passive,
        view.readouts,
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
