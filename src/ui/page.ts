/**
 * The one way through a page: input → setState(next) → derive(state) (pure) → view, readouts, URL.
 * Also the site frame (header, language switch, embed code, footer), `?embed=1`, `?lang=`, URL state,
 * notices for ignored parameters, and the postMessage protocol of DESIGN.md.
 */
import { detectLang, LANGS, translator, type AngleUnit, type Lang, type MessageKey, type Translate } from '../i18n';
import { h, setText } from './dom';
import { galleryHref } from './links';
import './styles.css';

export interface PageMeta {
  readonly id: string;
  readonly title: MessageKey;
  readonly goal: MessageKey;
  readonly section: MessageKey;
}

export interface Ignored {
  readonly name: string;
  readonly reason: string;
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
  /** Validating, with defaults; every unusable parameter is reported, never thrown. */
  readonly parse: (params: URLSearchParams) => Parsed<S>;
  /** The page's own parameters (degrees in URLs), without lang and embed. */
  readonly serialize: (state: S) => URLSearchParams;
  readonly derive: (state: S) => D;
  readonly mount: (ctx: PageContext<S>) => PageView<S, D>;
}

const SITE_PARAMS = ['lang', 'embed', 'units'];
const ANGLE_UNITS: readonly AngleUnit[] = ['deg', 'rad'];

/** How a page is shown, besides its state: the site's own URL parameters. */
export interface Presentation {
  readonly lang: Lang;
  readonly embed: boolean;
  readonly angleUnit: AngleUnit;
}
const URL_THROTTLE_MS = 150;

/** The page's URL for a state: its own parameters, then lang (and units, embed when not the default). */
export function stateUrl(base: string, params: URLSearchParams, p: Presentation): string {
  const all = new URLSearchParams(params);
  all.set('lang', p.lang);
  if (p.angleUnit === 'rad') all.set('units', 'rad');
  if (p.embed) all.set('embed', '1');
  return `${base}?${all.toString().replace(/%2C/gi, ',')}`; // commas need no escaping in a query: keep URLs readable
}

