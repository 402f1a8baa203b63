/**
 * A KaTeX formula that re-renders only when its TeX changed (the TeX is built from numbers, never
 * from user text). KaTeX loads after the first frame, so the picture never waits for the formulas, and only when a
 * formula is near the screen or the reader scrolls.
 */
import type katexModule from 'katex';
import { h } from './dom';
import { afterViewDrag } from './view-drag';
import { afterNextPaint, whenIdle } from './card-schedule';
import { isLang, translator } from '../i18n';
import type { NamedFormula } from '../render/figure';
import { patchChildren } from './dom-patch';

export interface Formula {
  readonly el: HTMLElement;
  set(tex: string): void;
}

type Katex = typeof katexModule;
let katexLoading: Promise<Katex> | null = null;
/** After the first frame is drawn: rAF callbacks run before the frame's draw, the timeout after it. */
let katexAsked: () => void = () => undefined;
/** KaTeX, once something asked for it (loadKatex): the formulas set before wait on this, not on a load of their own. */
const katexReady = new Promise<void>((resolve) => (katexAsked = resolve)).then(() => loadKatex());
/** KaTeX and its CSS, loaded once, after the first frame. */
export function loadKatex(): Promise<Katex> {
  katexAsked();
  katexLoading ??= afterNextPaint()
    .then(() => Promise.all([import('katex'), import('katex/dist/katex.min.css')]))
    .then(([m]) => m.default);
  return katexLoading;
}
/**
 * Issue 24: a page whose formulas all lie below the first screen does not make its first frame wait for KaTeX (83 KB
 * gzip): the first scroll asks for it (a formula coming in sight does too, see `sights`), and every formula is
 * typeset then (out of sight: when idle), well before the reader reaches one.
 */
if (typeof window !== 'undefined')
  window.addEventListener('scroll', () => void loadKatex(), { once: true, passive: true });

/** The longest a page waits for its formulas to take their height (a focus link's scroll, an embed's first size). */
export const SETTLE_MS = 3000;

/**
 * Loads KaTeX and resolves once no formula of the page waits for it (`data-pending`: those out of sight are typeset in
 * idle time), or `withinMs` after KaTeX came (a slow machine), or when KaTeX cannot load (offline, blocked): the
 * formulas' boxes have their height then.
 */
export function formulasSettled(withinMs: number): Promise<void> {
  return loadKatex()
    .catch(() => undefined)
    .then(
      () =>
        new Promise((resolve) => {
          const deadline = performance.now() + withinMs;
          const check = () =>
            document.querySelector('.formula[data-pending]') === null || performance.now() > deadline
              ? resolve()
              : requestAnimationFrame(check);
          check();
        }),
    );
}

/** The smallest font scale a formula is shrunk to before it scrolls (a phone): still legible. */
const MIN_SCALE = 0.72;

/** A shrunk formula grows back only by more than this: the digits changing under a drag do not refit it each frame. */
const GROW_STEP = 0.015;
/** The font scale at which a formula `natural` pixels wide fits `room`. */
const fittedScale = (natural: number, room: number) =>
  natural > room + 1 ? Math.max(MIN_SCALE, Math.floor((room / natural) * 100) / 100) : 1;

/** The width of what KaTeX drew in `body` (its box may be wider: a display formula is centred in it). */
function typesetWidth(body: HTMLElement): number {
  const drawn = body.querySelector('.katex-html');
  if (!drawn) return body.scrollWidth;
  const range = document.createRange();
  range.selectNodeContents(drawn);
  return range.getBoundingClientRect().width;
}

/**
 * A formula wider than its box is first shrunk (down to MIN_SCALE), then scrolls, and then says so:
 * at 1024 px every formula fits; on a phone a wide one scrolls with a visible hint. Fitted once per
 * frame, before it is drawn, with one read of the layout (twice only when a shrunk formula may grow):
 * dragging a slider re-typesets formulas at every input.
 */
function fitter(body: HTMLElement, hint: HTMLElement): () => void {
  let scale = 1;
  let pending = false;
  const fit = () => {
    pending = false;
    let room = body.clientWidth;
    if (room === 0) return; // not laid out (hidden): fitted when it gets a size
    let natural = body.scrollWidth / scale; // the width scales with the font
    // a shrunk formula that may grow (its typeset width, read without a layout, fits a scale larger by a step more than
    // a digit's jitter): how wide is it unshrunk? Measured only then, not at every input (two more layouts of the page)
    if (scale < 1 && fittedScale(typesetWidth(body) / scale, room) > scale + GROW_STEP) {
      body.style.fontSize = '';
      scale = 1;
      room = body.clientWidth;
      natural = body.scrollWidth;
    }
    // a shrunk formula that still fits keeps its scale (scrollWidth then reads its box, not its width)
    const next = scale < 1 && natural * scale <= room + 1 ? scale : fittedScale(natural, room);
    if (next !== scale) {
      body.style.fontSize = next < 1 ? `${next}em` : '';
      scale = next;
      natural = body.scrollWidth / scale; // not every part of a formula scales with the font
    }
    const fits = natural * scale <= room + 1;
    if (hint.hidden !== fits) hint.hidden = fits; // not written when unchanged
  };
  return () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(fit);
  };
}

const refits = new Map<Element, () => void>();
/**
 * Refitted when its box gets narrower or wider, never for a change of height alone: the fit changes
 * the font size, so the height, and reacting to that would shrink and grow it again every frame.
 */
