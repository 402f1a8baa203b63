/** The stage: the four lanes, and under them t and each method's M(t) as numbers, named in its colour. */
import { createViewport } from '../../../render/viewport';
import { h, setText } from '../../../ui/dom';
import { scrubber } from '../../../ui/scrub';
import { formatMatrix } from '../../../ui/readout';
import { methodTag } from '../../../ui/palette';
import { cardGroup, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat4 } from '../../../math';
import { METHODS, type Derived, type State } from '../state';
import { METHOD_COLOUR, METHOD_NAME, METHOD_WHAT } from '../methods';
import { createLanes } from '../scene';

const VERDICT = { inside: 'affine.verdictInside', flat: 'affine.verdictFlat' } as const;

/** One method's readout: its name and det M(t), its M(t) as the lecture lays it out, what it does. */
function methodRow(ctx: PageContext<State>, method: (typeof METHODS)[number]) {
  const { t } = ctx;
  const det = h('span', { class: 'value' });
  const matrix = h('pre', {
    class: 'matrix-code method-matrix secondary',
    tabindex: 0,
    'aria-label': t('affine.matrixAt', { method: t(METHOD_NAME[method]) }),
  });
  return {
    el: h(
      'div',
      { class: 'method-readout', 'data-method': method },
      h('p', { class: 'method-head' }, methodTag(t(METHOD_NAME[method]), METHOD_COLOUR[method]), ' ', det),
      matrix,
      h('p', { class: 'explain', text: t(METHOD_WHAT[method]) }),
    ),
    update(d: Derived) {
      setText(det, `det = ${ctx.format.number(d.at.det[method], 'det')}`);
      setText(matrix, formatMatrix(mat4.toRows(d.at.M[method]), 'lecture', ctx.lang));
    },
  };
}

/** The card under the view: the t scrubber, the four M(t), and what the naive lerp's det says. */
function methodsReadout(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang, format } = ctx;
  const tScrubber = scrubber({
    t,
    lang,
    playLabel: t('affine.play'),
    onT: (value) => ctx.setState({ ...ctx.getState(), t: value }),
  });
  const rows = METHODS.map((method) => methodRow(ctx, method));
  const verdict = h('p', { class: 'warning secondary', role: 'status' }); // a compact embed has the lanes' det
  const el = h(
    'section',
    { class: 'card', 'aria-labelledby': 'methods-heading' },
    h('h2', { id: 'methods-heading', class: 'sr-only', text: t('affine.methods') }),
    h('div', {}, tScrubber.el),
    h('div', { class: 'affine-methods' }, ...rows.map((r) => r.el)),
    verdict,
  );
  return {
    id: 'methods-readout',
    el,
    update(state, d) {
      tScrubber.set(state.t);
      for (const row of rows) row.update(d);
      const det = format.number(d.at.det.naive, 'det', 'scientific');
      setText(verdict, d.verdict === 'none' ? '' : t(VERDICT[d.verdict], { det }));
    },
  };
}

export function methodsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const viewport = createViewport(t, 2.2); // the lanes, framed (scene.ts), set the distance: a wide view comes nearer
  const lanes = createLanes(viewport, t, format);
  const view: Card<State, Derived> = {
    id: 'view',
    el: viewport.el,
    update(state, d) {
      lanes.update(state, d);
      viewport.describe(
        t('affine.describe', {
          t: format.number(state.t, 't'),
          naive: format.number(d.at.det.naive, 'brief'),
          steps: format.number(d.at.det.steps, 'brief'),
        }),
      );
    },
  };
  const readout = methodsReadout(ctx);
  return cardGroup('stage', h('div', { class: 'stage' }, viewport.el, readout.el), [view, readout]);
}
