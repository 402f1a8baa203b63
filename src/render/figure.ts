/**
 * "Download figure": the pure parts (file names, the export camera's field of view, where a point
 * lands in the image, the TeX snippet) and the labels drawn into the image. No three.js here: the
 * gallery and the exercises page import the site frame, which imports this.
 */
import { moved, type Box, type Offset } from './label-placement';

export interface FigureSize {
  readonly width: number;
  readonly height: number;
}
/** The sizes offered: two 16:9 slides and a square. */
export const FIGURE_SIZES: readonly FigureSize[] = [
  { width: 1920, height: 1080 },
  { width: 1280, height: 720 },
  { width: 1080, height: 1080 },
];

/**
 * The PNG's background: transparent, white, or transparent for a dark slide (a dark Beamer theme), where the
 * lines and labels are made light.
 */
export type FigureBackground = 'transparent' | 'white' | 'dark';
export const FIGURE_BACKGROUNDS: readonly FigureBackground[] = ['transparent', 'white', 'dark'];

/**
 * For a dark slide: each pixel's lightness turned over, its hue kept (a black arrow or label turns white, a dark red
 * one light red; the labels' white halo turns dark). A canvas filter, applied once to the whole figure.
 */
export const DARK_SLIDE_FILTER = 'invert(1) hue-rotate(180deg)';

const STATE_NAME_MAX = 100;
const clean = (s: string) => s.replace(/[^A-Za-z0-9,._-]+/g, '-');

/**
 * A file name after the page and its state: `euler_conv-XYZ_euler-0,90,0_1920x1080.png` (letters,
 * digits, `-`, `_`, `,`, `.` only; the state's part cut at STATE_NAME_MAX characters).
 */
export function figureFileName(pageId: string, params: URLSearchParams, suffix: string, ext: string): string {
  let state = clean([...params].map(([name, value]) => `${name}-${value}`).join('_'));
  if (state.length > STATE_NAME_MAX) state = state.slice(0, STATE_NAME_MAX).replace(/[-_,.]+$/, '');
  const name = [clean(pageId), state, clean(suffix)]
    .filter((part) => part !== '')
    .join('_')
    .replace(/^[-_,.]+/, '');
  return `${name || 'figure'}.${ext}`;
}

/**
 * The PNG's file name: the page, its state, the size and the background (`…_1920x1080_white.png`), so that two
 * backgrounds of one figure never overwrite each other.
 */
export function figurePngName(
  pageId: string,
  params: URLSearchParams,
  size: FigureSize,
  background: FigureBackground,
  withFormula: boolean,
): string {
  const suffix = `${size.width}x${size.height}_${background}${withFormula ? '_formula' : ''}`;
  return figureFileName(pageId, params, suffix, 'png');
}

/**
 * The export camera's vertical field of view: the same as the view's when the image is as wide or
 * wider (more is seen at the sides), larger when it is narrower, so that what was in view across
 * stays in view (a square from a 16:9 view).
 */
export function exportFovDeg(fovDeg: number, viewAspect: number, imageAspect: number): number {
  if (imageAspect >= viewAspect) return fovDeg;
  const tanHalf = Math.tan((fovDeg * Math.PI) / 360) * (viewAspect / imageAspect);
  return (Math.atan(tanHalf) * 360) / Math.PI;
}

/** Normalized device coordinates ([−1, 1]², y up) to image pixels (from the top-left corner, y down). */
export function ndcToImage(ndc: readonly [number, number], width: number, height: number): [number, number] {
  return [((ndc[0] + 1) / 2) * width, ((1 - ndc[1]) / 2) * height];
}

/**
 * How much larger the scene is drawn in the image than on screen: labels grow with it, so they keep their size next to
 * the objects.
 */
export function labelScale(viewHeightPx: number, fovDeg: number, imageHeightPx: number, imageFovDeg: number): number {
  const perUnit = (height: number, fov: number) => height / Math.tan((fov * Math.PI) / 360);
  return perUnit(imageHeightPx, imageFovDeg) / perUnit(viewHeightPx, fovDeg);
}

export interface NamedFormula {
  /** Its card's heading (numbered when a card has several). */
  readonly name: string;
  readonly tex: string;
}

