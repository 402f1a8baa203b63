/**
 * Inputs → new states: the convention and the start (sliders), the end (typed), the presets, the shortest-path check,
 * t.
 */
import { h } from '../../ui/dom';
import { eulerInputs } from '../../ui/euler-inputs';
import { checkbox, numbersField } from '../../ui/widgets';
import { scrubber } from '../../ui/scrub';
import type { PageContext } from '../../ui/page';
import type { MessageKey } from '../../i18n';
import type { Vec3 } from '../../math';
import { withConvention, withFromAngle, withPreset, withTo, type Preset, type State } from './state';

export interface Controls {
  readonly ends: HTMLElement;
  readonly scrubber: HTMLElement;
  readonly shortest: HTMLElement;
  update(state: State): void;
}

const PRESET_NAMES: Readonly<Record<Preset, MessageKey>> = {
  lecture: 'interp.presetLecture',
  gimbal: 'interp.presetGimbal',
  opposite: 'interp.presetOpposite',
  identical: 'interp.presetIdentical',
};

/** `readouts.canonical`: the view's note on the ends' angles within the sliders' ranges, under the inputs. */
export function createControls(
  ctx: PageContext<State>,
  readouts: { shortest: HTMLElement; canonical: HTMLElement },
): Controls {
  const { t, lang } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const start = eulerInputs(
    t,
    lang,
    (c) => set((s) => withConvention(s, c)),
    (i, deg) => set((s) => withFromAngle(s, i, deg)),
    ctx.angleUnit,
  );
  const toField = numbersField({
    label: t('interp.to'),
    count: 3,
    t,
    lang,
    digits: 1,
    angleUnit: ctx.angleUnit,
    range: [-1e4, 1e4],
    // kept as typed (400°, β beyond its slider): the Euler lerp interpolates these angles
    onCommit: (values) => {
      ctx.setState(withTo(ctx.getState(), values as unknown as Vec3));
      return null;
    },
  });
  const presetButtons = (Object.keys(PRESET_NAMES) as Preset[]).map((preset) => {
    const b = h('button', { type: 'button', class: 'quiet', text: t(PRESET_NAMES[preset]) });
    b.addEventListener('click', () => set((s) => withPreset(s, preset)));
    return b;
  });
  const tScrubber = scrubber({
    t,
    lang,
    playLabel: t('interp.play'),
    onT: (value) => set((s) => ({ ...s, t: value })),
  });
  const shortestBox = checkbox(t('interp.shortest'), (checked) => set((s) => ({ ...s, shortest: checked })));
  return {
    ends: h(
      'section',
      { class: 'card', 'aria-labelledby': 'interp-ends-heading' },
      h('h2', { id: 'interp-ends-heading', text: t('interp.ends') }),
      h('p', { class: 'explain secondary', text: t('interp.startIntro') }),
      ...start.elements,
      toField.el,
      readouts.canonical,
      h('div', { class: 'segments secondary', role: 'group', 'aria-label': t('interp.presets') }, ...presetButtons),
    ),
    scrubber: tScrubber.el,
    shortest: h(
      'section',
      { class: 'card secondary', 'aria-labelledby': 'interp-shortest-heading' },
      h('h2', { id: 'interp-shortest-heading', text: t('interp.shortestHeading') }),
      shortestBox.el,
      readouts.shortest,
    ),
    update(state) {
      start.update(state.convention, state.fromDeg);
      toField.set(state.toDeg);
      tScrubber.set(state.t);
      shortestBox.set(state.shortest);
    },
  };
}
