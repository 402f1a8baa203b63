/** The rotation: the axis n, θ and v typed or dragged, with what the page did to the axis and the special angles. */
import { h, setText } from '../../../ui/dom';
import { angleSlider } from '../../../ui/widgets';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { ANGLE_RANGE_DEG, withAngle, withAxis, withV, type Derived, type State } from '../state';
import { vectorField } from './inputs';

export function rotationCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const axisField = vectorField(ctx, t('axisAngle.axis'), t('axisAngle.zeroAxis'), withAxis);
  const angleInput = angleSlider({
    label: 'θ',
    name: 'angle',
    minDeg: ANGLE_RANGE_DEG[0],
    maxDeg: ANGLE_RANGE_DEG[1],
    t,
    lang: ctx.lang,
    unit: ctx.angleUnit,
    onInput: (deg) => ctx.setState(withAngle(ctx.getState(), deg)),
  });
  const vField = vectorField(ctx, t('axisAngle.v'), t('axisAngle.zeroV'), withV);
  const axisNote = h('p', { class: 'explain' });
  const specialNote = h('p', { class: 'warning', role: 'status' });
  const el = h(
    'section',
    { class: 'card', 'aria-labelledby': 'aa-rotation-heading' },
    h('h2', { id: 'aa-rotation-heading', text: t('axisAngle.rotation') }),
    axisField.el,
    angleInput.el,
    vField.el,
    h('div', {}, axisNote, specialNote),
  );
  const tuple = (values: readonly number[]) => format.tuple(values, 'entryFull');
  const angle = (deg: number) => format.angle(deg, 'angleFine');

  return {
    id: 'rotation',
    el,
    update(state, d) {
      // a compact embed shows the controls of the view it shows: u1, u2 and ψ with the rotation between them
      el.classList.toggle('secondary', state.view === 'between');
      axisField.set(state.axis);
      angleInput.set(state.angleDeg);
      vField.set(state.v);
      setText(
        axisNote,
        d.n.normalized
          ? t('axisAngle.axisNormalized', {
              typed: tuple(state.axis),
              length: format.magnitude(d.n.length, 'nearOne'),
              n: tuple(d.n.unit),
            })
          : '',
      );
      axisNote.hidden = !d.n.normalized;
      setText(
        specialNote,
        d.special === 'identity'
          ? t('axisAngle.identity', { angle: angle(state.angleDeg) })
          : d.special === 'halfTurn'
            ? t('axisAngle.halfTurn', { angle: angle(state.angleDeg) })
            : '',
      );
    },
  };
}
