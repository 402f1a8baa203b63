/** det M(t) over t for the four methods, and what each curve does between the keys. */
import { h, setText } from '../../../ui/dom';
import { plot } from '../../../ui/plot';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Formats } from '../../../ui/format';
import type { MessageKey, Translate } from '../../../i18n';
import { METHODS, type DetPath, type DetShape, type Derived, type State } from '../state';
import { METHOD_COLOUR, METHOD_NAME } from '../methods';

/** The naive lerp's det, keys both positive: the shape of its dip. */
const NAIVE_POSITIVE: Record<DetShape, MessageKey> = {
  constant: 'affine.detNaiveConstant',
  crosses: 'affine.detCrosses',
  touches: 'affine.detTouches',
  positive: 'affine.detPositive',
  negative: 'affine.detNaiveSignStays',
};
/** A key with det ≤ 0: where each det goes, from t = 0 to t = 1. */
const NAIVE_SIGN: Record<DetShape, MessageKey> = {
  constant: 'affine.detNaiveConstant',
  crosses: 'affine.detNaiveSignCrosses',
  touches: 'affine.detNaiveSignTouches',
  positive: 'affine.detNaiveSignStays',
  negative: 'affine.detNaiveSignStays',
};
const STEPS_SIGN: Record<DetShape, MessageKey> = {
  constant: 'affine.detStepsConstant',
  crosses: 'affine.detStepsSignCrosses',
  touches: 'affine.detStepsSignTouches',
  positive: 'affine.detStepsSignStays',
  negative: 'affine.detStepsSignStays',
};

/** The note under the plot: the naive lerp's curve, the seven steps', the rigid one's. */
function detNoteText(t: Translate, format: Formats, d: Derived): string {
  /** A det a sentence's claim rests on (det > 0, a sign change): a tiny non-zero one is never shown as 0. */
  const det = (x: number) => format.number(x, 'det', 'scientific');
  const ends = (path: DetPath) => ({
    start: det(path.start),
    end: det(path.end),
    min: det(path.min),
    t: format.number(path.tAtMin, 't'),
    tZero: format.number(path.tAtZero, 't'),
  });
  const naive = d.keysPositive ? NAIVE_POSITIVE[d.naive.shape] : NAIVE_SIGN[d.naive.shape];
  const steps = d.keysPositive
    ? d.steps.shape === 'constant'
      ? 'affine.detStepsConstant'
      : d.stepsRise
        ? 'affine.detStepsRises'
        : 'affine.detStepsBetween'
    : STEPS_SIGN[d.steps.shape];
  return [
    t(naive, ends(d.naive)),
    t(steps, {
      ...ends(d.steps),
      low: det(Math.min(d.k1.det, d.k2.det)),
      high: det(d.stepsRise ? d.steps.max : Math.max(d.k1.det, d.k2.det)),
    }),
    t('affine.detRigid'),
  ].join(' ');
}

export function detOverTCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang, format } = ctx;
  const detPlot = plot({
    title: t('affine.detPlot'),
    xLabel: 't',
    yLabel: 'det M(t)',
    t,
    lang,
    digits: format.decimals('det'),
    yRange: [0, 1],
    series: METHODS.map((m) => ({
      label: t(METHOD_NAME[m]),
      color: METHOD_COLOUR[m],
      dash: m === 'rigid' ? [6, 4] : m === 'screw' ? [2, 5] : undefined, // the two rigid motions' det 1, both seen
    })),
  });
  const detNote = h('p', { class: 'explain' });
  const el = cardSection('card secondary', 'det-heading', t('affine.detHeading'), detPlot.el, detNote);
  let shownCurves: Derived['curves'] | null = null;
  return {
    id: 'det-over-t',
    el,
    update(state, d) {
      // new curves only when the keys change
      if (shownCurves !== d.curves) {
        shownCurves = d.curves;
        detPlot.setData(
          d.curves.ts,
          METHODS.map((m) => d.curves.det[m]),
        );
        setText(detNote, detNoteText(t, format, d));
      }
      detPlot.setCursor(state.t);
    },
  };
}
