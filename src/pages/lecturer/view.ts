/**
 * The lecturer page's reading parts: the slide map (one row per slide, its preview loaded only while in
 * view) and the postMessage API with its live demo. Shared with the builder: page URLs and the message log.
 */
import type { Lang, MessageKey, Translate } from '../../i18n';
import { h, setText } from '../../ui/dom';
import { siblingHref } from '../../ui/links';
import { stateUrl, type Display, type PageContext, type PageMeta } from '../../ui/page';
import { codeBlock, copyButton } from '../../ui/code';
import { catalog } from '../../catalog';
import { DEMO_MESSAGES, hostSample, messageLine, PAGE_IDS, slideParams, type State } from './state';
import { iframeCode } from '../../ui/embed';
import { SLIDES, type PageId, type Slide } from './slides';

/** The lecture's pages by id (their titles are shared strings, in every bundle). */
export const PAGE_METAS: ReadonlyMap<PageId, PageMeta> = new Map(
  catalog()
    .filter((m) => (PAGE_IDS as readonly string[]).includes(m.id))
    .map((m) => [m.id as PageId, m]),
);

export const pageTitle = (t: Translate, id: PageId): string => t(PAGE_METAS.get(id)!.title);

/**
 * A page's address without its query, absolute (pasted in a slide elsewhere), on a web host or side by side offline.
 */
