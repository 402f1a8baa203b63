/**
 * A plot over a parameter (t ∈ [0, 1] on the interpolation pages): uPlot's axes, legend and values on
 * hover, numbers in the page's language, and a cursor at the page's current t with a dot on each
 * curve. While the pointer is not over the plot, the legend gives the values at that t, so the plot
 * reads like the other readouts.
 *
 * uPlot (≈ 20 kB gzip) is loaded after the first frame, when a plot comes near the screen or in the first
 * idle moment: a compact embed, which hides the plots, never loads it, and the page's first frame does not
 * wait for it. Moving the cursor moves a few elements over the canvas; only new data redraws it.
 */
import type uPlot from 'uplot';
import { h } from './dom';
import { afterNextPaint, whenIdle } from './card-schedule';
import { DECIMALS, formatNumber, type Lang, type Translate } from '../i18n';
import { strokeScale } from '../render/display';

export interface PlotSeries {
  readonly label: string;
  readonly color: string;
  readonly dash?: readonly number[];
}

export interface PlotOptions {
  /** The plot's heading and accessible name, e.g. "Angular speed". */
  readonly title: string;
  readonly xLabel: string;
  /** With its unit, e.g. "ω (° per unit of t)". */
  readonly yLabel: string;
  readonly series: readonly PlotSeries[];
  readonly t: Translate;
  readonly lang: Lang;
  /** Decimals of the values in the legend. */
  readonly digits: number;
  /** Always shown, however the data lie (e.g. [0, 1] for a determinant); the data may extend it. */
  readonly yRange?: readonly [number, number];
  /** Of the plotting area and its axes, in CSS pixels. */
  readonly height?: number;
}

export interface Plot {
  readonly el: HTMLElement;
  /** `xs` ascending; `ys[i][j]` is series i at xs[j]; null (or a non-finite value) leaves a gap. */
  setData(xs: readonly number[], ys: readonly (readonly (number | null)[])[]): void;
  /** The cursor at the page's current x, and the legend's values there (while not hovering). */
  setCursor(x: number): void;
}

type Data = [number[], ...(number | null)[][]];

/** Decimals enough to tell two neighbouring ticks apart. */
function tickDecimals(splits: readonly number[]): number {
  const step = splits.length > 1 ? Math.abs(splits[1]! - splits[0]!) : 1;
  return step > 0 && Number.isFinite(step) ? Math.min(8, Math.max(0, Math.ceil(-Math.log10(step) - 1e-9))) : 0;
}

/** Index of the sample nearest x (xs ascending). */
function nearestIndex(xs: readonly number[], x: number): number {
  let lo = 0,
    hi = xs.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid]! <= x) lo = mid;
    else hi = mid;
  }
  return Math.abs(xs[hi]! - x) < Math.abs(x - xs[lo]!) ? hi : lo;
}

/** y at x by linear interpolation between samples (null inside a gap). */
function valueAt(xs: readonly number[], ys: readonly (number | null)[], x: number): number | null {
  if (xs.length === 0) return null;
  const i = nearestIndex(xs, x);
  const j = xs[i]! <= x ? Math.min(i + 1, xs.length - 1) : Math.max(i - 1, 0);
  const a = ys[i],
    b = ys[j];
  if (a === null || a === undefined) return null;
  if (b === null || b === undefined || i === j) return a;
  return a + ((b - a) * (x - xs[i]!)) / (xs[j]! - xs[i]!);
}

/** uPlot's canvas pixels per CSS pixel (its bbox is in canvas pixels). */
const devicePixelRatioOf = (chart: uPlot) => chart.ctx.canvas.width / Math.max(1, chart.width);

let library: Promise<typeof uPlot> | null = null;
function loadLibrary(): Promise<typeof uPlot> {
  library ??= Promise.all([import('uplot'), import('uplot/dist/uPlot.min.css')]).then(([module]) => module.default);
  return library;
}

/** What a plot's parts share: its chart once loaded, its data, the cursor's x and its marks. */
interface PlotCore {
  chart: uPlot | null;
  data: Data;
  cursorX: number;
  /** The sample the legend shows while not hovering (-1: to be set again). */
  legendIdx: number;
  readonly line: HTMLElement;
  readonly dots: readonly HTMLElement[];
}

/** The cursor's line and dots at the page's x, and the legend's values there while the pointer is elsewhere. */
function placeCursor(p: PlotCore): void {
  const chart = p.chart;
  if (!chart) return;
  const xs = p.data[0];
  const inside = xs.length > 0 && p.cursorX >= xs[0]! && p.cursorX <= xs[xs.length - 1]!;
  p.line.hidden = !inside;
  if (!inside) return;
  const left = chart.valToPos(p.cursorX, 'x');
  const overHeight = chart.bbox.height / devicePixelRatioOf(chart); // the plotting area, without a layout read
  p.line.style.transform = `translateX(${left}px)`;
  p.dots.forEach((dot, i) => {
    const y = valueAt(xs, p.data[i + 1]!, p.cursorX);
    const top = y === null ? NaN : chart.valToPos(y, 'y');
    dot.hidden = !Number.isFinite(top) || top < 0 || top > overHeight;
    if (!dot.hidden) dot.style.transform = `translate(${left}px, ${top}px)`;
  });
  if (chart.cursor.idx !== null && chart.cursor.idx !== undefined) return; // hovering: the legend follows the pointer
  const idx = nearestIndex(xs, p.cursorX);
  if (idx === p.legendIdx) return;
  p.legendIdx = idx;
  chart.setLegend({ idx }, false);
}

