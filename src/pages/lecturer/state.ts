/**
 * The lecturer page's state: the embed builder's choices (which page, its language, full or compact,
 * the iframe's size), in the URL. Also the pure pieces the page writes: links, iframe code, the host sample.
 */
import { LANGS, type Lang } from '../../i18n';
import { DISPLAYS, type Display, type Parsed } from '../../ui/page';
import { ParamReader } from '../../ui/url';
import { escapeAttribute } from '../../ui/embed';
import { registry } from '../../catalog';
import type { PageId, Slide } from './slides';

/** The pages the slide map and the embed builder link to: the lecture's, in its order (from the page registry). */
export const PAGE_IDS: readonly PageId[] = registry.lectureIds;

export interface State {
  readonly page: PageId;
  /** The embed's language; null: the lecturer page's own. */
  readonly embedLang: Lang | null;
  readonly compact: boolean;
  /** The embed's display (`edisplay=projector`: its `display=projector`, for a washed-out projector). */
  readonly embedDisplay: Display;
  readonly widthPx: number;
  readonly heightPx: number;
}

/** The 16:9 sizes of a slide (a projector's 720p, the compact layout's 1024, a small box). */
export const SIZE_PRESETS: readonly (readonly [number, number])[] = [
  [1280, 720],
  [1024, 576],
  [640, 360],
];
export const WIDTH_RANGE_PX = [240, 3840] as const;
export const HEIGHT_RANGE_PX = [135, 2160] as const;

export const DEFAULT_STATE: State = {
  page: 'euler',
  embedLang: null,
  compact: true,
  embedDisplay: 'normal',
  widthPx: 1024,
  heightPx: 576,
};

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const page = read.oneOf('page', PAGE_IDS, DEFAULT_STATE.page);
  const embedLang = params.get('elang') === null ? null : read.oneOf<Lang | 'page'>('elang', LANGS, 'page');
  const compact = read.flag('compact', DEFAULT_STATE.compact);
  const embedDisplay = read.oneOf('edisplay', DISPLAYS, DEFAULT_STATE.embedDisplay);
  const [widthPx] = read.numbers('w', 1, [DEFAULT_STATE.widthPx], WIDTH_RANGE_PX[0], WIDTH_RANGE_PX[1]);
  const [heightPx] = read.numbers('h', 1, [DEFAULT_STATE.heightPx], HEIGHT_RANGE_PX[0], HEIGHT_RANGE_PX[1]);
  return {
    state: {
      page,
      embedLang: embedLang === 'page' ? null : embedLang,
      compact,
      embedDisplay,
      widthPx: Math.round(widthPx!),
      heightPx: Math.round(heightPx!),
    },
    ignored: read.ignored,
  };
}

export function serialize(state: State): URLSearchParams {
  const p = new URLSearchParams();
  p.set('page', state.page);
  if (state.embedLang) p.set('elang', state.embedLang);
  p.set('compact', state.compact ? '1' : '0');
  if (state.embedDisplay !== 'normal') p.set('edisplay', state.embedDisplay);
  p.set('w', String(state.widthPx));
  p.set('h', String(state.heightPx));
  return p;
}

export interface Derived {
  /** The preset the size is, or -1 (free values). */
  readonly preset: number;
}

export function derive(state: State): Derived {
  return { preset: SIZE_PRESETS.findIndex(([w, h]) => w === state.widthPx && h === state.heightPx) };
}

/** A slide's state as the page's URL parameters. */
export function slideParams(slide: Slide): URLSearchParams {
  return new URLSearchParams(Object.entries(slide.query ?? {}));
}

/** What the postMessage demo sends: a whole state, a partial one (conv alone), and a value the page cannot use. */
export const DEMO_MESSAGES = {
  good: { type: 'rotations:set-state', state: { conv: 'XYZ', euler: [5, 90, 15] } },
  partial: { type: 'rotations:set-state', state: { conv: 'ZXZ' } },
  bad: { type: 'rotations:set-state', state: { euler: [1, 2], conv: 'XYZ' } },
} as const;

/** The host page a lecturer writes: it drives the embed and logs what comes back. */
export function hostSample(src: string): string {
  return [
    `<iframe id="demo" src="${escapeAttribute(src)}" title="Euler" width="1024" height="576" style="border:0"></iframe>`,
    '<script>',
    "  const frame = document.getElementById('demo');",
    "  frame.addEventListener('load', () => frame.contentWindow.postMessage(",
    "    { type: 'rotations:set-state', state: { conv: 'XYZ', euler: [5, 90, 15] } }, '*'));",
    "  window.addEventListener('message', (event) => {",
    '    if (event.source !== frame.contentWindow) return;',
    '    const m = event.data;',
    "    if (m.type === 'rotations:state') console.log(m.page, m.state);",
    "    if (m.type === 'rotations:resize' && m.height > 0) frame.height = m.height; // never 0: a hidden slide",
    "    if (m.type === 'rotations:error') console.warn(m.ignored);",
    '  });',
    '</script>',
  ].join('\n');
}

/** A message received, as one line of text for the log (never HTML), cut to a readable length. */
export function messageLine(data: unknown): string | null {
  if (typeof data !== 'object' || data === null) return null;
  const type = (data as { type?: unknown }).type;
  if (typeof type !== 'string' || !type.startsWith('rotations:')) return null;
  const text = `${type} ${JSON.stringify({ ...data, type: undefined })}`; // the type once, in front
  return text.length > 400 ? `${text.slice(0, 399)}…` : text;
}
