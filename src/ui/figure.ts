/**
 * "Download figure", in the site frame's footer: the 3D view as a PNG rendered at a slide's size (with
 * its labels, insets, and the main formula beside it if asked), and the formulas shown as TeX or SVG.
 * The view registers itself here (src/render/viewport.ts); MathJax loads only when an SVG is asked for.
 */
import { h, setText, uid } from './dom';
import { pageFormulas } from './formula';
import { afterNextPaint } from './card-schedule';
import { FIGURE_BACKGROUNDS, FIGURE_SIZES, figureFileName, figurePngName, texSnippet } from '../render/figure';
import type { FigureBackground, NamedFormula } from '../render/figure';
import type { Translate } from '../i18n';
import { currentFigureView, type FigureView } from '../render/figure-views';

export interface FigureOptions {
  readonly width: number;
  readonly height: number;
  readonly background: FigureBackground;
  /** The formula laid out beside the view (below it in a square), under its card's name. */
  readonly readout: NamedFormula | null;
}

const INK = '#1b1d21';
/** The readout's ink on a dark slide: the site's ink through DARK_SLIDE_FILTER, near white. */
const INK_ON_DARK = '#e6e8ec';
/**
 * The offline single-file pages leave MathJax out (it would be inlined: 1.2 MB each): there, the TeX export only, and
 * no formula in the PNG.
 */
const WITH_SVG = import.meta.env.MODE !== 'offline';
/** MathJax's chunk could not be loaded: the site kept offline by its service worker leaves it out (vite.config.ts). */
class TypesetterUnreachable extends Error {}
const texToSvg = () =>
  (WITH_SVG ? import('./figure-svg') : Promise.reject(new Error('offline'))).then(
    (m) => m.texToSvg,
    () => {
      throw new TypesetterUnreachable();
    },
  );

