/**
 * One matrix in every layout a student meets: the lecture's rows, three.js `set(…)` (row-major
 * arguments), three.js `.elements`, gl-matrix and GLSL (column-major), each with its one-line why.
 */
import { h, setText } from './dom';
import { copyButton } from './code';
import { DECIMALS, formatNumber, type Lang, type MessageKey, type Translate } from '../i18n';

export const LAYOUTS = ['lecture', 'threeSet', 'threeElements', 'gl', 'glsl'] as const;
export type Layout = (typeof LAYOUTS)[number];

/** A number as code: a dot, at most 6 decimals, no trailing zeros, no −0. */
export function codeNumber(x: number): string {
  const r = Math.abs(x) < 5e-7 ? 0 : x;
  const text = r.toFixed(6).replace(/\.?0+$/, '');
  return text === '-0' ? '0' : text;
}

/** The text of a row-major n×n matrix (n = 3 or 4) in one layout. */
export function formatMatrix(rows: readonly (readonly number[])[], layout: Layout, lang: Lang): string {
  const n = rows.length;
  const columns = rows[0]!.map((_, c) => rows.map((r) => r[c]!));
  const list = (values: readonly number[]) => values.map(codeNumber).join(', ');
  switch (layout) {
    case 'lecture': {
      const cells = rows.map((r) => r.map((x) => formatNumber(x, lang, DECIMALS.entryFull)));
      const width = Math.max(...cells.flat().map((c) => c.length));
      return cells.map((r) => `│ ${r.map((c) => c.padStart(width)).join('  ')} │`).join('\n');
    }
    case 'threeSet':
      return `new THREE.Matrix${n}().set(\n${rows.map((r) => `  ${list(r)}`).join(',\n')}\n);`;
    case 'threeElements':
      return `matrix.elements = [\n${columns.map((c) => `  ${list(c)}`).join(',\n')}\n];`;
    case 'gl':
      return `mat${n}.fromValues(\n${columns.map((c) => `  ${list(c)}`).join(',\n')}\n);`;
    case 'glsl':
      return `mat${n}(\n${columns.map((c) => `  ${list(c).replace(/(^|, )(-?\d+)(?=,|$)/g, '$1$2.0')}`).join(',\n')}\n)`;
  }
}

const LABEL: Record<Layout, [MessageKey, MessageKey]> = {
  lecture: ['readout.lecture', 'readout.lectureWhy'],
  threeSet: ['readout.threeSet', 'readout.threeSetWhy'],
  threeElements: ['readout.threeElements', 'readout.threeElementsWhy'],
  gl: ['readout.gl', 'readout.glWhy'],
  glsl: ['readout.glsl', 'readout.glslWhy'],
};

export interface MatrixReadout {
  readonly el: HTMLElement;
  set(rows: readonly (readonly number[])[], layout: Layout): void;
}

export function matrixReadout(t: Translate, lang: Lang, onLayout: (layout: Layout) => void): MatrixReadout {
  const buttons = LAYOUTS.map((layout) => {
    const b = h('button', { type: 'button', class: 'segment', 'aria-pressed': 'false', 'data-layout': layout });
    b.addEventListener('click', () => onLayout(layout));
    return b;
  });
  const code = h('pre', { class: 'matrix-code', tabindex: 0 });
  const why = h('p', { class: 'why' });
  const copy = copyButton(t, () => code.textContent ?? '', '');
  const el = h(
    'div',
    { class: 'readout' },
    h('div', { class: 'segments', role: 'group', 'aria-label': t('readout.layout') }, ...buttons),
    code,
    h('div', { class: 'readout-foot' }, why, copy.el),
  );
  return {
    el,
    set(rows, layout) {
      const size = { n: rows.length, count: rows.length ** 2 }; // labels follow the size: Matrix3.set(…) takes 9
      buttons.forEach((b, i) => {
        setText(b, t(LABEL[LAYOUTS[i]!][0], size));
        b.setAttribute('aria-pressed', String(b.dataset.layout === layout));
      });
      setText(code, formatMatrix(rows, layout, lang));
      code.setAttribute('aria-label', t(LABEL[layout][0], size));
      copy.name(t(LABEL[layout][0], size));
      setText(why, t(LABEL[layout][1], size));
    },
  };
}
