/**
 * The one way through a page: input → setState(next) → derive(state) (pure) → view, readouts, URL.
 * Also the site frame (header, language switch, embed code, footer), `?embed=1`, `?lang=`, URL state,
 * notices for ignored parameters, and the postMessage protocol of DESIGN.md.
 */
import {
  detectLang,
  LANGS,
  translator,
  type AngleUnit,
  type Lang,
  type MessageKey,
  type PageCatalog,
  type Translate,
} from '../i18n';
import { h } from './dom';
import { urlNumber, urlNumbers } from './url';
import { ANGLE_UNITS, siteFooter, siteHeader, switchLinks, type PageNeighbours, type SwitchLinks } from './site-frame';
import { ignoredNotices, radiansNotices } from './notices';
import { formats, type Formats } from './format';
import { focusCard } from './focus';
import { formulasSettled, SETTLE_MS } from './formula';
import { keepReadingPlace } from './reading-place';
import type { Card, PageCards } from './card';
import { browserHooks, scheduleCards, whenIdle, type ScheduleHooks } from './card-schedule';
import { DISPLAYS, rememberedDisplay, shownDisplay, type Display } from './display';
import { forwardDeckKeys } from './deck-keys';
import { afterViewDrag } from './view-drag';
import { keepSiteOffline } from './offline';

export type { PageNeighbours } from './site-frame';
import './styles.css';

export interface PageMeta {
  readonly id: string;
  readonly title: MessageKey;
  readonly goal: MessageKey;
  readonly section: MessageKey;
}

/** Why a parameter was not used: a message, said in the page's language on the page and in English to a host. */
export interface Reason {
  readonly key: MessageKey;
  readonly vars?: Readonly<Record<string, string | number>>;
}

export interface Ignored {
  readonly name: string;
  readonly reason: Reason;
}

export interface Parsed<S> {
  readonly state: S;
  readonly ignored: readonly Ignored[];
}

export interface PageContext<S> {
  readonly t: Translate;
  readonly lang: Lang;
  readonly embed: boolean;
  /** How the reader wants angles shown (`?units=rad`); URLs and states always hold degrees. */
  readonly angleUnit: AngleUnit;
  /** Numbers as this reader reads them, digits by role (src/i18n/precision.ts). */
  readonly format: Formats;
  /** The demo's container: everything the page shows goes in here. */
  readonly demo: HTMLElement;
  readonly getState: () => S;
  readonly setState: (next: S) => void;
}

/**
 * What runPage calls after every change: every card's update, in layout order (those off screen in idle time, each
 * given the state it last showed as `previous`: src/ui/card-schedule.ts).
 */
export interface PageView<S, D> {
  update(state: S, derived: D): void;
}

export interface PageDefinition<S, D> {
  readonly meta: PageMeta;
  /** The page's own strings (its messages.ts); the shared ones come with every page. */
  readonly messages: PageCatalog;
  /** Validating, with defaults; every unusable parameter is reported, never thrown. */
  readonly parse: (params: URLSearchParams) => Parsed<S>;
  /** The page's own parameters (degrees in URLs), without lang and embed. */
  readonly serialize: (state: S) => URLSearchParams;
  readonly derive: (state: S) => D;
  /** The page's cards, built once; runPage lays them out in the demo and updates each after every change. */
  readonly cards: (ctx: PageContext<S>) => PageCards<S, D>;
  /**
   * How a `set-state` message that names only some parameters changes the state, as the page's own
   * controls would (e.g. `conv` alone keeps the orientation, as the select does). `next` is the
   * current state with the named parameters parsed in. Default: `next`.
   */
  readonly applyNamed?: (current: S, next: S, named: ReadonlySet<string>) => S;
  /** false: the page shows no angle in the reader's unit (the exercises are in degrees): no °/rad switch. */
  readonly angleUnits?: boolean;
  /**
   * The URL parameters that are angles (in degrees, as every URL angle): with `?units=rad`, one that looks like radians
   * is asked about.
   */
  readonly angleParams?: readonly string[];
  /**
   * false: a page without a 3D view (the exercises), whose compact embed is its main card reflowing
   * to the host's width; by default the compact 1024-px layout (view beside controls) is zoomed down.
   */
  readonly compactZoom?: boolean;
}

