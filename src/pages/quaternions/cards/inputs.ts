/** q1 and q2 typed or turned by their θ sliders, and −q1. */
import { h, setText } from '../../../ui/dom';
import { angleSlider, numbersField } from '../../../ui/widgets';
import { codeNumber } from '../../../ui/readout';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Quat } from '../../../math';
import {
  COMPONENT_LIMIT,
  negate1,
  withAngle,
  withQuat,
  type Derived,
  type Refusal,
  type State,
  type Which,
} from '../state';

export const SUB = { 1: '₁', 2: '₂' } as const;

/** A field's commit: the next state, or the sentence that says why not. */
export function committer(ctx: PageContext<State>) {
  const { t } = ctx;
  // the limit written as the URL's notice writes it (formatNumber would say 1.00 × 10⁶)
  const refusal = (why: Refusal) =>
    why === 'zero' ? t('quaternions.zero') : t('quaternions.tooLarge', { limit: codeNumber(COMPONENT_LIMIT) });
  return (next: State | Refusal) => {
    if (typeof next === 'string') return refusal(next);
    ctx.setState(next);
    return null;
  };
}

/** One quaternion's field, θ slider and notes. */
function quaternionInput(ctx: PageContext<State>, which: Which) {
  const { t, lang, angleUnit, format } = ctx;
  const commit = committer(ctx);
  const field = numbersField({
    label: t('quaternions.quatLabel', { sub: SUB[which] }),
    count: 4,
    t,
    lang,
    onCommit: (values) => commit(withQuat(ctx.getState(), which, values as unknown as Quat)),
  });
  const theta = angleSlider({
    label: `θ${SUB[which]}`,
    name: `theta${which}`,
    minDeg: -360,
    maxDeg: 360,
    t,
    lang,
    unit: angleUnit,
    onInput: (deg) => ctx.setState(withAngle(ctx.getState(), which, deg)),
  });
  const about = h('p', { class: 'value' });
  const nonUnit = h('p', { class: 'warning', role: 'status' });
  const nonUnitMore = h('p', { class: 'explain' });
  const sub = SUB[which];
  return {
    els: [field.el, theta.el, about, nonUnit, nonUnitMore],
    update(state: State, d: Derived) {
      const [q, axis, angleDeg, u, norm, unit] =
        which === 1
          ? [state.q1, state.axis1, d.angle1Deg, d.u1, d.norm1, d.unit1]
          : [state.q2, state.axis2, d.angle2Deg, d.u2, d.norm2, d.unit2];
      field.set(q);
      theta.set(angleDeg);
      setText(about, t('quaternions.about', { sub, axis: format.tuple(axis, 'entryFull') }));
      setText(
        nonUnit,
        unit
          ? ''
          : t('quaternions.nonUnit', {
              sub,
              norm: format.magnitude(norm, 'nearOne'),
              normalized: format.tuple(u, 'entryFull', 'scientific'),
            }),
      );
      setText(
        nonUnitMore,
        unit ? '' : t('quaternions.nonUnitMore', { sub, squared: format.magnitude(norm ** 2, 'nearOne') }),
      );
      nonUnitMore.hidden = unit;
    },
  };
}

export function inputsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const q1 = quaternionInput(ctx, 1),
    q2 = quaternionInput(ctx, 2);
  const negate = h('button', { type: 'button', class: 'primary', text: t('quaternions.negate') });
  negate.addEventListener('click', () => ctx.setState(negate1(ctx.getState())));
  const el = cardSection(
    'card stack-fields',
    'inputs-heading',
    t('quaternions.inputs'),
    h('p', { class: 'explain', text: t('quaternions.order') }),
    ...q1.els,
    negate,
    ...q2.els,
  );
  return {
    id: 'inputs',
    el,
    update(state, d) {
      q1.update(state, d);
      q2.update(state, d);
    },
  };
}
