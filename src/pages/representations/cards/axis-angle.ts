/** Axis-angle: the axis typed, θ dragged (0…360°), both kept as asked; and the rotation vector θn. */
import { h, setText } from '../../../ui/dom';
import { angleSlider, numbersField } from '../../../ui/widgets';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { DEG, type Vec3 } from '../../../math';
import { withAxisAngle, withRotationVector, type Derived, type State } from '../state';

export function axisAngleCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang, format } = ctx;
  let current: Derived | undefined; // what the fields show, for inputs that change one part of it (θ keeps the axis)
  const axisField = numbersField({
    label: t('representations.axis'),
    count: 3,
    t,
    lang,
    onCommit: (values) => {
      const axis = values as unknown as Vec3;
      if (!(Math.hypot(...axis) > 0)) return t('representations.zeroAxis');
      ctx.setState(withAxisAngle(ctx.getState(), axis, current?.asked.angleDeg ?? 0));
      return null;
    },
  });
  const angleInput = angleSlider({
    label: 'θ',
    name: 'theta',
    minDeg: 0,
    maxDeg: 360,
    t,
    lang,
    unit: ctx.angleUnit,
    onInput: (deg) => ctx.setState(withAxisAngle(ctx.getState(), current?.asked.axis ?? [1, 0, 0], deg)),
  });
  const otherWay = h('p', { class: 'explain', 'aria-live': 'polite' });
  const rotationVectorField = numbersField({
    label: t('representations.rotationVector'),
    count: 3,
    t,
    lang,
    onCommit: (values) => {
      ctx.setState(withRotationVector(ctx.getState(), values as unknown as Vec3));
      return null;
    },
  });

  return {
    id: 'axis-angle',
    el: cardSection(
      'card secondary stack-fields',
      'aa-heading',
      t('representations.axisAngle'),
      axisField.el,
      angleInput.el,
      otherWay,
      rotationVectorField.el,
    ),
    update(_state, d) {
      current = d;
      axisField.set(d.asked.axis);
      angleInput.set(d.asked.angleDeg);
      setText(
        otherWay,
        d.halfTurn
          ? t('representations.halfTurn', {
              angle: format.angle(180),
              which: d.halfTurnAxis,
              axis: format.tuple(d.axisAngle.axis, 'entryFull'),
            })
          : d.otherWay
            ? t('representations.otherWay', {
                asked: format.angle(d.asked.angleDeg),
                canonical: format.angle(d.axisAngle.angle / DEG),
              })
            : '',
      );
      rotationVectorField.set(d.rotationVector);
    },
  };
}