/** URL parameters that remember which names the page asked for: any other one is unknown to it. */
class AskedParams extends URLSearchParams {
  readonly asked = new Set<string>();
  override get(name: string): string | null {
    this.asked.add(name);
    return super.get(name);
  }
}

/**
 * Parses, and reports every parameter the page does not know as ignored too (a typo says so). Also for links into a
 * page (tests).
 */
export function parseReportingUnknown<S>(
  parse: (params: URLSearchParams) => Parsed<S>,
  params: URLSearchParams,
): Parsed<S> {
  const asked = new AskedParams(params);
  const parsed = parse(asked);
  const names = [...asked.keys()];
  const unknown = [...new Set(names)]
    .filter((name) => !asked.asked.has(name))
    .map((name) => ({ name, reason: { key: 'reason.unknown' } as const }));
  // URLSearchParams.get takes the first of a repeated name: say so rather than drop the others silently
  const repeated = [...new Set(names.filter((name, i) => asked.asked.has(name) && names.indexOf(name) !== i))].map(
    (name) => ({
      name,
      reason: { key: 'reason.repeated', vars: { count: names.filter((n) => n === name).length } } as const,
    }),
  );
  const extra = [...unknown, ...repeated];
  return extra.length === 0 ? parsed : { state: parsed.state, ignored: [...parsed.ignored, ...extra] };
}

/**
 * A `set-state` message's own parameters (URL texts) applied to the current state: parsed over the current URL, what
 * does not parse keeps its current value, and the page's applyNamed takes what was accepted (null: nothing was).
 * Only parameters the host named are reported: the current URL may hold inputs the message makes unused
 * (another mode's), which the host never sent.
 */
export function stateFromMessage<S>(
  page: Pick<PageDefinition<S, unknown>, 'parse' | 'serialize' | 'applyNamed'>,
  current: S,
  own: readonly (readonly [string, string])[],
): { state: S | null; ignored: readonly Ignored[] } {
  const sent = new Set(own.map(([name]) => name));
  const url = page.serialize(current);
  const params = new URLSearchParams(url);
  for (const [name, value] of own) params.set(name, value);
  let next = parseReportingUnknown(page.parse, params);
  const ignored = next.ignored.filter(({ name }) => sent.has(name));
  if (ignored.length > 0) {
    for (const { name } of ignored) {
      const kept = url.get(name);
      if (kept === null) params.delete(name);
      else params.set(name, kept);
    }
    next = page.parse(params);
  }
  const accepted = new Set([...sent].filter((name) => !ignored.some((i) => i.name === name)));
  return {
    state: accepted.size === 0 ? null : page.applyNamed ? page.applyNamed(current, next.state, accepted) : next.state,
    ignored,
  };
}

/** The site's own parameters: known values, or a notice (`?lang=de` is English, and says so). */
function siteParamsIgnored(params: URLSearchParams): Ignored[] {
  const allowed: Record<string, readonly string[]> = {
    lang: LANGS,
    embed: ['0', '1'],
    units: ANGLE_UNITS,
    panels: ['all', 'compact'],
    display: DISPLAYS,
  };
  return SITE_PARAMS.filter((name) => name in allowed).flatMap((name) => {
    const value = params.get(name);
    return value === null || allowed[name]!.includes(value)
      ? []
      : [{ name, reason: { key: 'reason.oneOf', vars: { allowed: allowed[name]!.join(', ') } } as const }];
  });
}

/** What a host is told: the reasons in English, whatever the page's language. */
const forHost = (ignored: readonly Ignored[], english: Translate) =>
  ignored.map(({ name, reason }) => ({ name, reason: english(reason.key, reason.vars) }));

/**
 * Finite numbers, or non-empty arrays of them at any depth, flattened in order: a matrix's rows one after the other.
 */
