/** The rotation: the axis n, θ and v typed or dragged, with what the page did to the axis and the special angles. */
import { h, setText } from '../../../ui/dom';
import { angleSlider } from '../../../ui/widgets';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { ANGLE_RANGE_DEG, withAngle, withAxis, withV, type Derived, type State } from '../state';
import { vectorField } from './inputs';

export function rotationCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const axisField = vectorField(ctx, t('axis-angle.axis'), t('axis-angle.zeroAxis'), withAxis);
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
  const vField = vectorField(ctx, t('axis-angle.v'), t('axis-angle.zeroV'), withV);
  const axisNote = h('p', { class: 'explain' });
  const specialNote = h('p', { class: 'warning', role: 'status' });
  const el = cardSection(
    'card',
    'aa-rotation-heading',
    t('axis-angle.rotation'),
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
          ? t('axis-angle.axisNormalized', {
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
          ? t('axis-angle.identity', { angle: angle(state.angleDeg) })
          : d.special === 'halfTurn'
            ? t('axis-angle.halfTurn', { angle: angle(state.angleDeg) })
            : '',
      );
    },
  };
}
