/**
 * The two ends: the convention and the start (sliders), the end (typed), their angles within the sliders' ranges
 * when the typed ones are not, and the presets.
 */
import { h } from '../../../ui/dom';
import { eulerInputs } from '../../../ui/euler-inputs';
import { eulerAnglesField } from '../../../ui/euler-field';
import { cardSection, type Card } from '../../../ui/card';
import type { MessageKey } from '../../../i18n';
import type { PageContext } from '../../../ui/page';
import { withConvention, withFromAngle, withPreset, withTo, type Derived, type Preset, type State } from '../state';

const PRESET_NAMES: Readonly<Record<Preset, MessageKey>> = {
  lecture: 'interpolation.presetLecture',
  gimbal: 'interpolation.presetGimbal',
  opposite: 'interpolation.presetOpposite',
  identical: 'interpolation.presetIdentical',
};

export function endsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const start = eulerInputs(
    t,
    ctx.lang,
    (c) => set((s) => withConvention(s, c)),
    (i, deg) => set((s) => withFromAngle(s, i, deg)),
    ctx.angleUnit,
  );
  const toField = eulerAnglesField({
    label: t('interpolation.to'),
    t,
    lang: ctx.lang,
    digits: format.decimals('angle'),
    angleUnit: ctx.angleUnit,
    // kept as typed (400°, β beyond its slider): the Euler lerp interpolates these angles
    onCommit: (typed) => {
      ctx.setState(withTo(ctx.getState(), typed));
      return null;
    },
  });
  const canonicalNote = h('div', { class: 'explain' });
  const startIntro = h('p', { class: 'explain secondary', text: t('interpolation.startIntro') });
  // many keys: the keys card says them; the convention and the presets (back to two keys) stay
  const twoKeyOnly = [startIntro, ...start.elements.slice(1), toField.el, canonicalNote];
  const presetButtons = (Object.keys(PRESET_NAMES) as Preset[]).map((preset) => {
    const b = h('button', { type: 'button', class: 'quiet', text: t(PRESET_NAMES[preset]) });
    b.addEventListener('click', () => set((s) => withPreset(s, preset)));
    return b;
  });
  return {
    id: 'ends',
    el: cardSection(
      'card',
      'interp-ends-heading',
      t('interpolation.ends'),
      startIntro,
      ...start.elements,
      toField.el,
      canonicalNote,
      h(
        'div',
        { class: 'segments secondary', role: 'group', 'aria-label': t('interpolation.presets') },
        ...presetButtons,
      ),
    ),
    update(state, { ends }) {
      for (const el of twoKeyOnly) el.hidden = state.keysDeg !== undefined;
      start.update(state.convention, state.fromDeg);
      toField.set(state.toDeg);
      // the ends' angles within the sliders' ranges, when the typed ones are not
      const canonical = (['from', 'to'] as const).flatMap((end) => {
        const c = ends.canonicalDeg[end];
        const key = end === 'from' ? 'interpolation.canonicalFrom' : 'interpolation.canonicalTo';
        const typed = end === 'from' ? state.fromDeg : state.toDeg;
        return c === null ? [] : [t(key, { typed: format.angles(typed), canonical: format.angles(c) })];
      });
      canonicalNote.replaceChildren(...canonical.map((text) => h('p', { text })));
    },
  };
}