function flatNumbers(value: readonly unknown[]): number[] | null {
  const flat: number[] = [];
  for (const x of value) {
    if (typeof x === 'number' && Number.isFinite(x)) flat.push(x);
    else if (Array.isArray(x) && x.length > 0) {
      const inner = flatNumbers(x);
      if (inner === null) return null;
      flat.push(...inner);
    } else return null;
  }
  return flat;
}

/**
 * A `set-state` message's values as URL parameter texts: strings, finite numbers, booleans (1/0),
 * arrays of finite numbers (`[5, 90, 15]` is `5,90,15`), and nested ones as a JS author writes a matrix
 * (`[[1, 2, 0], [0, 0.5, 0], [0, 0, 1]]`, row by row); anything else is reported. Numbers are written
 * as the URL writes them, every digit kept.
 */
export function messageParams(state: Readonly<Record<string, unknown>>): {
  params: [string, string][];
  ignored: Ignored[];
} {
  const params: [string, string][] = [];
  const ignored: Ignored[] = [];
  for (const [name, value] of Object.entries(state)) {
    if (typeof value === 'string') params.push([name, value]);
    else if (typeof value === 'number' && Number.isFinite(value)) params.push([name, urlNumber(value)]);
    else if (typeof value === 'boolean') params.push([name, value ? '1' : '0']);
    else {
      const numbers = Array.isArray(value) && value.length > 0 ? flatNumbers(value) : null;
      if (numbers) params.push([name, urlNumbers(numbers)]);
      else ignored.push({ name, reason: { key: 'reason.messageValue' } });
    }
  }
  return { params, ignored };
}

/** `focus` names a card: checked against the page's cards once they are laid out (runPage). */
const SITE_PARAMS = ['lang', 'embed', 'units', 'panels', 'display', 'focus'];

/** `?display=projector`: larger type, heavier lines, the 3D view taking most of the window (a lecture hall). */
export { DISPLAYS, type Display } from './display';

/** How a page is shown, besides its state: the site's own URL parameters. */
export interface Presentation {
  readonly lang: Lang;
  readonly embed: boolean;
  readonly angleUnit: AngleUnit;
  /** `?panels=compact`: the 3D view and the main controls only (cards marked `secondary` hidden), for a slide. */
  readonly compact: boolean;
  /** `?display=`: 'normal' unless asked (a header switch remembers the reader's choice). */
  readonly display: Display;
  /** The URL named the display: the links keep it, even `normal`, so a reload shows it over a remembered one. */
  readonly displayAsked?: boolean;
  /** `?focus=<card id>`: the card a link is about (scrolled into view, marked, kept in a compact embed). */
  readonly focus: string | null;
}
const URL_THROTTLE_MS = 150;
const COMPACT_WIDTH_PX = 1024;
/** Below this width a compact embed stacks (styles.css, the same width) rather than zooming to an unreadable size. */
const COMPACT_STACK_PX = 560;

/** The page's URL for a state: its own parameters, then lang (and units, embed when not the default). */
export function stateUrl(base: string, params: URLSearchParams, p: Presentation): string {
  const all = new URLSearchParams(params);
  all.set('lang', p.lang);
  if (p.angleUnit === 'rad') all.set('units', 'rad');
  if (p.embed) all.set('embed', '1');
  if (p.compact) all.set('panels', 'compact');
  if (p.display !== 'normal' || p.displayAsked === true) all.set('display', p.display);
  if (p.focus !== null) all.set('focus', p.focus);
  return `${base}?${all.toString().replace(/%2C/gi, ',').replace(/%3B/gi, ';')}`; // , and ; need no escaping in a query: readable URLs
}

/**
 * The cards in the demo: the stage, then the panels in a `.panels` column (without a stage, the cards
 * themselves); each marked with its id. Their updates run in layout order.
 */
