/**
 * The object: how a drag turns it (the mode), θ about its axis, its quaternion q typed, and the keyboard's trackball.
 */
import { h, setText } from '../../../ui/dom';
import { angleSlider, numbersField, select } from '../../../ui/widgets';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Quat } from '../../../math';
import { MODES, withAngle, withMode, withQuat, type Derived, type Mode, type State } from '../state';
import { keyboardPad } from './keyboard';
import type { Stage } from './stage';

const MODE_TEXT = {
  arcball: 'arcball.modeArcball',
  spherical: 'arcball.modeSpherical',
  shoemake: 'arcball.modeShoemake',
} as const;

export function objectCard(ctx: PageContext<State>, stage: Stage): Card<State, Derived> {
  const { t, lang, angleUnit, format } = ctx;
  const modeChoice = select<Mode>(
    t('arcball.mode'),
    MODES.map((value) => ({ value, text: t(MODE_TEXT[value]) })),
    (mode) => ctx.setState(withMode(ctx.getState(), mode)),
  );
  modeChoice.el.classList.add('arcball-choice');
  const theta = angleSlider({
    label: 'θ',
    name: 'theta',
    minDeg: -360,
    maxDeg: 360,
    t,
    lang,
    unit: angleUnit,
    onInput: (deg) => ctx.setState(withAngle(ctx.getState(), deg)),
  });
  const about = h('p', { class: 'value' });
  const qField = numbersField({
    label: t('arcball.q'),
    count: 4,
    t,
    lang,
    onCommit: (values) => {
      const next = withQuat(ctx.getState(), values as unknown as Quat);
      if (!next) return t('arcball.zeroQ');
      ctx.setState(next);
      return null;
    },
  });
  qField.el.classList.add('secondary');
  const nonUnit = h('p', { class: 'explain' });

  const hint = h('p', { class: 'explain' });
  const el = cardSection(
    'card',
    'arcball-object-heading',
    t('arcball.object'),
    hint,
    modeChoice.el,
    theta.el,
    about,
    h('div', { class: 'stack-fields' }, qField.el), // under its label: the four numbers show at 1024 px, in French too
    nonUnit,
    keyboardPad(ctx, stage),
  );
  return {
    id: 'object',
    el,
    update(state, d) {
      modeChoice.set(state.mode);
      setText(hint, t(state.mode === 'shoemake' ? 'arcball.dragHintShoemake' : 'arcball.dragHint'));
      theta.set(d.angleDeg);
      setText(about, t('arcball.about', { axis: format.tuple(state.axis, 'entryFull') }));
      qField.set(state.q);
      setText(nonUnit, d.qNorm === 1 ? '' : t('arcball.nonUnit', { norm: format.magnitude(d.qNorm, 'nearOne') }));
      nonUnit.hidden = d.qNorm === 1;
    },
  };
}