/** KaTeX's `\\textcolor{#b2186b}` is xcolor's `\\textcolor[HTML]{b2186b}`. */
const latexColors = (tex: string) => tex.replace(/\\(textcolor|color)\{#([0-9a-fA-F]{6})\}/g, '\\$1[HTML]{$2}');

/** The formulas as a `.tex` snippet for Beamer or LaTeX: a comment naming each, then `\[ … \]`. */
export function texSnippet(title: string, url: string, formulas: readonly NamedFormula[]): string {
  const comment = (text: string) => `% ${text.replace(/\s+/g, ' ').trim()}`;
  const usesColor = formulas.some((f) => /\\(text)?color\b/.test(f.tex));
  return [
    comment(title),
    comment(url),
    comment(`\\usepackage{amsmath}${usesColor ? ' \\usepackage{xcolor}' : ''}`),
    '',
    ...formulas.flatMap((f) => [comment(f.name), `\\[ ${latexColors(f.tex)} \\]`, '']),
  ].join('\n');
}

/** A label as it looks on screen, where it goes in the image. */
export interface FigureLabel {
  readonly lines: readonly string[];
  /**
   * The label's anchor in image pixels, and which point of its box sits there (CSS2DObject.center: 0.5, 0.5 is the
   * middle).
   */
  readonly at: readonly [number, number];
  readonly center: readonly [number, number];
  readonly style: LabelStyle;
}

export interface LabelStyle {
  readonly font: { readonly style: string; readonly weight: string; readonly sizePx: number; readonly family: string };
  readonly color: string;
  /** The box behind the text (the white halo), or null when transparent. */
  readonly background: string | null;
  readonly paddingPx: readonly [number, number];
  readonly radiusPx: number;
  readonly align: 'left' | 'center';
}

/** A label's look from its element's computed style. */
export function labelStyle(el: HTMLElement): LabelStyle {
  const s = getComputedStyle(el);
  const bg = s.backgroundColor;
  return {
    font: { style: s.fontStyle, weight: s.fontWeight, sizePx: parseFloat(s.fontSize) || 14, family: s.fontFamily },
    color: s.color,
    background: bg === 'transparent' || /rgba\(.*,\s*0\)$/.test(bg) ? null : bg,
    paddingPx: [parseFloat(s.paddingLeft) || 0, parseFloat(s.paddingTop) || 0],
    radiusPx: parseFloat(s.borderTopLeftRadius) || 0,
    align: s.textAlign === 'center' ? 'center' : 'left',
  };
}

/** A label's size in the image, `scale` times its size on screen (sets `g`'s font to the label's). */
function measureLabel(g: CanvasRenderingContext2D, { lines, style }: FigureLabel, scale: number) {
  const size = style.font.sizePx * scale;
  g.font = `${style.font.style} ${style.font.weight} ${size}px ${style.font.family}`;
  const lineHeight = size * 1.15;
  const textWidth = Math.max(...lines.map((line) => g.measureText(line).width));
  const [padX, padY] = [style.paddingPx[0] * scale, style.paddingPx[1] * scale];
  return { lineHeight, padX, padY, width: textWidth + 2 * padX, height: lines.length * lineHeight + 2 * padY };
}

/**
 * A caption's words in lines no wider than `maxWidthPx` in the image, as the browser wraps it on screen (a word
 * longer than the width keeps a line of its own).
 */
export function wrappedLines(
  g: CanvasRenderingContext2D,
  text: string,
  style: LabelStyle,
  scale: number,
  maxWidthPx: number,
): string[] {
  g.font = `${style.font.style} ${style.font.weight} ${style.font.sizePx * scale}px ${style.font.family}`;
  const lines: string[] = [];
  for (const word of text.split(/\s+/).filter((w) => w !== '')) {
    const last = lines.at(-1);
    if (last !== undefined && g.measureText(`${last} ${word}`).width <= maxWidthPx)
      lines[lines.length - 1] = `${last} ${word}`;
    else lines.push(word);
  }
  return lines;
}

/** A label's box of this size, its `center` point on its anchor. */
const anchoredBox = ({ at, center }: FigureLabel, { width, height }: { width: number; height: number }): Box => ({
  x: at[0] - center[0] * width,
  y: at[1] - center[1] * height,
  width,
  height,
});

/** Each label's box in the image at its anchor, `scale` times its size on screen: what placeLabels moves. */
export function labelBoxes(g: CanvasRenderingContext2D, labels: readonly FigureLabel[], scale: number): Box[] {
  return labels.map((label) => anchoredBox(label, measureLabel(g, label, scale)));
}

/**
 * Draws labels onto an image, `scale` times their size on screen, each over its box as on screen, moved by its offset
 * (placeLabels': none by default).
 */
export function drawLabels(
  g: CanvasRenderingContext2D,
  labels: readonly FigureLabel[],
  scale: number,
  offsets: readonly Offset[] = [],
): void {
  labels.forEach((label, i) => {
    const { style, lines } = label;
    const size = measureLabel(g, label, scale);
    const { lineHeight, padX, padY } = size;
    const {
      x: left,
      y: top,
      width: boxWidth,
      height: boxHeight,
    } = moved(anchoredBox(label, size), offsets[i] ?? [0, 0]);
    g.textBaseline = 'middle';
    if (style.background) {
      g.fillStyle = style.background;
      g.beginPath();
      g.roundRect(left, top, boxWidth, boxHeight, style.radiusPx * scale);
      g.fill();
    } else {
      // no box: a white halo keeps the text legible over the scene
      g.strokeStyle = 'rgba(255, 255, 255, 0.9)';
      g.lineWidth = 3 * scale;
      g.lineJoin = 'round';
    }
    g.fillStyle = style.color;
    g.textAlign = style.align;
    lines.forEach((line, k) => {
      const x = style.align === 'center' ? left + boxWidth / 2 : left + padX;
      const y = top + padY + (k + 0.5) * lineHeight;
      if (!style.background) g.strokeText(line, x, y);
      g.fillText(line, x, y);
    });
  });
}