export function layOut<S, D>(
  demo: HTMLElement,
  cards: PageCards<S, D>,
  o: { focus?: string | null; wholeAtFirst?: boolean; hooks?: ScheduleHooks } = {},
): PageView<S, D> {
  const all: Card<S, D>[] = [...(cards.stage ? [cards.stage] : []), ...cards.panels];
  // a group's parts are cards too (a link may focus one): one id space for the page
  const withParts = (card: Card<S, D>): Card<S, D>[] => [card, ...(card.parts ?? []).flatMap(withParts)];
  const marked = all.flatMap(withParts);
  const ids = marked.map((card) => card.id);
  const repeated = ids.find((id, i) => ids.indexOf(id) !== i);
  if (repeated !== undefined) throw new Error(`Two cards have the id "${repeated}"`);
  if (cards.stage && cards.stage.id !== 'stage')
    throw new Error(`The stage card's id is "stage", not "${cards.stage.id}"`);
  for (const card of marked) card.el.dataset.card = card.id;
  const panels = cards.panels.map((card) => card.el);
  if (cards.stage) demo.append(cards.stage.el, h('div', { class: 'panels' }, ...panels));
  else demo.append(...panels);
  // issue 24, item 2: the cards off screen follow in idle time (card-schedule.ts); the one a link is about at once.
  // A link's focus opens the page scrolled to its card: at that first show every card is updated at once, so that
  // the cards (and their formulas) above it have their height when the window goes there. So does `wholeAtFirst`.
  let opening = o.focus != null || o.wholeAtFirst === true;
  const schedule = scheduleCards(all, o.hooks ?? browserHooks(), {
    eager: (card) => opening || (o.focus != null && withParts(card).some((c) => c.id === o.focus)),
    // the first update, card by card in the trace `npm run bench` splits the first frame by
    firstUpdate: (card, run) => measured(`card:${card.id}`, run),
  });
  return {
    update: (state, derived) => {
      schedule.show(state, derived);
      opening = false;
    },
  };
}

/** What runPage needs from above the framework (src/pages/run.ts reads it from the catalog). */
export interface RunOptions {
  /** The lecture's previous and next pages, linked under the header. */
  readonly neighbours?: PageNeighbours;
}

/** The site's own parameters read: language, embed, angle unit, compact panels. */
function readPresentation(params: URLSearchParams): Presentation {
  const embed = params.get('embed') === '1';
  const display = shownDisplay(params.get('display'), embed ? null : rememberedDisplay(), embed);
  return {
    lang: detectLang(params.get('lang'), navigator.languages ?? [navigator.language]),
    embed,
    angleUnit: params.get('units') === 'rad' ? 'rad' : 'deg',
    compact: params.get('panels') === 'compact',
    display,
    displayAsked: params.get('display') === display,
    focus: params.get('focus'),
  };
}

/** The page's own parameters: all but the site's. */
const ownParams = (params: URLSearchParams) =>
  new URLSearchParams([...params].filter(([name]) => !SITE_PARAMS.includes(name)));

/** The document's language, title and classes; a compact slide's zoom, following the window's width. */
function dressDocument(title: string, shown: Presentation, zoomed: boolean): void {
  document.documentElement.lang = shown.lang;
  document.title = title;
  document.body.classList.toggle('embed', shown.embed);
  document.body.classList.toggle('compact', shown.compact);
  document.body.classList.toggle('projector', shown.display === 'projector');
  if (!shown.compact || !zoomed) return;
  // a slide smaller than 1024 px wide shows the 1024 layout zoomed down (its width is the host's, not ours);
  // a narrow column or a phone (below COMPACT_STACK_PX) gets the view above its controls at full size instead
  const zoom = () => {
    const root = document.documentElement.style;
    root.zoom = window.innerWidth < COMPACT_STACK_PX ? '' : String(Math.min(1, window.innerWidth / COMPACT_WIDTH_PX));
    // the frame's height in the zoomed layout's pixels (100vh is not zoomed): the compact view fills it (styles.css)
    root.setProperty('--compact-zoom', root.zoom || '1');
  };
  zoom();
  window.addEventListener('resize', zoom);
}

