import { runPage } from '../../ui/page';
import { h } from '../../ui/dom';
import { meta } from './meta';
import { messages } from './messages';
import { derive, follow, parse, serialize, withCursor, withTurn, type Derived, type State } from './state';
import { createView } from './view';
import { createControls } from './controls';

runPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  follow,
  mount(ctx) {
    const view = createView(ctx, {
      cursor: (which, p) => {
        const next = withCursor(ctx.getState(), which, p);
        if (next) ctx.setState(next);
      },
      turn: (q) => ctx.setState(withTurn(ctx.getState(), q)),
    });
    const controls = createControls(ctx, {
      cursorsReadout: view.cursorsReadout,
      showKeyboardCursor: view.showKeyboardCursor,
    });
    ctx.demo.append(
      view.stage,
      h(
        'div',
        { class: 'panels' },
        controls.object,
        controls.cursors,
        view.formulaCard,
        controls.drift,
        controls.invariance,
        controls.beyond,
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
