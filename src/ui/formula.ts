/**
 * A KaTeX formula that re-renders only when its TeX changed (the TeX is built from numbers, never
 * from user text). KaTeX loads after the first frame, so the picture never waits for the formulas.
 */
import type katexModule from 'katex';
import { h } from './dom';
import { isLang, translator } from '../i18n';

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

/** The smallest font scale a formula is shrunk to before it scrolls (a phone): still legible. */
const MIN_SCALE = 0.72;

/**
 * A formula wider than its box is first shrunk (down to MIN_SCALE), then scrolls, and then says so:
 * at 1024 px every formula fits; on a phone a wide one scrolls with a visible hint.
 */
function fit(el: HTMLElement, hint: HTMLElement): void {
  el.style.fontSize = '';
  const natural = el.scrollWidth;
  const room = el.clientWidth;
  const scale = natural > room + 1 ? Math.max(MIN_SCALE, Math.floor((room / natural) * 100) / 100) : 1;
  if (scale < 1) el.style.fontSize = `${scale}em`;
  hint.hidden = !(el.scrollWidth > el.clientWidth + 1);
}

const fitting = new Map<Element, () => void>();
const resizes = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver((entries) => {
  for (const entry of entries) fitting.get(entry.target)?.();
});

export function formula(displayMode = true): Formula {
  const body = h('div', { class: 'formula-body', tabindex: 0 }); // focusable: a wide formula scrolls, by keyboard too
  const hint = h('p', { class: 'formula-hint', hidden: true, 'aria-hidden': 'true' });
  const el = h('div', { class: 'formula' }, body, hint);
  let last = '';
  let rendered = '';
  let width = 0;
  fitting.set(el, () => {
    if (el.clientWidth === width) return;
    width = el.clientWidth;
    fit(body, hint);
  });
  resizes?.observe(el);
  return {
    el,
    set(tex) {
      if (tex === last) return;
      last = tex;
      void loadKatex().then((katex) => {
        if (rendered === last) return;
        rendered = last;
        katex.render(last, body, { displayMode, throwOnError: false, output: 'htmlAndMathml' });
        const lang = document.documentElement.lang;
        hint.textContent = translator(isLang(lang) ? lang : 'en')('formula.scroll');
        fit(body, hint);
        void document.fonts?.ready.then(() => fit(body, hint)); // KaTeX's fonts change its width once loaded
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