/**
 * History: a discrete change (a select, a checkbox or radio, a committed text field, a button in the
 * demo) makes an entry of its own, so that Back undoes it; a slider's input, a drag, an animation or a
 * host's set-state follow in the current entry. A state set while such an event is being dispatched is discrete.
 * In an iframe, the host's Back button is the host's: the embedded page never adds entries to it.
 */
function discreteChanges(demo: HTMLElement, inIframe: boolean): () => boolean {
  let discreteEvent: Event | null = null;
  const discrete = (event: Event) => {
    const target = event.target as Element | null;
    const isRange = target instanceof HTMLInputElement && target.type === 'range';
    if (event.type === 'change' ? !isRange : target?.closest('button') !== null) discreteEvent = event;
  };
  demo.addEventListener('change', discrete, true);
  demo.addEventListener('click', discrete, true);
  return () => !inIframe && discreteEvent !== null && discreteEvent.eventPhase !== Event.NONE;
}

interface UrlWriterOptions {
  readonly base: string;
  readonly shown: Presentation;
  readonly links: SwitchLinks;
  readonly pageId: string;
  readonly inIframe: boolean;
  readonly params: () => URLSearchParams;
}

/**
 * Writes the state into the URL: `push` a history entry of its own (a discrete change), `replace` the current one
 * following the state (a drag), `none` the links only; and tells a host the state.
 */
function urlWriter(o: UrlWriterOptions): (entry?: 'push' | 'replace' | 'none') => void {
  return (entry = 'replace') => {
    const params = o.params();
    const href = stateUrl(o.base, params, o.shown);
    if (entry === 'replace') history.replaceState(null, '', href);
    else if (entry === 'push' && href !== window.location.href) history.pushState(null, '', href);
    for (const link of o.links.languageLinks)
      link.href = stateUrl(o.base, params, { ...o.shown, lang: link.hreflang as Lang });
    for (const link of o.links.unitLinks)
      link.href = stateUrl(o.base, params, { ...o.shown, angleUnit: link.dataset.unit as AngleUnit });
    for (const link of o.links.displayLinks) {
      const display = link.dataset.display as Display;
      link.href = stateUrl(o.base, params, { ...o.shown, display, displayAsked: true });
    }
    if (o.inIframe)
      window.parent.postMessage({ type: 'rotations:state', page: o.pageId, state: Object.fromEntries(params) }, '*');
  };
}

/**
 * A lecturer's slide may set the state: the message carries URL parameters, parsed like a URL;
 * what does not parse keeps its current value (bad input never resets the state) and is answered.
 */
function answerHosts<S>(
  page: Pick<PageDefinition<S, unknown>, 'meta' | 'parse' | 'serialize' | 'applyNamed'>,
  english: Translate,
  ctx: PageContext<S>,
): void {
  window.addEventListener('message', (event: MessageEvent<unknown>) => {
    const data = event.data as { type?: unknown; state?: unknown } | null;
    if (!data || data.type !== 'rotations:set-state') return;
    const reply = (ignored: readonly Ignored[]) => {
      if (ignored.length > 0)
        event.source?.postMessage(
          { type: 'rotations:error', page: page.meta.id, ignored: forHost(ignored, english) },
          { targetOrigin: '*' },
        );
    };
    if (typeof data.state !== 'object' || data.state === null || Array.isArray(data.state))
      return reply([{ name: 'state', reason: { key: 'reason.messageState' } }]);
    const { params: named, ignored: badValues } = messageParams(data.state as Record<string, unknown>);
    const siteOnly = named
      .filter(([name]) => SITE_PARAMS.includes(name))
      .map(([name]) => ({ name, reason: { key: 'reason.siteOnly' } as const }));
    const own = named.filter(([name]) => !SITE_PARAMS.includes(name));
    const next = stateFromMessage(page, ctx.getState(), own);
    if (next.state !== null) ctx.setState(next.state);
    reply([...badValues, ...siteOnly, ...next.ignored]);
  });
}