const fittedWidths = new WeakMap<Element, number>();
const resizes =
  typeof ResizeObserver === 'undefined'
    ? null
    : new ResizeObserver((entries) => {
        for (const entry of entries) {
          if (fittedWidths.get(entry.target) === entry.contentRect.width) continue;
          fittedWidths.set(entry.target, entry.contentRect.width);
          refits.get(entry.target)?.();
        }
      });
// KaTeX's fonts change the formulas' widths as they arrive (after the first typesetting, often)
if (typeof document !== 'undefined')
  document.fonts?.addEventListener('loadingdone', () => refits.forEach((refit) => refit())); // (not in Node: text-with-tex.ts's pure part is unit-tested)

/**
 * Formulas out of sight are typeset when the page is idle (within IDLE_MS), so that a slider or Play
 * pays only for the formulas on screen; one coming into sight is typeset at once. Once KaTeX is loaded (a formula
 * near the screen, the first scroll), screen readers and the e2e tests find every formula current shortly after
 * (`data-pending` marks the others).
 */
const IDLE_MS = 150;
const inSight = new WeakMap<Element, boolean>();
const onSight = new Map<Element, () => void>();
const sights =
  typeof IntersectionObserver === 'undefined'
    ? null
    : new IntersectionObserver(
        (entries) => {
          for (const entry of entries) {
            inSight.set(entry.target, entry.isIntersecting);
            if (entry.isIntersecting) onSight.get(entry.target)?.();
          }
        },
        { rootMargin: '100px' },
      );
// not during a drag in a 3D view (view-drag.ts)
const whenIdleNoDrag = (run: () => void) => whenIdle(() => afterViewDrag(run), IDLE_MS);

/** Every formula of the page with its TeX now: "Download figure" exports the ones shown. */
const registry: { readonly el: HTMLElement; readonly tex: () => string }[] = [];

/**
 * KaTeX loads in the first idle moment after the first frame too, whatever the reader does: a screen reader's virtual
 * cursor reads the page without scrolling it, and a print cannot wait for a load. Not where no formula is shown (a
 * compact embed whose cards with formulas are hidden).
 */
if (typeof window !== 'undefined')
  void afterNextPaint().then(() =>
    whenIdleNoDrag(() => {
      if (registry.some((f) => f.el.getClientRects().length > 0)) void loadKatex();
    }),
  );

/**
 * The page's formulas that are shown (not hidden, not in a card a compact embed leaves out), in page
 * order, each named by its card's heading (numbered when a card has several); the first is the main one.
 */
export function pageFormulas(): NamedFormula[] {
  const shown = registry
    .filter((f) => f.el.isConnected && f.el.getClientRects().length > 0 && f.tex() !== '')
    .sort((a, b) => (a.el.compareDocumentPosition(b.el) & Node.DOCUMENT_POSITION_FOLLOWING ? -1 : 1));
  const headingOf = (el: HTMLElement) => {
    const heading = el.closest('section, .card')?.querySelector('h2, h3') ?? document.querySelector('h1');
    return heading?.textContent?.trim() || document.title;
  };
  const names = shown.map((f) => headingOf(f.el));
  return shown.map((f, i) => {
    const same = names.filter((name) => name === names[i]);
    const name =
      same.length > 1 ? `${names[i]} (${names.slice(0, i + 1).filter((n) => n === names[i]).length})` : names[i]!;
    return { name, tex: f.tex() };
  });
}

/** Where a formula is typeset before it is patched into its box: one for the page (typesetting is synchronous). */
let scratch: HTMLElement | undefined;

export function formula(displayMode = true): Formula {
  const body = h('div', { class: 'formula-body', tabindex: 0 }); // focusable: a wide formula scrolls, by keyboard too
  const lang = document.documentElement.lang;
  const hint = h('p', {
    class: 'formula-hint',
    hidden: true,
    'aria-hidden': 'true',
    text: translator(isLang(lang) ? lang : 'en')('formula.scroll'),
  });
  const el = h('div', { class: 'formula' }, body, hint);
  const refit = fitter(body, hint);
  let last = '';
  let rendered = '';
  let idle = false;
  refits.set(body, refit);
  registry.push({ el, tex: () => last });
  resizes?.observe(body);
  sights?.observe(body);
  const render = (katex: Katex) => {
    if (rendered === last) return;
    rendered = last;
    el.removeAttribute('data-pending');
    // typeset aside, then only what changed written into the page (dom-patch.ts): a slider's input changes digits
    scratch ??= document.createElement('div');
    katex.render(last, scratch, { displayMode, throwOnError: false, output: 'htmlAndMathml' });
    patchChildren(body, scratch);
    scratch.textContent = '';
    refit();
  };
  onSight.set(body, () => {
    if (rendered !== last) void loadKatex().then(render);
  });
  return {
    el,
    set(tex) {
      if (tex === last) return;
      last = tex;
      el.setAttribute('data-pending', '');
      void (sights ? katexReady : loadKatex()).then((katex) => {
        // before the observer's first answer a formula counts as in sight (the first typesetting is at once)
        if (inSight.get(body) !== false) return render(katex);
        if (idle) return;
        idle = true;
        whenIdleNoDrag(() => {
          idle = false;
          render(katex);
        });
      });
    },
  };
}
