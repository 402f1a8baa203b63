/** Plots over t: each method's speed and angle from the start, and the matrix lerp's determinant and orthogonality. */
import { h, setText } from '../../../ui/dom';
import { plot } from '../../../ui/plot';
import { METHOD_COLOURS } from '../../../ui/palette';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { DEG } from '../../../math';
import { KEY_METHODS, METHODS, type Derived, type KeysDerived, type State } from '../state';
import { KEY_METHOD_COLOUR, KEY_METHOD_NAME, METHOD_COLOUR, METHOD_NAME } from './methods';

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
  const intro = h('p', { class: 'explain', text: t('interpolation.plotsIntro') });
  const keysPlot = keysSpeedPlot(ctx);
  const inUnit = (ys: readonly (number | null)[]) => ys.map((y) => (y === null ? null : y * toUnit));
  let shownCurves: Derived['curves'] | null = null;
  const el = cardSection(
    'card secondary',
    'interp-plots-heading',
    t('interpolation.plots'),
    intro,
    ...keysPlot.els,
    speedPlot.el,
    anglePlot.el,
    matrixPlot.el,
  );
  const heading = el.querySelector('h2')!;
  return {
    id: 'plots',
    el,
    update(state, { curves, keys }) {
      for (const el of [intro, speedPlot.el, anglePlot.el, matrixPlot.el]) el.hidden = keys !== null;
      if (keysPlot.update(state, keys, heading)) return;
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

/** Many keys: one plot, the two methods' speeds over t ∈ [0, n − 1] (SLERP's steps at the keys, SQUAD's curve). */
function keysSpeedPlot(ctx: PageContext<State>) {
  const { t, lang, format } = ctx;
  const rad = ctx.angleUnit === 'rad';
  const speedPlot = plot({
    title: t('interpolation.keysSpeedPlot'),
    xLabel: 't',
    yLabel: `ω (${t(rad ? 'interpolation.perTRad' : 'interpolation.perTDeg')})`,
    series: KEY_METHODS.map((m) => ({ label: t(KEY_METHOD_NAME[m]), color: KEY_METHOD_COLOUR[m] })),
    t,
    lang,
    digits: format.decimals('angle'),
    yRange: [0, 1],
  });
  const intro = h('p', { class: 'explain', text: t('interpolation.keysPlotIntro') });
  let shown: KeysDerived['curves'] | null = null;
  return {
    els: [intro, speedPlot.el],
    /** Shows the keys' plot (true) with many keys, hides it (false) with two; the card's heading says t's range. */
    update(state: State, keys: KeysDerived | null, heading: HTMLElement): boolean {
      setText(heading, keys ? t('interpolation.keysPlots', { max: keys.n - 1 }) : t('interpolation.plots'));
      intro.hidden = speedPlot.el.hidden = keys === null;
      if (keys === null) return false;
      if (keys.curves !== shown) {
        shown = keys.curves;
        const inUnit = (ys: readonly number[]) => ys.map((y) => (rad ? y * DEG : y));
        speedPlot.setData(
          keys.curves.ts,
          KEY_METHODS.map((m) => inUnit(keys.curves.speedDeg[m])),
        );
      }
      speedPlot.setCursor(state.t);
      return true;
    },
  };
}