/**
 * The content's own height, to the host, both ways: the document's scrollHeight never goes below the iframe's.
 * A hidden frame (a deck's slide far from the current one is display: none) lays out at zero width or height: it
 * says nothing, or a host sizing the iframe from it would lay the slide out at 0 (issue 23, item 2).
 * A whole page (`sizedByHost`) says its first height once its formulas are typeset, so that a host following it
 * does not grow the frame three times in the first second.
 */
async function reportResize(pageId: string, shown: Presentation): Promise<void> {
  if (sizedByHost(shown)) await formulasSettled(SETTLE_MS);
  let lastHeight = 0;
  new ResizeObserver(() => {
    // rounded up, but not for a layout unit's rounding (1/64 px): a compact embed is exactly its frame's height
    const height = Math.ceil(document.body.getBoundingClientRect().height - 1 / 64);
    const shown = window.innerWidth > 0 && window.innerHeight > 0 && height > 0;
    if (shown && height !== lastHeight)
      window.parent.postMessage({ type: 'rotations:resize', page: pageId, height: (lastHeight = height) }, '*');
  }).observe(document.body);
}

/** The page's frame and notices around its demo, in the document's order. */
function buildDocument<S>(
  page: Pick<PageDefinition<S, unknown>, 'meta' | 'parse' | 'serialize' | 'angleUnits' | 'angleParams'>,
  o: { t: Translate; shown: Presentation; neighbours: PageNeighbours | undefined; base: string; url: URL },
  demo: HTMLElement,
  getState: () => S,
): { links: SwitchLinks; own: URLSearchParams; parsed: Parsed<S>; notices: HTMLElement } {
  const { t, shown, base } = o;
  const own = ownParams(o.url.searchParams);
  const parsed = parseReportingUnknown(page.parse, own);
  const notices = h('div', { class: 'notices', role: 'status', 'aria-live': 'polite' });
  const links = switchLinks(t, shown.lang, shown.angleUnit, shown.display);
  const angleUnits = page.angleUnits !== false;
  if (!shown.embed) {
    const { meta } = page;
    document.body.append(...siteHeader({ ...shown, meta, t, angleUnits, links, neighbours: o.neighbours }));
  }
  document.body.append(notices, demo);
  if (!shown.embed) {
    const params = () => page.serialize(getState());
    const footer = siteFooter({
      meta: page.meta,
      t,
      angleUnits,
      params,
      url: () => stateUrl(base, params(), shown),
      embedUrl: (compact) => stateUrl(base, params(), { ...shown, embed: true, compact }),
      demoHeight: () => demo.scrollHeight,
    });
    document.body.append(footer);
  }
  notices.append(...ignoredNotices([...siteParamsIgnored(o.url.searchParams), ...parsed.ignored], t));
  if (shown.angleUnit === 'rad') {
    const angleParams = page.angleParams ?? [];
    const { lang } = shown;
    notices.append(
      ...radiansNotices({ t, lang, base, all: o.url.searchParams, own, ignored: parsed.ignored, angleParams }),
    );
  }
  return { links, own, parsed, notices };
}

/** Runs `work` inside a user-timing measure named `name` (read from the trace by `npm run bench`). */
function measured<T>(name: string, work: () => T): T {
  const start = performance.now();
  try {
    return work();
  } finally {
    performance.measure(name, { start });
  }
}

/**
 * `loading` on the demo until the first idle moment: the cards off screen skip their layout for the first frame
 * (styles.css). Not when the page opens scrolled: a link's focus, a reload or Back (the browser restores the scroll)
 * put the window where the cards' true heights matter.
 */
function skipsOffScreenLayout(shown: Presentation): boolean {
  return shown.focus === null && !sizedByHost(shown) && !opensScrolled();
}

/** A reload or Back: the browser restores the scroll, and keepReadingPlace the card the reader was at. */
function opensScrolled(): boolean {
  const navigation = performance.getEntriesByType?.('navigation')[0] as PerformanceNavigationTiming | undefined;
  return navigation !== undefined && navigation.type !== 'navigate';
}

