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
  mount(ctx) {
    const view = createView(ctx);
    const controls = createControls(ctx, {
      algebra: view.algebraReadout,
      rotation: view.rotationReadout,
      matrix: view.matrixReadout,
    });
    ctx.demo.append(
      view.stage,
      h(
        'div',
        { class: 'panels' },
        controls.inputs,
        controls.algebra,
        view.product,
        controls.rotation,
        view.composition,
        view.negation,
        view.unit,
        controls.matrix,
        view.picture,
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