/** uPlot's options: the axes in the page's colours and language, the y range kept, the series and their legend. */
function chartOptions(o: PlotOptions, size: { width: number; height: number }, onCursor: () => void): uPlot.Options {
  const number = (x: number, digits: number) => formatNumber(x, o.lang, digits);
  const style = getComputedStyle(document.documentElement);
  const ink = style.getPropertyValue('--muted').trim() || '#555b66';
  const grid = style.getPropertyValue('--line').trim() || '#d9d9d3';
  // the axes' type follows the page's (20 px on a projector: 1.25×), the lines the scenes' strokes
  const scale = (parseFloat(style.fontSize) || 16) / 16;
  const stroke = strokeScale();
  const font = `${Math.round(12 * scale)}px system-ui, sans-serif`;
  const axis = (label: string, size: number): uPlot.Axis => ({
    label,
    stroke: ink,
    font,
    labelFont: font,
    labelSize: Math.round(16 * scale),
    size: Math.round(size * scale),
    grid: { stroke: grid, width: stroke },
    ticks: { stroke: grid, width: stroke },
    values: (_u, splits) => splits.map((v) => number(v, tickDecimals(splits))),
  });
  const [lo, hi] = o.yRange ?? [Infinity, -Infinity];
  const range: uPlot.Range.Function = (_u, min, max) => {
    const a = Math.min(min, lo),
      b = Math.max(max, hi);
    const pad = (b - a || Math.abs(a) || 1) * 0.06;
    return [a - pad, b + pad];
  };
  return {
    ...size,
    scales: { x: { time: false }, y: { range } },
    axes: [axis(o.xLabel, 34), axis(o.yLabel, 50)],
    series: [
      { label: o.xLabel, value: (_u, v) => (v === null ? '—' : number(v, DECIMALS.t)) },
      ...o.series.map((s): uPlot.Series => ({
        label: s.label,
        stroke: s.color,
        width: 2 * stroke,
        points: { show: false },
        spanGaps: false,
        ...(s.dash ? { dash: [...s.dash] } : {}),
        value: (_u, v) => (v === null || !Number.isFinite(v) ? '—' : number(v, o.digits)),
      })),
    ],
    cursor: { points: { size: 7 }, drag: { x: false, y: false } },
    legend: { live: true, markers: { fill: (_u, i) => o.series[i - 1]?.color ?? ink } },
    hooks: { setCursor: [onCursor] },
  };
}

export function plot(o: PlotOptions): Plot {
  const height = o.height ?? 180;
  const headingId = `plot-${Math.random().toString(36).slice(2, 9)}`;
  const host = h('div', { class: 'plot-host', style: `min-height: ${height + 40}px` });
  const el = h(
    'figure',
    { class: 'plot', 'aria-labelledby': headingId },
    h('figcaption', { id: headingId, class: 'plot-title', text: o.title }),
    host,
  );
  const p: PlotCore = {
    chart: null,
    data: [[]],
    cursorX: 0,
    legendIdx: -1,
    line: h('div', { class: 'plot-cursor', 'aria-hidden': 'true' }),
    dots: o.series.map((s) => h('div', { class: 'plot-dot', 'aria-hidden': 'true', style: `background: ${s.color}` })),
  };
  let width = 0;
  const create = (U: typeof uPlot) => {
    width = Math.floor(host.clientWidth);
    // the pointer moved or left: the legend is set again
    const onCursor = () => {
      p.legendIdx = -1;
      placeCursor(p);
    };
    const chart = (p.chart = new U(chartOptions(o, { width: Math.max(200, width), height }, onCursor), p.data, host));
    host.style.minHeight = '';
    const wrap = chart.root.querySelector('.u-wrap');
    wrap?.setAttribute('role', 'img');
    wrap?.setAttribute('aria-label', `${o.title}: ${o.t('shared.plotAgainst', { y: o.yLabel, x: o.xLabel })}`);
    chart.over.append(p.line, ...p.dots);
    placeCursor(p);
  };

  // Refit on width only: a height that follows the content would loop.
  new ResizeObserver(() => {
    const next = Math.floor(host.clientWidth);
    if (next === width || next === 0) return;
    width = next;
    if (!p.chart) return;
    p.chart.setSize({ width: Math.max(200, width), height });
    placeCursor(p);
  }).observe(host);
  // near the screen at once; else in the first idle moment after the first frame (a print cannot wait for a load),
  // unless hidden (a compact embed)
  let asked = false;
  const draw = () => {
    if (asked) return;
    asked = true;
    near.disconnect();
    void loadLibrary().then(create);
  };
  const near = new IntersectionObserver((entries) => entries.some((e) => e.isIntersecting) && draw(), {
    rootMargin: '300px',
  });
  near.observe(host);
  void afterNextPaint().then(() => whenIdle(() => host.getClientRects().length > 0 && draw()));

  return {
    el,
    setData(xs, ys) {
      p.data = [[...xs], ...ys.map((series) => series.map((y) => (y === null || !Number.isFinite(y) ? null : y)))];
      p.legendIdx = -1;
      if (!p.chart) return;
      p.chart.setData(p.data);
      placeCursor(p);
    },
    setCursor(x) {
      p.cursorX = x;
      placeCursor(p);
    },
  };
}
