/** The convention and the three angles α β γ (sliders), and "go to gimbal lock". */
import { h } from '../../../ui/dom';
import { eulerInputs } from '../../../ui/euler-inputs';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { atLock, withAngle, withConvention, type Derived, type State } from '../state';

export function anglesCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const inputs = eulerInputs(
    t,
    ctx.lang,
    (c) => set((s) => withConvention(s, c)),
    (i, deg) => set((s) => withAngle(s, i, deg)),
    ctx.angleUnit,
  );
  const lockButton = h('button', { type: 'button', class: 'primary', text: t('euler.lockButton') });
  lockButton.addEventListener('click', () => set(atLock));
  return {
    id: 'angles',
    el: cardSection('card', 'angles-heading', t('shared.eulerAngles'), ...inputs.elements, lockButton),
    update: (state) => inputs.update(state.convention, state.anglesDeg),
  };
}
