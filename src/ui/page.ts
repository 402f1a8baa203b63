/**
 * The one way through a page: input → setState(next) → derive(state) (pure) → view, readouts, URL.
 * Also the site frame (header, language switch, embed code, footer), `?embed=1`, `?lang=`, URL state,
 * notices for ignored parameters, and the postMessage protocol of DESIGN.md.
 */
import {
  detectLang,
  formatNumber,
  LANGS,
  listSeparator,
  translator,
  type AngleUnit,
  type Lang,
  type MessageKey,
  type PageCatalog,
  type Translate,
} from '../i18n';
import { h, setText } from './dom';
import { iframeCode } from './embed';
import { galleryHref, siblingHref } from './links';
import { lectureNeighbours } from '../catalog';
import { urlNumber, urlNumbers } from './url';
import { parseNumbers, shortNumber } from './parse';
import { looksLikeRadians } from './angle-units';
import { formats, type Formats } from './format';
import type { Card, PageCards } from './card';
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

export interface PageView<S, D> {
  update(state: S, derived: D, previous: S | undefined): void;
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
  readonly cards?: (ctx: PageContext<S>) => PageCards<S, D>;
  /** @deprecated while pages move to `cards`: builds the demo by hand. */
  readonly mount?: (ctx: PageContext<S>) => PageView<S, D>;
  /**
   * How the state follows a `set-state` message that names only some parameters, as the page's own
   * controls would (e.g. `conv` alone keeps the orientation, as the select does). `next` is the
   * current state with the named parameters parsed in. Default: `next`.
   */
  readonly follow?: (current: S, next: S, named: ReadonlySet<string>) => S;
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
 * does not parse keeps its current value, and the page's follow takes what was accepted (null: nothing was).
 * Only parameters the host named are reported: the current URL may hold inputs the message makes unused
 * (another mode's), which the host never sent.
 */
export function stateFromMessage<S>(
  page: Pick<PageDefinition<S, unknown>, 'parse' | 'serialize' | 'follow'>,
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
    state: accepted.size === 0 ? null : page.follow ? page.follow(current, next.state, accepted) : next.state,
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
  };
  return SITE_PARAMS.flatMap((name) => {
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

const SITE_PARAMS = ['lang', 'embed', 'units', 'panels'];
const ANGLE_UNITS: readonly AngleUnit[] = ['deg', 'rad'];

/** How a page is shown, besides its state: the site's own URL parameters. */
export interface Presentation {
  readonly lang: Lang;
  readonly embed: boolean;
  readonly angleUnit: AngleUnit;
  /** `?panels=compact`: the 3D view and the main controls only (cards marked `secondary` hidden), for a slide. */
  readonly compact: boolean;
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
  return `${base}?${all.toString().replace(/%2C/gi, ',')}`; // commas need no escaping in a query: keep URLs readable
}

/**
 * The cards in the demo: the stage, then the panels in a `.panels` column (without a stage, the cards
 * themselves); each marked with its id. Their updates run in layout order.
 */
export function layOut<S, D>(demo: HTMLElement, cards: PageCards<S, D>): PageView<S, D> {
  const all: Card<S, D>[] = [...(cards.stage ? [cards.stage] : []), ...cards.panels];
  const ids = all.map((card) => card.id);
  const repeated = ids.find((id, i) => ids.indexOf(id) !== i);
  if (repeated !== undefined) throw new Error(`Two cards have the id "${repeated}"`);
  for (const card of all) card.el.dataset.card = card.id;
  const panels = cards.panels.map((card) => card.el);
  if (cards.stage) demo.append(cards.stage.el, h('div', { class: 'panels' }, ...panels));
  else demo.append(...panels);
  return {
    update(state, derived, previous) {
      for (const card of all) card.update?.(state, derived, previous);
    },
  };
}

export function runPage<S, D>(page: PageDefinition<S, D>): void {
  const url = new URL(window.location.href);
  const lang = detectLang(url.searchParams.get('lang'), navigator.languages ?? [navigator.language]);
  const embed = url.searchParams.get('embed') === '1';
  const angleUnit: AngleUnit = url.searchParams.get('units') === 'rad' ? 'rad' : 'deg';
  const compact = url.searchParams.get('panels') === 'compact';
  const shown: Presentation = { lang, embed, angleUnit, compact };
  const t = translator(lang, page.messages);
  const english = translator('en', page.messages); // what a host is told
  document.documentElement.lang = lang;
  document.title = `${t(page.meta.title)} — ${t('site.title')}`;
  document.body.classList.toggle('embed', embed);
  document.body.classList.toggle('compact', compact);
  if (compact && page.compactZoom !== false) {
    // a slide smaller than 1024 px wide shows the 1024 layout zoomed down (its width is the host's, not ours);
    // a narrow column or a phone (below COMPACT_STACK_PX) gets the view above its controls at full size instead
    const zoom = () =>
      void (document.documentElement.style.zoom =
        window.innerWidth < COMPACT_STACK_PX ? '' : String(Math.min(1, window.innerWidth / COMPACT_WIDTH_PX)));
    zoom();
    window.addEventListener('resize', zoom);
  }

  const own = new URLSearchParams([...url.searchParams].filter(([name]) => !SITE_PARAMS.includes(name)));
  const parsed = parseReportingUnknown(page.parse, own);
  const siteIgnored = siteParamsIgnored(url.searchParams);
  let state = parsed.state;
  const base = url.href.split(/[?#]/)[0]!; // not origin + path: a file:// page's origin is "null"

  const notices = h('div', { class: 'notices', role: 'status', 'aria-live': 'polite' });
  const demo = h('main', { class: 'demo', id: 'demo', tabindex: -1 });
  const languageLinks = LANGS.map((l) =>
    h('a', {
      class: 'lang',
      hreflang: l,
      lang: l,
      'aria-current': l === lang ? 'true' : undefined,
      text: l.toUpperCase(),
    }),
  );
  const unitLinks = ANGLE_UNITS.map((u) =>
    h('a', {
      class: 'lang',
      'data-unit': u,
      'aria-current': u === angleUnit ? 'true' : undefined,
      'aria-label': t(u === 'deg' ? 'site.degrees' : 'site.radians'),
      text: u === 'deg' ? '°' : 'rad',
    }),
  );
  const embedButton = h('button', { type: 'button', class: 'quiet', text: t('embed.copy') });
  const embedCompact = h('input', { type: 'checkbox', id: 'embed-compact', checked: true });
  const embedStatus = h('span', { class: 'embed-status', role: 'status' });
  const embedFallback = h('textarea', {
    class: 'embed-code',
    readonly: true,
    rows: 3,
    hidden: true,
    'aria-label': t('embed.copy'),
  });

  if (!embed) {
    document.body.append(
      h('a', { class: 'skip', href: '#demo', text: t('site.skip') }),
      h(
        'header',
        { class: 'site-header' },
        h('a', { class: 'home', href: galleryHref(lang, angleUnit), text: t('site.gallery') }),
        h('h1', { text: t(page.meta.title) }),
        page.angleUnits !== false && h('nav', { class: 'units', 'aria-label': t('site.angleUnit') }, ...unitLinks),
        h('nav', { class: 'languages', 'aria-label': t('site.language') }, ...languageLinks),
      ),
      h('p', { class: 'goal', text: t(page.meta.goal) }),
      lectureOrder(page.meta.id, t, lang, angleUnit),
    );
  }
  document.body.append(notices, demo);
  if (!embed) {
    // the panel's code (about 5 KB, and its label drawing) loads when it is first opened
    const figureTools = h('details', { class: 'figure-tools' }, h('summary', { text: t('figure.open') }));
    let figureLoading = false;
    figureTools.addEventListener('toggle', () => {
      if (!figureTools.open || figureLoading) return;
      figureLoading = true;
      void import('./figure').then((m) =>
        m.fillFigurePanel(figureTools, {
          t,
          pageId: page.meta.id,
          title: `${t(page.meta.title)} — ${t('site.title')}`,
          params: () => page.serialize(state),
          url: () => stateUrl(base, page.serialize(state), shown),
        }),
      );
    });
    document.body.append(
      h(
        'footer',
        { class: 'site-footer' },
        h('p', { text: t('gallery.lecture', { section: t(page.meta.section) }) }),
        h(
          'div',
          { class: 'embed-tools' },
          embedButton,
          h('span', { class: 'check' }, embedCompact, h('label', { for: 'embed-compact', text: t('embed.compact') })),
          embedStatus,
          embedFallback,
        ),
        figureTools,
        h('p', { text: t(page.angleUnits === false ? 'site.footerDegrees' : 'site.footer') }),
      ),
    );
  }

  for (const { name, reason } of [...siteIgnored, ...parsed.ignored]) {
    const dismiss = h('button', { type: 'button', class: 'quiet', text: t('notice.dismiss') });
    const notice = h(
      'p',
      { class: 'notice' },
      t('notice.ignored', { name: name.slice(0, 40), reason: t(reason.key, reason.vars) }),
      ' ',
      dismiss,
    );
    dismiss.addEventListener('click', () => notice.remove());
    notices.append(notice);
  }

  // URL angles are in degrees whatever the unit shown: with units=rad, say so where it bites (angle=3.14159 is
  // 3.14159°)
  if (angleUnit === 'rad') {
    for (const name of page.angleParams ?? []) {
      const text = own.get(name);
      if (text === null || parsed.ignored.some((i) => i.name === name)) continue;
      const read = parseNumbers(text, text.split(',').length, 'en');
      // every angle 0 or radian-like (at most 2π, not whole), and one not 0: euler=0,1.5708,0; never euler=0,45,3.5
      if (!read.ok || !read.values.every((x) => x === 0 || looksLikeRadians(x)) || read.values.every((x) => x === 0))
        continue;
      const list = (values: readonly number[], digits: number) =>
        values.map((x) => formatNumber(x, lang, digits)).join(listSeparator(lang));
      const asRadians = new URLSearchParams(url.searchParams);
      asRadians.set(name, urlNumbers(read.values.map((x) => (x * 180) / Math.PI)));
      const dismiss = h('button', { type: 'button', class: 'quiet', text: t('notice.dismiss') });
      const vars = {
        name,
        value: text,
        typed: read.values.map((x) => shortNumber(x, lang)).join(listSeparator(lang)),
        rad: list(
          read.values.map((x) => (x * Math.PI) / 180),
          4,
        ),
        deg: list(
          read.values.map((x) => (x * 180) / Math.PI),
          2,
        ),
      };
      const notice = h(
        'p',
        { class: 'notice' },
        t('notice.degreesInUrl', vars),
        ' ',
        h('a', { href: `${base}?${asRadians.toString().replace(/%2C/gi, ',')}`, text: t('notice.meantRadians', vars) }),
        ' ',
        dismiss,
      );
      dismiss.addEventListener('click', () => notice.remove());
      notices.append(notice);
    }
  }

  const inIframe = window.parent !== window;
  let urlTimer: number | undefined;
  /** `push`: a history entry of its own (a discrete change); else the current one follows the state (a drag). */
  const writeUrl = (entry: 'push' | 'replace' | 'none' = 'replace') => {
    urlTimer = undefined;
    const params = page.serialize(state);
    const href = stateUrl(base, params, shown);
    if (entry === 'replace') history.replaceState(null, '', href);
    else if (entry === 'push' && href !== window.location.href) history.pushState(null, '', href);
    for (const link of languageLinks) link.href = stateUrl(base, params, { ...shown, lang: link.hreflang as Lang });
    for (const link of unitLinks)
      link.href = stateUrl(base, params, { ...shown, angleUnit: link.dataset.unit as AngleUnit });
    if (inIframe)
      window.parent.postMessage(
        { type: 'rotations:state', page: page.meta.id, state: Object.fromEntries(params) },
        '*',
      );
  };

  // History: a discrete change (a select, a checkbox or radio, a committed text field, a button in the
  // demo) makes an entry of its own, so that Back undoes it; a slider's input, a drag, an animation or a
  // host's set-state follow in the current entry. A state set while such an event is being dispatched is discrete.
  let discreteEvent: Event | null = null;
  const discrete = (event: Event) => {
    const target = event.target as Element | null;
    const isRange = target instanceof HTMLInputElement && target.type === 'range';
    if (event.type === 'change' ? !isRange : target?.closest('button') !== null) discreteEvent = event;
  };
  demo.addEventListener('change', discrete, true);
  demo.addEventListener('click', discrete, true);
  // in an iframe, the host's Back button is the host's: the embedded page never adds entries to it
  const isDiscrete = () => !inIframe && discreteEvent !== null && discreteEvent.eventPhase !== Event.NONE;

  const show = (next: S) => {
    // derived before it is taken: a derive that throws (a page's bug) leaves the state as it was, not half-changed
    const derived = page.derive(next);
    const previous = state;
    state = next;
    view.update(state, derived, previous);
  };
  const ctx: PageContext<S> = {
    t,
    lang,
    embed,
    angleUnit,
    format: formats(lang, angleUnit),
    demo,
    getState: () => state,
    setState: (next) => {
      if (Object.is(next, state)) return;
      if (!isDiscrete()) {
        show(next);
        urlTimer ??= window.setTimeout(writeUrl, URL_THROTTLE_MS);
        return;
      }
      if (urlTimer !== undefined) {
        window.clearTimeout(urlTimer);
        writeUrl(); // the entry left behind holds the state as it was (a drag's end not yet written)
      }
      show(next);
      writeUrl('push');
    },
  };
  const view = page.cards ? layOut(demo, page.cards(ctx)) : page.mount!(ctx);
  view.update(state, page.derive(state), undefined);
  writeUrl();
  // Back and Forward: the entry's URL read again, shown without a new entry (its notices were said when it was made)
  window.addEventListener('popstate', () => {
    window.clearTimeout(urlTimer);
    const params = new URLSearchParams(
      [...new URL(window.location.href).searchParams].filter(([name]) => !SITE_PARAMS.includes(name)),
    );
    show(page.parse(params).state);
    writeUrl('none');
  });

  embedButton.addEventListener('click', () => {
    const small = embedCompact.checked;
    const src = stateUrl(base, page.serialize(state), { ...shown, embed: true, compact: small });
    // compact fits a 16:9 slide; the full page is as tall as the demo is here (a host may follow rotations:resize)
    const code = iframeCode(
      src,
      t(page.meta.title),
      small ? 'fluid' : { widthPx: '100%', heightPx: Math.ceil(demo.scrollHeight + 40) },
    );
    embedFallback.value = code;
    navigator.clipboard.writeText(code).then(
      () => {
        setText(embedStatus, t('embed.copied'));
        embedFallback.hidden = true;
      },
      () => {
        setText(embedStatus, t('embed.copyFailed'));
        embedFallback.hidden = false;
        embedFallback.select();
      },
    );
  });

  // A lecturer's slide may set the state: the message carries URL parameters, parsed like a URL;
  // what does not parse keeps its current value (bad input never resets the state) and is answered.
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
    const next = stateFromMessage(page, state, own);
    if (next.state !== null) ctx.setState(next.state);
    reply([...badValues, ...siteOnly, ...next.ignored]);
  });
  if (inIframe) {
    // The content's own height, both ways: the document's scrollHeight never goes below the iframe's height.
    let lastHeight = 0;
    new ResizeObserver(() => {
      const height = Math.ceil(document.body.getBoundingClientRect().height);
      if (height !== lastHeight)
        window.parent.postMessage({ type: 'rotations:resize', page: page.meta.id, height: (lastHeight = height) }, '*');
    }).observe(document.body);
  }
}

/** The previous and the next page of the lecture, by their titles. */
function lectureOrder(id: string, t: Translate, lang: Lang, unit: AngleUnit): HTMLElement {
  const { previous, next } = lectureNeighbours(id);
  return h(
    'nav',
    { class: 'lecture-order', 'aria-label': t('site.lectureOrder') },
    previous && h('a', { rel: 'prev', href: siblingHref(previous.id, lang, unit), text: `← ${t(previous.title)}` }),
    next && h('a', { rel: 'next', href: siblingHref(next.id, lang, unit), text: `${t(next.title)} →` }),
  );
}