export function pageBase(id: PageId): string {
  return new URL(siblingHref(id, 'en'), window.location.href).href.split(/[?#]/)[0]!;
}

/** A page at a state: opened (with the reader's language and unit), or embedded (compact or full). */
export function pageUrl(
  ctx: PageContext<State>,
  id: PageId,
  params: URLSearchParams,
  o: { lang?: Lang; embed?: boolean; compact?: boolean; display?: Display; focus?: string } = {},
): string {
  return stateUrl(pageBase(id), params, {
    lang: o.lang ?? ctx.lang,
    angleUnit: ctx.angleUnit,
    embed: o.embed ?? false,
    compact: o.compact ?? false,
    display: o.display ?? 'normal',
    focus: o.focus ?? null,
  });
}

export interface MessageLog {
  readonly el: HTMLElement;
  add(line: string): void;
}

/** Every message, newest first, as text. Kept to the last 60: a dragged slider posts one a frame. */
export function messageLog(t: Translate, label: MessageKey): MessageLog {
  const id = `log-${label.replace(/\W/g, '-')}`;
  // it scrolls once it has a dozen lines: focusable, so that a keyboard can scroll it (axe scrollable-region-focusable)
  const list = h('ol', { class: 'message-log', tabindex: '0', 'aria-labelledby': id });
  const empty = h('p', { class: 'message-empty', text: t('lecturer.logEmpty') });
  const clear = h('button', { type: 'button', class: 'quiet', text: t('lecturer.clear') });
  clear.addEventListener('click', () => {
    list.replaceChildren();
    empty.hidden = false;
  });
  return {
    el: h(
      'div',
      { class: 'message-box' },
      h('div', { class: 'message-head' }, h('h3', { id, text: t(label) }), clear),
      empty,
      h('div', { role: 'log', 'aria-labelledby': id }, list),
    ),
    add(line) {
      empty.hidden = true;
      list.prepend(h('li', { text: line }));
      while (list.childElementCount > 60) list.lastElementChild!.remove();
    },
  };
}

/** Messages from one iframe only (the page has several), as log lines. */
export function listenTo(
  frame: HTMLIFrameElement,
  onMessage: (data: Record<string, unknown>, line: string) => void,
): void {
  window.addEventListener('message', (event: MessageEvent<unknown>) => {
    if (event.source !== frame.contentWindow) return;
    const line = messageLine(event.data);
    if (line) onMessage(event.data as Record<string, unknown>, line);
  });
}

const quoted = (lang: Lang, slide: Slide) => (lang === 'fr' ? `« ${slide.fr} »` : `“${slide.fr}” (${slide.en})`);
const paramsText = (slide: Slide) =>
  Object.entries(slide.query ?? {})
    .map(([name, value]) => `${name}=${value}`)
    .join(' · ');

/** One slide: its titles, the page and state in words, Open, the link and the embed code, and its preview. */
function slideRow(ctx: PageContext<State>, slide: Slide, n: number, previews: IntersectionObserver): HTMLElement {
  const { t, lang } = ctx;
  const text = h(
    'div',
    { class: 'slide-text' },
    h('h3', { class: 'slide-title' }, h('span', { class: 'slide-n', text: `${n}. ` }), quoted(lang, slide)),
    h('p', { class: 'slide-note', text: slide.note[lang] }),
  );
  if (!slide.page) {
    text.append(h('p', { class: 'slide-page', text: t('lecturer.nothing') }));
    return h('li', { class: 'slide-row slide-empty', 'aria-label': t('lecturer.slideLabel', { n }) }, text);
  }
  const id = slide.page;
  const params = slideParams(slide);
  const title = pageTitle(t, id);
  // the slide's card, scrolled to and marked (and kept in the compact embed): every link of the row says it
  const focus = slide.focus;
  const link = () => pageUrl(ctx, id, params, { focus });
  const embed = () => iframeCode(pageUrl(ctx, id, params, { embed: true, compact: true, focus }), title, 'fluid');
  text.append(
    h('p', { class: 'slide-params', text: t('lecturer.params', { params: paramsText(slide) }) }),
    ...(focus ? [h('p', { class: 'slide-params', text: t('lecturer.focus', { id: focus }) })] : []),
    h(
      'p',
      { class: 'slide-actions' },
      h('a', {
        href: link(),
        'aria-label': t('lecturer.openLabel', { n, page: title }),
        text: t('lecturer.open', { page: title }),
      }),
      h(
        'span',
        { class: 'copy-pair' },
        h('span', { text: t('lecturer.link') }),
        copyButton(t, link, t('lecturer.linkOf', { n })).el,
      ),
      h(
        'span',
        { class: 'copy-pair' },
        h('span', { text: t('lecturer.embed') }),
        copyButton(t, embed, t('lecturer.embedOf', { n })).el,
      ),
    ),
  );
  const preview = h('div', { class: 'slide-preview' });
  preview.dataset.src = pageUrl(ctx, id, params, { embed: true, compact: true, focus });
  preview.dataset.title = t('lecturer.preview', { n, page: title });
  previews.observe(preview);
  return h('li', { class: 'slide-row', 'aria-label': t('lecturer.slideLabel', { n }) }, text, preview);
}

/**
 * Previews live only near the screen: each is a whole page with its own WebGL context, and a browser
 * keeps only a few of those; a row scrolled away gives its context back.
 */
function previewObserver(): IntersectionObserver {
  return new IntersectionObserver(
    (entries) => {
      for (const { target, isIntersecting } of entries) {
        const box = target as HTMLElement;
        if (isIntersecting && !box.firstChild) {
          // inert: a thumbnail, neither in the tab order nor read out; the Open link is the page to use
          box.append(
            h('iframe', {
              src: box.dataset.src!,
              title: box.dataset.title!,
              loading: 'lazy',
              inert: true,
              tabindex: -1,
            }),
          );
        } else if (!isIntersecting) box.replaceChildren();
      }
    },
    { rootMargin: '200px 0px' },
  );
}

export function slideMap(ctx: PageContext<State>): HTMLElement {
  const { t } = ctx;
  const previews = previewObserver();
  return h(
    'section',
    { class: 'card lecturer-map', id: 'slides', 'aria-labelledby': 'slides-heading' },
    h('h2', { id: 'slides-heading', text: t('lecturer.mapHeading') }),
    h('p', { text: t('lecturer.mapIntro') }),
    h('ol', { class: 'slide-map' }, ...SLIDES.map((slide, i) => slideRow(ctx, slide, i + 1, previews))),
  );
}

/** The protocol in words, a host page to copy, and the demo: buttons that send, a log of what comes back. */
export function postMessageApi(ctx: PageContext<State>): HTMLElement {
  const { t } = ctx;
  const src = pageUrl(ctx, 'euler', new URLSearchParams({ conv: 'XYZ', euler: '30,60,20' }), {
    embed: true,
    compact: true,
  });
  const message = (type: string, key: MessageKey) => [
    h('dt', {}, h('code', { text: type })),
    h('dd', { text: t(key) }),
  ];
  const sample = codeBlock(t, { label: t('lecturer.apiSample') });
  sample.set(hostSample(src));

  const frame = h('iframe', { class: 'demo-frame', src, title: t('lecturer.demoFrame'), width: 1024, height: 576 });
  const log = messageLog(t, 'lecturer.log');
  const sent = h('p', { class: 'message-sent', role: 'status' });
  listenTo(frame, (_, line) => log.add(line));
  const send = (key: MessageKey, data: (typeof DEMO_MESSAGES)[keyof typeof DEMO_MESSAGES]) => {
    const button = h('button', { type: 'button', class: 'quiet', text: t(key) });
    button.addEventListener('click', () => {
      frame.contentWindow?.postMessage(data, '*');
      setText(sent, t('lecturer.sent', { message: JSON.stringify(data) }));
    });
    return button;
  };
  return h(
    'section',
    { class: 'card lecturer-api', id: 'api', 'aria-labelledby': 'api-heading' },
    h('h2', { id: 'api-heading', text: t('lecturer.apiHeading') }),
    h('p', { text: t('lecturer.apiIntro') }),
    h(
      'dl',
      { class: 'api-messages' },
      ...message('rotations:set-state', 'lecturer.apiSetState'),
      ...message('rotations:state', 'lecturer.apiState'),
      ...message('rotations:resize', 'lecturer.apiResize'),
      ...message('rotations:error', 'lecturer.apiError'),
      ...message('rotations:key', 'lecturer.apiKey'),
    ),
    h('p', { text: t('lecturer.apiDeck') }),
    sample.el,
    h('h3', { text: t('lecturer.demoHeading') }),
    h(
      'p',
      { class: 'demo-buttons' },
      send('lecturer.sendGood', DEMO_MESSAGES.good),
      send('lecturer.sendPartial', DEMO_MESSAGES.partial),
      send('lecturer.sendBad', DEMO_MESSAGES.bad),
    ),
    sent,
    h('div', { class: 'demo-pair' }, h('div', { class: 'frame-box' }, frame), log.el),
  );
}
