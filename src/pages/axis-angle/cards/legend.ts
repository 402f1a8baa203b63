/** The legend under the view: each vector shown, its components and what it is; the drawing's scale; the drag hint. */
import { h, setText } from '../../../ui/dom';
import type { Formats } from '../../../ui/format';
import type { PageContext } from '../../../ui/page';
import type { Derived, State } from '../state';
import { COLORS, NAMES, U1_COLOR, U2_COLOR, css } from './drawing';

interface LegendRow {
  readonly el: HTMLElement;
  set(name: string, values: readonly number[], role: string): void;
}

/**
 * One line of the legend: a bar and the name in the vector's colour, its components, what it is (text, not colour
 * alone).
 */
function legendRow(color: number, format: Formats): LegendRow {
  const name = h('span', { class: 'legend-name', style: `color:${css(color)}` });
  const value = h('span', { class: 'value' });
  const role = h('span', { class: 'explain' });
  const el = h(
    'li',
    {},
    h('span', { 'aria-hidden': 'true', style: `color:${css(color)}`, text: '━ ' }),
    name,
    ' ',
    value,
    role,
  );
  return {
    el,
    set(text, values, what) {
      setText(name, text);
      setText(value, format.tuple(values, 'entryFull'));
      setText(role, what ? ` — ${what}` : '');
    },
  };
}

/** The legend's elements (after the view's select, in the card under the view) and their update. */
export function legend(ctx: PageContext<State>): { els: HTMLElement[]; update(state: State, d: Derived): void } {
  const { t, format } = ctx;
  const rows = {
    n: legendRow(COLORS.n, format),
    v: legendRow(COLORS.v, format),
    par: legendRow(COLORS.par, format),
    perp: legendRow(COLORS.perp, format),
    cross: legendRow(COLORS.cross, format),
    prime: legendRow(COLORS.prime, format),
    term0: legendRow(COLORS.v, format),
    term1: legendRow(COLORS.cross, format),
    term2: legendRow(COLORS.par, format),
    u1: legendRow(U1_COLOR, format),
    u2: legendRow(U2_COLOR, format),
    minAxis: legendRow(COLORS.n, format),
  };
  const rowsFor: Record<State['view'], (keyof typeof rows)[]> = {
    parts: ['n', 'v', 'par', 'perp', 'cross', 'prime'],
    terms: ['term0', 'term1', 'term2', 'prime'],
    between: ['u1', 'u2', 'minAxis'],
  };
  const scaleNote = h('p', { class: 'explain' });
  const dragHint = h('p', { class: 'explain', text: t('axis-angle.dragHint') });
  const setRows = (view: State['view'], d: Derived) => {
    const visible = new Set(rowsFor[view]);
    for (const [key, row] of Object.entries(rows)) row.el.hidden = !visible.has(key as keyof typeof rows);
    if (view === 'parts') {
      rows.n.set('n', d.n.unit, t('axis-angle.legendN'));
      rows.v.set('v', d.v, t('axis-angle.legendV'));
      rows.par.set(NAMES.par, d.vPar, t('axis-angle.legendPar'));
      rows.perp.set(NAMES.perp, d.vPerp, t('axis-angle.legendPerp'));
      rows.cross.set(NAMES.cross, d.nxv, t('axis-angle.legendCross'));
      rows.prime.set(NAMES.prime, d.vPrime, t('axis-angle.legendPrime'));
    } else if (view === 'terms') {
      (['term0', 'term1', 'term2'] as const).forEach((key, i) =>
        rows[key].set(NAMES.terms[i]!, d.terms[i]!, t(`axis-angle.legendTerm${i as 0 | 1 | 2}`)),
      );
      rows.prime.set(NAMES.prime, d.vPrime, t('axis-angle.legendSum'));
    } else {
      rows.u1.set('u₁', d.between.u1.unit, t('axis-angle.legendU1'));
      rows.u2.set('u₂', d.between.u2.unit, t('axis-angle.legendU2'));
      rows.minAxis.set('n', d.between.axis, t('axis-angle.legendMinAxis'));
    }
  };
  return {
    els: [
      h('ul', { class: 'legend', 'aria-label': t('axis-angle.legend') }, ...Object.values(rows).map((row) => row.el)),
      scaleNote,
      dragHint,
    ],
    update(state, d) {
      const view = state.view;
      setRows(view, d);
      setText(
        scaleNote,
        view === 'terms'
          ? t('axis-angle.termsScale', { scale: format.magnitude(d.termsDrawing.scale, 'magnitude') })
          : view === 'parts' && d.scale !== 1
            ? t('axis-angle.scale', { scale: format.magnitude(d.scale, 'magnitude') })
            : '',
      );
      scaleNote.hidden = scaleNote.textContent === '';
      dragHint.hidden = view !== 'between';
    },
  };
}
