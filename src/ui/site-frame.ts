/**
 * The site's frame around a page's demo: the header (gallery link, title, angle-unit and language
 * switches), the goal, the lecture's previous/next links, and the footer (embed code, "Download figure").
 * Built by runPage (src/ui/page.ts), which keeps the links' URLs following the state.
 */
import { LANGS, type AngleUnit, type Lang, type Translate } from '../i18n';
import { h, setText } from './dom';
import { iframeCode } from './embed';
import { galleryHref, siblingHref } from './links';
import type { PageMeta } from './page';
import { DISPLAYS, rememberDisplay, type Display } from './display';

/** The pages just before and after a page in the lecture's order (src/catalog.ts's lectureNeighbours). */
export interface PageNeighbours {
  readonly previous: PageMeta | null;
  readonly next: PageMeta | null;
}

export const ANGLE_UNITS: readonly AngleUnit[] = ['deg', 'rad'];

/**
 * The header's switches: one link per language, one per angle unit, one per display (their URLs are set as the
 * state moves).
 */
export interface SwitchLinks {
  readonly languageLinks: readonly HTMLAnchorElement[];
  readonly unitLinks: readonly HTMLAnchorElement[];
  readonly displayLinks: readonly HTMLAnchorElement[];
}

export function switchLinks(t: Translate, lang: Lang, angleUnit: AngleUnit, display: Display): SwitchLinks {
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
  return { languageLinks, unitLinks, displayLinks: displayLinks(t, display) };
}

/** Screen or projector: a link each (its URL names the display), and the browser remembers the one followed. */
function displayLinks(t: Translate, display: Display): HTMLAnchorElement[] {
  return DISPLAYS.map((d) => {
    const link = h('a', {
      class: 'lang',
      'data-display': d,
      'aria-current': d === display ? 'true' : undefined,
      text: t(d === 'normal' ? 'site.displayNormal' : 'site.displayProjector'),
    });
    link.addEventListener('click', () => rememberDisplay(d));
    return link;
  });
}

interface HeaderOptions {
  readonly meta: PageMeta;
  readonly t: Translate;
  readonly lang: Lang;
  readonly angleUnit: AngleUnit;
  /** false: no °/rad switch. */
  readonly angleUnits: boolean;
  readonly links: SwitchLinks;
  readonly neighbours: PageNeighbours | undefined;
}

/** What comes before the demo: the skip link, the header, the page's goal, the lecture's order. */
export function siteHeader(o: HeaderOptions): HTMLElement[] {
  const { t, lang, angleUnit } = o;
  return [
    h('a', { class: 'skip', href: '#demo', text: t('site.skip') }),
    h(
      'header',
      { class: 'site-header' },
      h('a', { class: 'home', href: galleryHref(lang, angleUnit), text: t('site.gallery') }),
      h('h1', { text: t(o.meta.title) }),
      o.angleUnits && h('nav', { class: 'units', 'aria-label': t('site.angleUnit') }, ...o.links.unitLinks),
      h('nav', { class: 'displays', 'aria-label': t('site.display') }, ...o.links.displayLinks),
      h('nav', { class: 'languages', 'aria-label': t('site.language') }, ...o.links.languageLinks),
    ),
    h('p', { class: 'goal', text: t(o.meta.goal) }),
    lectureOrder(o.neighbours ?? { previous: null, next: null }, t, lang, angleUnit),
  ];
}

/** The previous and the next page of the lecture, by their titles. */
function lectureOrder({ previous, next }: PageNeighbours, t: Translate, lang: Lang, unit: AngleUnit): HTMLElement {
  return h(
    'nav',
    { class: 'lecture-order', 'aria-label': t('site.lectureOrder') },
    previous && h('a', { rel: 'prev', href: siblingHref(previous.id, lang, unit), text: `← ${t(previous.title)}` }),
    next && h('a', { rel: 'next', href: siblingHref(next.id, lang, unit), text: `${t(next.title)} →` }),
  );
}

interface FooterOptions {
  readonly meta: PageMeta;
  readonly t: Translate;
  /** false: the footer says angles are in degrees. */
  readonly angleUnits: boolean;
  /** The embed code's iframe `src` for the state now (compact or the full page). */
  readonly embedUrl: (compact: boolean) => string;
  /** The full page's height now, for the full page's iframe. */
  readonly demoHeight: () => number;
  /** What "Download figure" names its files after and writes in its TeX. */
  readonly params: () => URLSearchParams;
  readonly url: () => string;
}

/** The footer: the lecture's section, the embed code's button, "Download figure", the angles' note. */
export function siteFooter(o: FooterOptions): HTMLElement {
  const { t } = o;
  return h(
    'footer',
    { class: 'site-footer' },
    h('p', { text: t('gallery.lecture', { section: t(o.meta.section) }) }),
    embedTools(o),
    figureTools(o),
    h('p', { text: t(o.angleUnits ? 'site.footer' : 'site.footerDegrees') }),
  );
}

/** "Copy embed code": to the clipboard, or shown in a text area to copy by hand when the clipboard refuses. */
function embedTools(o: FooterOptions): HTMLElement {
  const { t } = o;
  const button = h('button', { type: 'button', class: 'quiet', text: t('embed.copy') });
  const compact = h('input', { type: 'checkbox', id: 'embed-compact', checked: true });
  const status = h('span', { class: 'embed-status', role: 'status' });
  const fallback = h('textarea', {
    class: 'embed-code',
    readonly: true,
    rows: 3,
    hidden: true,
    'aria-label': t('embed.copy'),
  });
  button.addEventListener('click', () => {
    const small = compact.checked;
    // compact fits a 16:9 slide; the full page is as tall as the demo is here (a host may follow rotations:resize)
    const code = iframeCode(
      o.embedUrl(small),
      t(o.meta.title),
      small ? 'fluid' : { widthPx: '100%', heightPx: Math.ceil(o.demoHeight() + 40) },
    );
    fallback.value = code;
    navigator.clipboard.writeText(code).then(
      () => {
        setText(status, t('embed.copied'));
        fallback.hidden = true;
      },
      () => {
        setText(status, t('embed.copyFailed'));
        fallback.hidden = false;
        fallback.select();
      },
    );
  });
  return h(
    'div',
    { class: 'embed-tools' },
    button,
    h('span', { class: 'check' }, compact, h('label', { for: 'embed-compact', text: t('embed.compact') })),
    status,
    fallback,
  );
}

/** "Download figure": the panel's code (about 5 KB, and its label drawing) loads when it is first opened. */
function figureTools(o: FooterOptions): HTMLElement {
  const { t } = o;
  const tools = h('details', { class: 'figure-tools' }, h('summary', { text: t('figure.open') }));
  let loading = false;
  tools.addEventListener('toggle', () => {
    if (!tools.open || loading) return;
    loading = true;
    void import('./figure').then((m) =>
      m.fillFigurePanel(tools, {
        t,
        pageId: o.meta.id,
        title: `${t(o.meta.title)} — ${t('site.title')}`,
        params: o.params,
        url: o.url,
      }),
    );
  });
  return tools;
}
