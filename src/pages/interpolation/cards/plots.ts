/** Plots over t: each method's speed and angle from the start, and the matrix lerp's determinant and orthogonality. */
import { h } from '../../../ui/dom';
import { plot } from '../../../ui/plot';
import { METHOD_COLOURS } from '../../../ui/palette';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { DEG } from '../../../math';
import { METHODS, type Derived, type State } from '../state';
import { METHOD_COLOUR, METHOD_NAME } from './methods';

export function plotsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang, format } = ctx;
  const rad = ctx.angleUnit === 'rad';
  const toUnit = rad ? DEG : 1;
  const series = METHODS.map((m) => ({ label: t(METHOD_NAME[m]), color: METHOD_COLOUR[m] }));
  const angleDigits = format.decimals('angle');
  const speedUnit = t(rad ? 'interpolation.perTRad' : 'interpolation.perTDeg');
  const speedPlot = plot({
    title: t('interpolation.speedPlot'),
    xLabel: 't',
    yLabel: `ω (${speedUnit})`,
    series,
    t,
    lang,
    digits: angleDigits,
    yRange: [0, 1],
  });
  const anglePlot = plot({
    title: t('interpolation.anglePlot'),
    xLabel: 't',
    yLabel: `θ(t) (${rad ? 'rad' : '°'})`,
    series,
    t,
    lang,
    digits: angleDigits,
    yRange: [0, 10 * toUnit],
  });
  const matrixPlot = plot({
    title: t('interpolation.matrixPlot'),
    xLabel: 't',
    yLabel: t('interpolation.matrixPlotY'),
    t,
    lang,
    digits: format.decimals('det'),
    yRange: [0, 1],
    series: [
      { label: t('interpolation.detSeries'), color: METHOD_COLOURS.componentwise },
      { label: t('interpolation.orthogonality'), color: METHOD_COLOURS.reference, dash: [6, 4] },
    ],
  });
  const inUnit = (ys: readonly (number | null)[]) => ys.map((y) => (y === null ? null : y * toUnit));
  let shownCurves: Derived['curves'] | null = null;
  return {
    id: 'plots',
    el: cardSection(
      'card secondary',
      'interp-plots-heading',
      t('interpolation.plots'),
      h('p', { class: 'explain', text: t('interpolation.plotsIntro') }),
      speedPlot.el,
      anglePlot.el,
      matrixPlot.el,
    ),
    update(state, { curves }) {
      if (curves !== shownCurves) {
        // only when the ends change: scrubbing t hands back the same curves
        shownCurves = curves;
        speedPlot.setData(
          curves.ts,
          METHODS.map((m) => inUnit(curves.speedDeg[m])),
        );
        anglePlot.setData(
          curves.ts,
          METHODS.map((m) => inUnit(curves.angleDeg[m])),
        );
        matrixPlot.setData(curves.ts, [curves.det, curves.orthogonalityError]);
      }
      speedPlot.setCursor(state.t);
      anglePlot.setCursor(state.t);
      matrixPlot.setCursor(state.t);
    },
  };
}
