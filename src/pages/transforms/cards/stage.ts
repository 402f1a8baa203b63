/**
 * The stage: the 3D view, and under it the animation's t with Play, what the step under way does, and the
 * mode's M with its numbers.
 */
import { createViewport, type Viewport } from '../../../render/viewport';
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { scrubber } from '../../../ui/scrub';
import type { MessageKey, Translate } from '../../../i18n';
import { cardGroup, type Card } from '../../../ui/card';
import type { Formats } from '../../../ui/format';
import type { PageContext } from '../../../ui/page';
import type { Derived, State, StepName } from '../state';
import { COLOURS } from './colours';
import { sceneOf } from './scene';
import { angleText, colourTex, modeHeading, texBlock, whyCommute } from './texts';

const STEP_TEXT: Record<StepName, MessageKey> = {
  R: 'transforms.stepR',
  Rt: 'transforms.stepRt',
  T: 'transforms.stepT',
  Tminus: 'transforms.stepTminus',
  Tp0: 'transforms.stepTp0',
  Tminusp0: 'transforms.stepTminusp0',
  Tbar: 'transforms.stepTbar',
  Tminusbar: 'transforms.stepTminusbar',
  S: 'transforms.stepS',
  Sinv: 'transforms.stepSinv',
};

/** What the step under way does (both lanes' in TR against RT), or what the whole did once t = 1. */
export function stepSentence(t: Translate, f: Formats, state: State, d: Derived): string {
  const { index, count } = d.phase;
  const mode = state.mode;
  const commute = d.order.commute;
  const why = whyCommute(t, f, d);
  if (state.t === 1) {
    const done = mode === 'order' && commute ? t('transforms.done_orderSame', { why }) : t(`transforms.done_${mode}`);
    return `${t('transforms.stepDone')} ${done}`;
  }
  const vars = {
    t: f.tuple(state.trans, 'entry'),
    s: f.number(state.s, 'det'),
    sInv: f.number(1 / state.s, 'det'),
    angle: angleText(f, d),
  };
  const stepText = (lane: number) => t(STEP_TEXT[d.lanes[lane]!.steps[index]!.name], vars);
  const body =
    mode === 'order'
      ? t(index === 0 ? 'transforms.orderRight' : commute ? 'transforms.orderLeftSame' : 'transforms.orderLeft', {
          m1: stepText(0),
          m2: stepText(1),
          why,
        })
      : stepText(0);
  return `${t('transforms.stepOf', { k: index + 1, n: count })} ${body}`;
}

/** The mode's M as its blocks, with its numbers (TR and RT side by side in order mode; M and M⁻¹ for the inverse). */
export function stageTex(f: Formats, state: State, d: Derived): string {
  switch (state.mode) {
    case 'order':
      return (
        `\\begin{aligned}${colourTex(COLOURS.m1, 'M_1 = TR')} &= \\left(\\begin{array}{c|c} R & t \\\\ \\hline 0 & 1\\end{array}\\right) = ${texBlock(f, d.order.TR)}\\\\[4pt]` +
        `${colourTex(COLOURS.m2, 'M_2 = RT')} &= \\left(\\begin{array}{c|c} R & Rt \\\\ \\hline 0 & 1\\end{array}\\right) = ${texBlock(f, d.order.RT)}\\end{aligned}`
      );
    case 'pivot':
    case 'barycenter': {
      const p = state.mode === 'pivot' ? 'p_0' : '\\bar p';
      const M = state.mode === 'pivot' ? d.pivot.M : d.barycenter.M;
      return `\\begin{aligned}T(${p})\\,R\\,T(-${p}) &= \\left(\\begin{array}{c|c} R & ${p} - R\\,${p} \\\\ \\hline 0 & 1\\end{array}\\right)\\\\ &= ${texBlock(f, M)}\\end{aligned}`;
    }
    case 'inverse':
      return (
        `\\begin{aligned}M &= \\left(\\begin{array}{c|c} sR & t \\\\ \\hline 0 & 1\\end{array}\\right) = ${texBlock(f, d.inverse.M)}\\\\[4pt]` +
        `M^{-1} &= \\left(\\begin{array}{c|c} \\tfrac{1}{s} R^{\\mathsf T} & -\\tfrac{1}{s} R^{\\mathsf T} t \\\\ \\hline 0 & 1\\end{array}\\right) = ${texBlock(f, d.inverse.inverse)}\\end{aligned}`
      );
  }
}

/** The card under the view: t and Play, the step, M; it describes the view for a screen reader. */
function stepsCard(ctx: PageContext<State>, viewport: Viewport): Card<State, Derived> {
  const { t } = ctx;
  const set = (value: number) => ctx.setState({ ...ctx.getState(), t: value });
  const scrub = scrubber({ t, lang: ctx.lang, playLabel: t('transforms.play'), durationMs: 4000, onT: set });
  const stepNote = h('p', { class: 'transforms-step', role: 'status' });
  const stageFormula = formula();
  const el = h(
    'section',
    { class: 'card', 'aria-labelledby': 'transforms-stage-heading' },
    h('h2', { id: 'transforms-stage-heading', class: 'sr-only', text: t('transforms.stageHeading') }),
    scrub.el,
    stepNote,
    stageFormula.el,
  );
  return {
    id: 'steps',
    el,
    update(state, d) {
      scrub.set(state.t);
      setText(stepNote, stepSentence(t, ctx.format, state, d));
      viewport.describe(t('transforms.describe', { mode: modeHeading(t, state, d), step: stepNote.textContent ?? '' }));
      stageFormula.set(stageTex(ctx.format, state, d));
    },
  };
}

export function stageCard(ctx: PageContext<State>): Card<State, Derived> {
  const viewport = createViewport(ctx.t, 2);
  const scene = sceneOf(viewport, ctx.t);
  const steps = stepsCard(ctx, viewport);
  const view: Card<State, Derived> = { id: 'view', el: viewport.el, update: scene.update };
  return cardGroup('stage', h('div', { class: 'stage' }, viewport.el, steps.el), [view, steps]);
}
