/** The quaternion: any non-zero one, in either order; a non-unit one is normalized, and the page says so. */
import { h, setText } from '../../../ui/dom';
import { checkbox, numbersField } from '../../../ui/widgets';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { withQuat, type Derived, type State } from '../state';

export function quaternionCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const quatNote = h('p', { class: 'warning', role: 'status' });
  const quatField = numbersField({
    label: t('representations.quatXyzw'),
    count: 4,
    t,
    lang: ctx.lang,
    digits: format.decimals('quaternion'),
    onCommit: (values) => {
      const next = withQuat(ctx.getState(), values);
      if (!next) return t('representations.zeroQuat');
      ctx.setState(next);
      return null;
    },
  });
  const quatLabel = quatField.el.querySelector('label')!;
  const scalarFirst = checkbox(t('representations.scalarFirst'), (checked) =>
    ctx.setState({ ...ctx.getState(), qOrder: checked ? 'wxyz' : 'xyzw' }),
  );

  return {
    id: 'quaternion',
    el: cardSection(
      'card secondary stack-fields',
      'q-heading',
      t('representations.quaternion'),
      quatField.el,
      scalarFirst.el,
      h('p', { class: 'hint', text: t('representations.scalarFirstNote') }),
      quatNote,
    ),
    update(state, d) {
      setText(quatLabel, t(state.qOrder === 'wxyz' ? 'representations.quatWxyz' : 'representations.quatXyzw'));
      quatField.set(d.quatShown);
      scalarFirst.set(state.qOrder === 'wxyz');
      setText(
        quatNote,
        d.nonUnit
          ? t('representations.nonUnit', {
              norm: format.magnitude(d.nonUnit.norm, 'nearOne'),
              normalized: format.tuple(d.nonUnit.normalized, 'quaternion'),
            })
          : '',
      );
    },
  };
}
