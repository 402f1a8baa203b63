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
  angleParams: ['from', 'to'],
  mount(ctx) {
    const view = createView(ctx);
    const controls = createControls(ctx, { shortest: view.shortestReadout, canonical: view.canonicalNote });
    view.scrubberSlot.append(controls.scrubber);
    ctx.demo.append(
      view.stage,
      h('div', { class: 'panels' }, controls.ends, view.plots, controls.shortest, view.slerpCard, view.numbersCard),
    );
    return {
      update(state, derived) {
        controls.update(state);
        view.update(state, derived);
      },
    };
  },
});
