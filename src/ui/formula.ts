/**
 * A KaTeX formula that re-renders only when its TeX changed (the TeX is built from numbers, never
 * from user text). KaTeX loads after the first frame, so the picture never waits for the formulas.
 */
import type katexModule from 'katex';
import { h } from './dom';

export interface Formula {
  readonly el: HTMLElement;
  set(tex: string): void;
}

type Katex = typeof katexModule;
let katexLoading: Promise<Katex> | null = null;
/** After the first frame is drawn: rAF callbacks run before the frame's draw, the timeout after it. */
const afterFirstFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve)));
function loadKatex(): Promise<Katex> {
  katexLoading ??= afterFirstFrame()
    .then(() => Promise.all([import('katex'), import('katex/dist/katex.min.css')]))
    .then(([m]) => m.default);
  return katexLoading;
}

export function formula(displayMode = true): Formula {
  const el = h('div', { class: 'formula', tabindex: 0 }); // focusable: a wide formula scrolls, by keyboard too
  let last = '';
  let rendered = '';
  return {
    el,
    set(tex) {
      if (tex === last) return;
      last = tex;
      void loadKatex().then((katex) => {
        if (rendered === last) return;
        rendered = last;
        katex.render(last, el, { displayMode, throwOnError: false, output: 'htmlAndMathml' });
      });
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
