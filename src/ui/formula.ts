/** A KaTeX formula that re-renders only when its TeX changed (the TeX is built from numbers, never from user text). */
import katex from 'katex';
import 'katex/dist/katex.min.css';
import { h } from './dom';

export interface Formula {
  readonly el: HTMLElement;
  set(tex: string): void;
}

export function formula(displayMode = true): Formula {
  const el = h('div', { class: 'formula', tabindex: 0 }); // focusable: a wide formula scrolls, by keyboard too
  let last = '';
  return {
    el,
    set(tex) {
      if (tex === last) return;
      last = tex;
      katex.render(tex, el, { displayMode, throwOnError: false, output: 'htmlAndMathml' });
    },
  };
}

/** A number for TeX: fixed decimals, a real minus, a decimal comma `{,}` in French. */
export function texNumber(x: number, lang: 'fr' | 'en', digits = 3): string {
  const r = Math.abs(x) < 0.5 * 10 ** -digits ? 0 : x;
  const s = r.toFixed(digits);
  return lang === 'fr' ? s.replace('.', '{,}') : s;
}

export function texMatrix(rows: readonly (readonly number[])[], lang: 'fr' | 'en', digits = 3): string {
  return `\\begin{pmatrix}${rows.map((r) => r.map((x) => texNumber(x, lang, digits)).join(' & ')).join(' \\\\ ')}\\end{pmatrix}`;
}