/**
 * A whole page embedded: its host may size the iframe by `rotations:resize`, whose first height must be the page's
 * own, not one counting cards off screen at their placeholder height or before their first update. (A compact embed
 * is its frame's height whatever its cards hold.)
 */
function sizedByHost(shown: Presentation): boolean {
  return shown.embed && !shown.compact;
}

export function runPage<S, D>(page: PageDefinition<S, D>, options: RunOptions = {}): void {
  performance.mark('page:run'); // the page's modules are evaluated: what comes before is loading them
  const url = new URL(window.location.href);
  // writable: a focus that names no card is dropped from the links once the cards are laid out
  const shown: { -readonly [K in keyof Presentation]: Presentation[K] } = readPresentation(url.searchParams);
  const { lang, embed, angleUnit } = shown;
  const t = translator(lang, page.messages);
  const english = translator('en', page.messages); // what a host is told
  dressDocument(`${t(page.meta.title)} — ${t('site.title')}`, shown, page.compactZoom !== false);
  const base = url.href.split(/[?#]/)[0]!; // not origin + path: a file:// page's origin is "null"
  const demo = h('main', { class: skipsOffScreenLayout(shown) ? 'demo loading' : 'demo', id: 'demo', tabindex: -1 });
  const { links, parsed, notices } = buildDocument(
    page,
    { t, shown, neighbours: options.neighbours, base, url },
    demo,
    () => state,
  );
  let state: S = parsed.state;

  const inIframe = window.parent !== window;
  let urlTimer: number | undefined;
  const write = urlWriter({ base, shown, links, pageId: page.meta.id, inIframe, params: () => page.serialize(state) });
  const writeUrl = (entry?: 'push' | 'replace' | 'none') => {
    urlTimer = undefined;
    write(entry);
  };
  const isDiscrete = discreteChanges(demo, inIframe);
  const show = (next: S) => {
    // derived before it is taken: a derive that throws (a page's bug) leaves the state as it was, not half-changed
    const derived = page.derive(next);
    state = next;
    view.update(state, derived);
  };
  const setState = (next: S) => {
    if (Object.is(next, state)) return;
    if (!isDiscrete()) {
      show(next);
      // a drag in a 3D view writes it once it ends (view-drag.ts): replaceState took a frame from its moves
      urlTimer ??= window.setTimeout(() => afterViewDrag(writeUrl), URL_THROTTLE_MS);
      return;
    }
    if (urlTimer !== undefined) {
      window.clearTimeout(urlTimer);
      writeUrl(); // the entry left behind holds the state as it was (a drag's end not yet written)
    }
    show(next);
    writeUrl('push');
  };
  const format = formats(lang, angleUnit);
  const ctx: PageContext<S> = { t, lang, embed, angleUnit, format, demo, getState: () => state, setState };
  const view = measured('page:cards', () =>
    layOut(demo, page.cards(ctx), { focus: shown.focus, wholeAtFirst: sizedByHost(shown) || opensScrolled() }),
  );
  view.update(
    state,
    measured('page:derive', () => page.derive(state)),
  );
  if (shown.focus !== null) {
    const unknown = focusCard(demo, shown.focus, shown.compact);
    if (unknown) {
      notices.append(...ignoredNotices([unknown], t));
      shown.focus = null;
    }
  }
  writeUrl();
  if (!embed && shown.focus === null) keepReadingPlace(demo);
  whenIdle(() => demo.classList.remove('loading'));
  // Back and Forward: the entry's URL read again, shown without a new entry (its notices were said when it was made)
  window.addEventListener('popstate', () => {
    window.clearTimeout(urlTimer);
    show(page.parse(ownParams(new URL(window.location.href).searchParams)).state);
    writeUrl('none');
  });
  answerHosts(page, english, ctx);
  if (inIframe) void reportResize(page.meta.id, shown);
  if (inIframe && embed) forwardDeckKeys(demo, page.meta.id);
  keepSiteOffline({ t, rootHref: '../', quiet: embed || inIframe }); // issue 27: a slide's page never pops a notice
}
