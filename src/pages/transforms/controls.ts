/**
 * Inputs → new states: the mode, the rotation R (convention and α, β, γ), t, p₀, s, and the animation's t with Play.
 */
import { h } from '../../ui/dom';
import { numbersField, type FieldAnswer } from '../../ui/widgets';
import { eulerInputs } from '../../ui/euler-inputs';
import { scrubber } from '../../ui/scrub';
import { formatNumber } from '../../i18n';
import type { PageContext } from '../../ui/page';
import type { Vec3 } from '../../math';
import {
  MODES,
  SCALE_MAX,
  SCALE_MIN,
  VECTOR_RANGE,
  withAngle,
  withConvention,
  withScale,
  type Mode,
  type State,
} from './state';

export interface Controls {
  readonly main: HTMLElement;
  readonly scrub: HTMLElement;
  update(state: State): void;
}

const MODE_TEXT: Record<
  Mode,
  'transforms.modeOrder' | 'transforms.modePivot' | 'transforms.modeBary' | 'transforms.modeInverse'
> = {
  order: 'transforms.modeOrder',
  pivot: 'transforms.modePivot',
  barycenter: 'transforms.modeBary',
  inverse: 'transforms.modeInverse',
};

export function createControls(ctx: PageContext<State>): Controls {
  const { t, lang, angleUnit } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));

  const modeButtons = MODES.map((mode) => {
    const b = h('button', { type: 'button', class: 'segment', 'aria-pressed': 'false', text: t(MODE_TEXT[mode]) });
    b.addEventListener('click', () => set((s) => (s.mode === mode ? s : { ...s, mode })));
    return { mode, b };
  });
  const rotation = eulerInputs(
    t,
    lang,
    (c) => set((s) => withConvention(s, c)),
    (i, deg) => set((s) => withAngle(s, i, deg)),
    angleUnit,
  );
  const [convention, ...angles] = rotation.elements;
  convention!.classList.add('secondary'); // a compact embed shows the convention its URL names
  // what the case of the letters means, beside the select that chooses it
  const conventionHint = h('p', { class: 'hint secondary', text: t('transforms.conventionHint') });
  const vectorField = (label: string, key: 'trans' | 'p0') =>
    numbersField({
      label,
      count: 3,
      t,
      lang,
      digits: 3,
      range: VECTOR_RANGE,
      onCommit: (values): FieldAnswer => {
        ctx.setState({ ...ctx.getState(), [key]: values as unknown as Vec3 });
        return null;
      },
    });
  const trans = vectorField(t('transforms.trans'), 'trans');
  const p0 = vectorField(t('transforms.p0'), 'p0');
  const scale = numbersField({
    label: t('transforms.s'),
    count: 1,
    t,
    lang,
    digits: 3,
    range: [-SCALE_MAX, SCALE_MAX],
    onCommit: ([s]) => {
      const next = withScale(ctx.getState(), s!);
      if ('problem' in next) {
        return next.problem === 'zero'
          ? t('transforms.scaleZero')
          : t('transforms.scaleRange', {
              min: formatNumber(SCALE_MIN, lang, 2),
              max: formatNumber(SCALE_MAX, lang, 0),
            });
      }
      ctx.setState(next);
      return null;
    },
  });
  const scaleHint = h('p', { class: 'hint transforms-scale-hint', text: t('transforms.sHint') });
  const tScrubber = scrubber({
    t,
    lang,
    playLabel: t('transforms.play'),
    durationMs: 4000,
    onT: (value) => set((s) => ({ ...s, t: value })),
  });

  const main = h(
    'section',
    { class: 'card transforms-controls', 'aria-labelledby': 'transforms-controls-heading' },
    h('h2', { id: 'transforms-controls-heading', text: t('transforms.controls') }),
    h('div', { class: 'segments', role: 'group', 'aria-label': t('transforms.mode') }, ...modeButtons.map((m) => m.b)),
    h('p', { class: 'explain secondary', text: t('transforms.rotationHint') }),
    convention!,
    conventionHint,
    ...angles,
    trans.el,
    p0.el,
    scale.el,
    scaleHint,
  );

  return {
    main,
    scrub: tScrubber.el,
    update(state) {
      for (const { mode, b } of modeButtons) b.setAttribute('aria-pressed', String(mode === state.mode));
      rotation.update(state.convention, state.anglesDeg);
      trans.el.hidden = state.mode === 'pivot';
      p0.el.hidden = state.mode !== 'pivot';
      scale.el.hidden = scaleHint.hidden = state.mode !== 'inverse';
      trans.set(state.trans);
      p0.set(state.p0);
      scale.set([state.s]);
      tScrubber.set(state.t);
    },
  };
}
