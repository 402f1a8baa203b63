/** Active or passive: the matrix that turns the body, or the one that changes a vector's coordinates. */
import { checkbox } from '../../../ui/widgets';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, State } from '../state';

export function passiveCard(ctx: PageContext<State>): Card<State, Derived> {
  const passive = checkbox(ctx.t('representations.passive'), (checked) =>
    ctx.setState({ ...ctx.getState(), passive: checked }),
  );
  passive.el.classList.add('secondary');
  return { id: 'passive', el: passive.el, update: (state) => passive.set(state.passive) };
}