export function runPage<S, D>(page: PageDefinition<S, D>): void {
  const url = new URL(window.location.href);
  const lang = detectLang(url.searchParams.get('lang'), navigator.languages ?? [navigator.language]);
  const embed = url.searchParams.get('embed') === '1';
  const angleUnit: AngleUnit = url.searchParams.get('units') === 'rad' ? 'rad' : 'deg';
  const shown: Presentation = { lang, embed, angleUnit };
  const t = translator(lang);
  document.documentElement.lang = lang;
  document.title = `${t(page.meta.title)} — ${t('site.title')}`;
  document.body.classList.toggle('embed', embed);

  const own = new URLSearchParams([...url.searchParams].filter(([name]) => !SITE_PARAMS.includes(name)));
  const parsed = page.parse(own);
  let state = parsed.state;
  const base = url.href.split(/[?#]/)[0]!; // not origin + path: a file:// page's origin is "null"

  const notices = h('div', { class: 'notices', role: 'status', 'aria-live': 'polite' });
  const demo = h('main', { class: 'demo', id: 'demo', tabindex: -1 });
  const languageLinks = LANGS.map((l) => h('a', { class: 'lang', hreflang: l, lang: l, 'aria-current': l === lang ? 'true' : undefined, text: l.toUpperCase() }));
  const unitLinks = ANGLE_UNITS.map((u) => h('a', { class: 'lang', 'data-unit': u, 'aria-current': u === angleUnit ? 'true' : undefined, 'aria-label': t(u === 'deg' ? 'site.degrees' : 'site.radians'), text: u === 'deg' ? '°' : 'rad' }));
  const embedButton = h('button', { type: 'button', class: 'quiet', text: t('embed.copy') });
  const embedStatus = h('span', { class: 'embed-status', role: 'status' });
  const embedFallback = h('textarea', { class: 'embed-code', readonly: true, rows: 3, hidden: true, 'aria-label': t('embed.copy') });

  if (!embed) {
    document.body.append(
      h('a', { class: 'skip', href: '#demo', text: t('site.skip') }),
      h('header', { class: 'site-header' },
        h('a', { class: 'home', href: galleryHref(lang), text: t('site.gallery') }),
        h('h1', { text: t(page.meta.title) }),
        h('nav', { class: 'units', 'aria-label': t('site.angleUnit') }, ...unitLinks),
        h('nav', { class: 'languages', 'aria-label': t('site.language') }, ...languageLinks),
      ),
      h('p', { class: 'goal', text: t(page.meta.goal) }),
    );
  }
  document.body.append(notices, demo);
  if (!embed) {
    document.body.append(h('footer', { class: 'site-footer' },
      h('p', { text: t('gallery.lecture', { section: t(page.meta.section) }) }),
      h('div', { class: 'embed-tools' }, embedButton, embedStatus, embedFallback),
      h('p', { text: t('site.footer') })));
  }

  for (const { name, reason } of parsed.ignored) {
    const dismiss = h('button', { type: 'button', class: 'quiet', text: t('notice.dismiss') });
    const notice = h('p', { class: 'notice' }, t('notice.ignored', { name: `“${name.slice(0, 40)}”`, reason }), ' ', dismiss);
    dismiss.addEventListener('click', () => notice.remove());
    notices.append(notice);
  }

  const inIframe = window.parent !== window;
  let urlTimer: number | undefined;
  const writeUrl = () => {
    urlTimer = undefined;
    const params = page.serialize(state);
    history.replaceState(null, '', stateUrl(base, params, shown));
    for (const link of languageLinks) link.href = stateUrl(base, params, { ...shown, lang: link.hreflang as Lang });
    for (const link of unitLinks) link.href = stateUrl(base, params, { ...shown, angleUnit: link.dataset.unit as AngleUnit });
    if (inIframe) window.parent.postMessage({ type: 'rotations:state', page: page.meta.id, state: Object.fromEntries(params) }, '*');
  };

  const ctx: PageContext<S> = {
    t, lang, embed, angleUnit, demo,
    getState: () => state,
    setState: (next) => {
      if (Object.is(next, state)) return;
      const previous = state;
      state = next;
      view.update(state, page.derive(state), previous);
      urlTimer ??= window.setTimeout(writeUrl, URL_THROTTLE_MS);
    },
  };
  const view = page.mount(ctx);
  view.update(state, page.derive(state), undefined);
  writeUrl();

  embedButton.addEventListener('click', () => {
    const src = stateUrl(base, page.serialize(state), { ...shown, embed: true });
    const code = `<iframe src="${src.replace(/&/g, '&amp;').replace(/"/g, '&quot;')}" title="${t(page.meta.title)}" width="100%" height="${Math.ceil(demo.scrollHeight + 40)}" style="border:0" loading="lazy" allow="clipboard-write"></iframe>`;
    embedFallback.value = code;
    navigator.clipboard.writeText(code).then(
      () => { setText(embedStatus, t('embed.copied')); embedFallback.hidden = true; },
      () => { setText(embedStatus, t('embed.copyFailed')); embedFallback.hidden = false; embedFallback.select(); },
    );
  });

  // A lecturer's slide may set the state: the message carries URL parameters, parsed like a URL.
  window.addEventListener('message', (event: MessageEvent<unknown>) => {
    const data = event.data as { type?: unknown; state?: unknown } | null;
    if (!data || data.type !== 'rotations:set-state' || typeof data.state !== 'object' || data.state === null) return;
    const current = page.serialize(state);
    const params = new URLSearchParams(current);
    for (const [name, value] of Object.entries(data.state as Record<string, unknown>)) {
      if (typeof value === 'string' || typeof value === 'number' || typeof value === 'boolean') params.set(name, String(value));
    }
    // What does not parse keeps its current value: bad input never resets the state.
    let next = page.parse(params);
    if (next.ignored.length > 0) {
      for (const { name } of next.ignored) {
        const kept = current.get(name);
        if (kept === null) params.delete(name);
        else params.set(name, kept);
      }
      next = page.parse(params);
    }
    ctx.setState(next.state);
  });
  if (inIframe) {
    let lastHeight = 0;
    new ResizeObserver(() => {
      const height = Math.ceil(document.documentElement.scrollHeight);
      if (height !== lastHeight) window.parent.postMessage({ type: 'rotations:resize', page: page.meta.id, height: (lastHeight = height) }, '*');
    }).observe(document.body);
  }
}
