/**
 * Text with TeX in it — prose, `$…$` inline and `$$…$$` display — as DOM nodes: the prose as text
 * nodes (never parsed as HTML), the TeX typeset by KaTeX, which loads after the first frame as in
 * formula.ts (the page's words never wait for it). Used by the exercises page (statements, hints,
 * solutions) and meant for any page that writes sentences with formulas in them.
 */
import { h } from './dom';
import { formula, loadKatex } from './formula';

export type RichPiece =
  { readonly kind: 'text'; readonly text: string } | { readonly kind: 'inline' | 'display'; readonly tex: string };

/**
 * The pieces of a text, in order. A `$` with no closing partner stays in the prose, as typed; an
 * empty `$$` pair is prose too. Pure (tested in Node).
 */
export function splitRich(text: string): RichPiece[] {
  const pieces: RichPiece[] = [];
  const push = (piece: RichPiece) => {
    const last = pieces[pieces.length - 1];
    if (piece.kind === 'text' && last?.kind === 'text')
      pieces[pieces.length - 1] = { kind: 'text', text: last.text + piece.text };
    else if (piece.kind !== 'text' || piece.text !== '') pieces.push(piece);
  };
  const pattern = /\$\$([^$]+)\$\$|\$([^$]+)\$/g;
  let at = 0;
  for (let m = pattern.exec(text); m; m = pattern.exec(text)) {
    push({ kind: 'text', text: text.slice(at, m.index) });
    push(m[1] !== undefined ? { kind: 'display', tex: m[1].trim() } : { kind: 'inline', tex: m[2]!.trim() });
    at = m.index + m[0].length;
  }
  push({ kind: 'text', text: text.slice(at) });
  return pieces;
}

/**
 * The text as a paragraph-like element (`tag`, default `p`; a text with display math is a `div`).
 * Each TeX piece is a `.tex` element, marked `data-pending` until typeset; KaTeX writes HTML and
 * MathML (screen readers read the formula; its TeX stays in an annotation). A display formula is
 * the pages' `formula()`: wider than its box, it shrinks, then scrolls and says so.
 */
export function richText(text: string, o: { tag?: 'p' | 'div' | 'span' | 'li'; class?: string } = {}): HTMLElement {
  const pieces = splitRich(text);
  const tag = o.tag ?? (pieces.some((p) => p.kind === 'display') ? 'div' : 'p');
  const el = h(tag, { class: ['rich', o.class].filter(Boolean).join(' ') });
  for (const piece of pieces) {
    if (piece.kind === 'text') {
      el.append(document.createTextNode(piece.text));
      continue;
    }
    if (piece.kind === 'display') {
      const display = formula(true);
      display.el.classList.add('tex', 'tex-display');
      display.set(piece.tex);
      el.append(display.el);
      continue;
    }
    const box = h('span', { class: 'tex', 'data-pending': '' });
    box.textContent = piece.tex; // readable (as TeX) until KaTeX arrives, and if it never does
    el.append(box);
    void loadKatex().then((katex) => {
      katex.render(piece.tex, box, { displayMode: false, throwOnError: false, output: 'htmlAndMathml' });
      box.removeAttribute('data-pending');
    });
  }
  return el;
}
