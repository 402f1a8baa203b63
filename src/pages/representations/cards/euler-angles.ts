/** Euler angles: the convention (24) and three sliders. */
import { eulerInputs } from '../../../ui/euler-inputs';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { withAngle, withConvention, type Derived, type State } from '../state';

export function eulerAnglesCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const inputs = eulerInputs(
    t,
    ctx.lang,
    (c) => ctx.setState(withConvention(ctx.getState(), c)),
    (i, deg) => ctx.setState(withAngle(ctx.getState(), i, deg)),
    ctx.angleUnit,
  );
  return {
    id: 'euler-angles',
    el: cardSection('card', 'euler-heading', t('shared.eulerAngles'), ...inputs.elements),
    update: (state) => inputs.update(state.convention, state.anglesDeg),
  };
}