/** An SVG's text as an image `widthPx` wide (its own aspect kept). */
async function svgImage(svg: string, widthPx: number, heightPx: number, ink: string): Promise<HTMLImageElement> {
  const sized = svg
    .replace(/<svg ([^>]*?)width="[^"]*" height="[^"]*"/, `<svg $1width="${widthPx}" height="${heightPx}"`)
    .replace('<svg ', `<svg color="${ink}" `);
  const image = new Image(widthPx, heightPx);
  image.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(sized)}`;
  await image.decode();
  return image;
}

/** The formula's natural size in em, from MathJax's viewBox (1000 units to the em). */
function svgSizeEm(svg: string): [number, number] {
  const box = /viewBox="[-\d.]+ [-\d.]+ ([\d.]+) ([\d.]+)"/.exec(svg);
  return box ? [Number(box[1]) / 1000, Number(box[2]) / 1000] : [10, 2];
}

/** Words in lines no wider than `width` (a word longer than that gets a line of its own). */
export function wrap(text: string, width: number, measure: (text: string) => number): string[] {
  const lines: string[] = [];
  for (const word of text.split(/\s+/).filter(Boolean)) {
    const last = lines[lines.length - 1];
    if (last !== undefined && measure(`${last} ${word}`) <= width) lines[lines.length - 1] = `${last} ${word}`;
    else lines.push(word);
  }
  return lines;
}

/**
 * The figure: the view rendered at its part of the image (the whole image, or beside the readout)
 * in one frame. The readout's formula is typeset first (MathJax, asynchronously), so that the view's
 * render and read-back stay one synchronous step.
 */
export async function makeFigure(view: FigureView, o: FigureOptions): Promise<HTMLCanvasElement> {
  if (!view.render) throw new Error('no WebGL');
  const landscape = o.width / o.height >= 1.2;
  const panel = o.readout ? (landscape ? Math.round(o.width * 0.36) : Math.round(o.height * 0.3)) : 0;
  const [viewWidth, viewHeight] = landscape ? [o.width - panel, o.height] : [o.width, o.height - panel];
  let formulaSvg: string | null = null;
  if (o.readout) {
    const { svg } = (await texToSvg())(o.readout.tex);
    formulaSvg = svg;
  }
  const image = h('canvas', { width: o.width, height: o.height });
  const g = image.getContext('2d')!;
  const ink = o.background === 'dark' ? INK_ON_DARK : INK;
  if (o.background === 'white') {
    g.fillStyle = '#ffffff';
    g.fillRect(0, 0, o.width, o.height);
  }
  // the formula's image first: decoding is asynchronous, the view's frame is not
  let formulaImage: { image: HTMLImageElement; x: number; y: number } | null = null;
  let heading: { lines: string[]; x: number; y: number } | null = null;
  const headingPx = Math.round(o.height / 36);
  const headingFont = `600 ${headingPx}px system-ui, sans-serif`;
  if (o.readout && formulaSvg) {
    const pad = Math.round(o.height / 27);
    const [px, py, pw, ph] = landscape ? [viewWidth, 0, panel, o.height] : [0, viewHeight, o.width, panel];
    const roomWidth = pw - 2 * pad;
    g.font = headingFont;
    const lines = wrap(o.readout.name, roomWidth, (text) => g.measureText(text).width);
    const headingHeight = (lines.length + 0.6) * headingPx * 1.2;
    const [emWidth, emHeight] = svgSizeEm(formulaSvg);
    const emPx = Math.min(o.height / 22, roomWidth / emWidth, (ph - 2 * pad - headingHeight) / emHeight);
    const [w, hgt] = [Math.round(emWidth * emPx), Math.round(emHeight * emPx)];
    const top = py + Math.max(pad, (ph - hgt - headingHeight) / 2);
    heading = { lines, x: px + pad, y: top };
    formulaImage = { image: await svgImage(formulaSvg, w, hgt, ink), x: px + pad, y: top + headingHeight };
  }
  g.drawImage(view.render(viewWidth, viewHeight, o.background), 0, 0);
  if (formulaImage && heading) {
    g.fillStyle = ink;
    g.font = headingFont;
    g.textBaseline = 'top';
    heading.lines.forEach((line, i) => g.fillText(line, heading.x, heading.y + i * headingPx * 1.2));
    g.drawImage(
      formulaImage.image,
      formulaImage.x,
      formulaImage.y,
      formulaImage.image.width,
      formulaImage.image.height,
    );
  }
  return image;
}

/** Saves `blob` as the file `name` (the browser's download; the exercises' SCORM package uses it too). */
export function download(blob: Blob, name: string): void {
  const href = URL.createObjectURL(blob);
  const a = h('a', { href, download: name, hidden: true });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(href), 10_000);
}

export interface FigurePanelOptions {
  readonly t: Translate;
  readonly pageId: string;
  /** The page's own parameters now, and its URL (the TeX file says where it came from). */
  readonly params: () => URLSearchParams;
  readonly url: () => string;
  readonly title: string;
}

const BACKGROUND_NAMES = { transparent: 'figure.transparent', white: 'figure.white', dark: 'figure.dark' } as const;

/** The panel's controls: the PNG's size, background and formula, the formula to export, a status line. */
function figurePanelBody(t: Translate) {
  const id = (name: string) => uid(`figure-${name}`);
  const sizeId = id('size'),
    backgroundId = id('background'),
    readoutId = id('readout'),
    formulaId = id('formula');
  const size = h(
    'select',
    { id: sizeId },
    ...FIGURE_SIZES.map((s, i) =>
      h('option', {
        value: i,
        text: `${s.width} × ${s.height}${s.width === s.height ? ` (${t('figure.square')})` : ' (16:9)'}`,
      }),
    ),
  );
  const background = h(
    'select',
    { id: backgroundId },
    ...FIGURE_BACKGROUNDS.map((b) => h('option', { value: b, text: t(BACKGROUND_NAMES[b]) })),
  );
  const readout = h('input', { type: 'checkbox', id: readoutId });
  const pngButton = h('button', { type: 'button', text: t('figure.downloadPng') });
  const pngPart = h(
    'fieldset',
    { class: 'figure-png' },
    h('legend', { text: t('figure.png') }),
    h('span', { class: 'field' }, h('label', { for: sizeId, text: t('figure.size') }), size),
    h('span', { class: 'field' }, h('label', { for: backgroundId, text: t('figure.background') }), background),
    WITH_SVG && h('span', { class: 'check' }, readout, h('label', { for: readoutId, text: t('figure.readout') })),
    pngButton,
  );
  const formulaSelect = h('select', { id: formulaId });
  const svgButton = h('button', { type: 'button', text: t('figure.downloadSvg') });
  const texButton = h('button', { type: 'button', text: t('figure.downloadTex') });
  const noFormulas = h('p', { class: 'explain', hidden: true, text: t('figure.noFormulas') });
  const formulaControls = h(
    'div',
    { class: 'figure-formula-controls' },
    WITH_SVG && h('span', { class: 'field' }, h('label', { for: formulaId, text: t('figure.formula') }), formulaSelect),
    WITH_SVG && svgButton,
    texButton,
  );
  const formulaPart = h(
    'fieldset',
    { class: 'figure-formulas' },
    h('legend', { text: t('figure.formulas') }),
    formulaControls,
    noFormulas,
  );
  const status = h('p', { class: 'figure-status', role: 'status' });
  const el = h('div', { class: 'figure-body' }, pngPart, formulaPart, status);
  const parts = { size, background, readout, pngButton, pngPart, formulaSelect, svgButton, texButton };
  return { el, ...parts, noFormulas, formulaControls, status };
}
type FigurePanelBody = ReturnType<typeof figurePanelBody>;

/** The view's and the formulas' state now: the PNG part without a view, the formula list as the page shows it. */
function refreshFigurePanel(body: FigurePanelBody, t: Translate): void {
  const v = currentFigureView();
  body.pngPart.hidden = v === null;
  body.pngButton.disabled = v?.render === null;
  if (v && !v.render) setText(body.status, t('figure.noWebgl'));
  const formulas = pageFormulas();
  const chosen = body.formulaSelect.value;
  body.formulaSelect.replaceChildren(...formulas.map((f, i) => h('option', { value: i, text: f.name })));
  // ('' before the first list: keep the first formula shown)
  if (chosen !== '' && Number(chosen) < formulas.length) body.formulaSelect.value = chosen;
  body.formulaControls.hidden = formulas.length === 0;
  body.noFormulas.hidden = formulas.length > 0;
}

/** The PNG: the view rendered at the chosen size, with the main formula if asked. */
async function downloadPng(body: FigurePanelBody, o: FigurePanelOptions): Promise<void> {
  const { t } = o;
  const v = currentFigureView();
  if (!v?.render) return setText(body.status, t('figure.noWebgl'));
  setText(body.status, t('figure.rendering'));
  await afterNextPaint(); // the render is one frame, but the reader sees "Rendering…" first
  const size = FIGURE_SIZES[Number(body.size.value)]!;
  const main = body.readout.checked ? (pageFormulas()[0] ?? null) : null;
  const background = body.background.value as FigureBackground;
  const canvas = await makeFigure(v, { ...size, background, readout: main });
  const blob = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, 'image/png'));
  if (!blob) throw new Error('no PNG');
  const name = figurePngName(o.pageId, o.params(), size, background, main !== null);
  download(blob, name);
  setText(body.status, t('figure.done', { file: name }));
}

/** One formula as SVG, typeset by MathJax. */
async function downloadSvg(body: FigurePanelBody, o: FigurePanelOptions): Promise<void> {
  const { t } = o;
  const index = Number(body.formulaSelect.value);
  const chosen = pageFormulas()[index]; // its TeX now: the state may have moved since the list was made
  if (!chosen) return;
  setText(body.status, t('figure.typesetting'));
  const { svg, error } = (await texToSvg())(chosen.tex);
  if (error) return setText(body.status, t('figure.svgFailed', { error }));
  const name = figureFileName(o.pageId, o.params(), `formula-${index + 1}`, 'svg');
  download(new Blob([svg], { type: 'image/svg+xml' }), name);
  setText(body.status, t('figure.done', { file: name }));
}

/**
 * The footer's "Download figure" panel (a <details>, keyboard-usable, every control labelled): its
 * body, put into `panel` (page.ts loads this module when the panel is first opened).
 */
export function fillFigurePanel(panel: HTMLDetailsElement, o: FigurePanelOptions): void {
  const { t } = o;
  const body = figurePanelBody(t);
  panel.append(body.el);
  const refresh = () => refreshFigurePanel(body, t);
  panel.addEventListener('toggle', () => {
    if (panel.open) refresh();
  });
  refresh(); // it is open now: this module was loaded by the first opening
  body.formulaSelect.addEventListener('focus', refresh);

  let busy = false;
  const run = async (work: () => Promise<void>) => {
    if (busy) return;
    busy = true;
    try {
      await work();
    } catch (error) {
      setText(body.status, t(error instanceof TypesetterUnreachable ? 'figure.needsNetwork' : 'figure.failed'));
    } finally {
      busy = false;
    }
  };
  body.pngButton.addEventListener('click', () => void run(() => downloadPng(body, o)));
  body.texButton.addEventListener(
    'click',
    () =>
      void run(async () => {
        const name = figureFileName(o.pageId, o.params(), 'formulas', 'tex');
        download(new Blob([texSnippet(o.title, o.url(), pageFormulas())], { type: 'application/x-tex' }), name);
        setText(body.status, t('figure.done', { file: name }));
      }),
  );
  body.svgButton.addEventListener('click', () => void run(() => downloadSvg(body, o)));
}
