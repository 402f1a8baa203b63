/**
 * The inputs: the mode, the rotation R (convention and α, β, γ), t, p₀ and s; each field shown in the
 * modes that use it.
 */
import { h } from '../../../ui/dom';
import { numbersField, type FieldAnswer } from '../../../ui/widgets';
import { eulerInputs } from '../../../ui/euler-inputs';
import { shortNumber } from '../../../ui/parse';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Vec3 } from '../../../math';
import {
  MODES,
  SCALE_MAX,
  SCALE_MIN,
  VECTOR_RANGE,
  withAngle,
  withConvention,
  withScale,
  type Derived,
  type Mode,
  type State,
} from '../state';

const MODE_TEXT: Record<
  Mode,
  'transforms.modeOrder' | 'transforms.modePivot' | 'transforms.modeBary' | 'transforms.modeInverse'
> = {
  order: 'transforms.modeOrder',
  pivot: 'transforms.modePivot',
  barycenter: 'transforms.modeBary',
  inverse: 'transforms.modeInverse',
};

function modeButtons(ctx: PageContext<State>) {
  return MODES.map((mode) => {
    const text = ctx.t(MODE_TEXT[mode]);
    const b = h('button', { type: 'button', class: 'segment', 'aria-pressed': 'false', text });
    b.addEventListener('click', () => {
      const s = ctx.getState();
      if (s.mode !== mode) ctx.setState({ ...s, mode });
    });
    return { mode, b };
  });
}

/** t or p₀: three numbers, committed as typed. */
function vectorField(ctx: PageContext<State>, label: string, key: 'trans' | 'p0') {
  return numbersField({
    label,
    count: 3,
    t: ctx.t,
    lang: ctx.lang,
    digits: ctx.format.decimals('entry'),
    range: VECTOR_RANGE,
    onCommit: (values): FieldAnswer => {
      ctx.setState({ ...ctx.getState(), [key]: values as unknown as Vec3 });
      return null;
    },
  });
}

/** s: refused when 0 or out of range, with why. */
function scaleField(ctx: PageContext<State>) {
  const { t } = ctx;
  return numbersField({
    label: t('transforms.s'),
    count: 1,
    t,
    lang: ctx.lang,
    digits: ctx.format.decimals('det'),
    range: [-SCALE_MAX, SCALE_MAX],
    onCommit: ([s]) => {
      const next = withScale(ctx.getState(), s!);
      if (!('problem' in next)) {
        ctx.setState(next);
        return null;
      }
      return next.problem === 'zero'
        ? t('transforms.scaleZero')
        : t('transforms.scaleRange', { min: shortNumber(SCALE_MIN, ctx.lang), max: shortNumber(SCALE_MAX, ctx.lang) });
    },
  });
}

export function controlsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const modes = modeButtons(ctx);
  const rotation = eulerInputs(
    t,
    ctx.lang,
    (c) => set((s) => withConvention(s, c)),
    (i, deg) => set((s) => withAngle(s, i, deg)),
    ctx.angleUnit,
  );
  const [convention, ...angles] = rotation.elements;
  convention!.classList.add('secondary'); // a compact embed shows the convention its URL names
  const trans = vectorField(ctx, t('transforms.trans'), 'trans');
  const p0 = vectorField(ctx, t('transforms.p0'), 'p0');
  const scale = scaleField(ctx);
  const scaleHint = h('p', { class: 'hint transforms-scale-hint', text: t('transforms.sHint') });
  const el = cardSection(
    'card transforms-controls',
    'transforms-controls-heading',
    t('transforms.controls'),
    h('div', { class: 'segments', role: 'group', 'aria-label': t('transforms.mode') }, ...modes.map((m) => m.b)),
    h('p', { class: 'explain secondary', text: t('transforms.rotationHint') }),
    convention!,
    // what the case of the letters means, beside the select that chooses it
    h('p', { class: 'hint secondary', text: t('transforms.conventionHint') }),
    ...angles,
    trans.el,
    p0.el,
    scale.el,
    scaleHint,
  );
  return {
    id: 'controls',
    el,
    update(state) {
      for (const { mode, b } of modes) b.setAttribute('aria-pressed', String(mode === state.mode));
      rotation.update(state.convention, state.anglesDeg);
      trans.el.hidden = state.mode === 'pivot';
      p0.el.hidden = state.mode !== 'pivot';
      scale.el.hidden = scaleHint.hidden = state.mode !== 'inverse';
      trans.set(state.trans);
      p0.set(state.p0);
      scale.set([state.s]);
    },
  };
}
