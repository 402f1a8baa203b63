/** The gallery at `/`: the lecture pages from the registry (src/catalog.ts), by part, with the exercises' progress. */
import { detectLang, LANGS, translator } from './i18n';
import { h } from './ui/dom';
import { pageHref } from './ui/links';
import { registry } from './catalog';
import { ORDER } from './exercises/order'; // alone: the engine (and its expression parser) loads on the exercises page only
import { percentText, progressStore, resetButton } from './ui/progress';
import { rememberedDisplay, shownDisplay } from './ui/display';
import { keepSiteOffline } from './ui/offline';
import { GALLERY_PICTURE, PICTURE_ALT, pictureFile } from './gallery-pictures';
import './ui/styles.css';

const params = new URLSearchParams(window.location.search);
const lang = detectLang(params.get('lang'), navigator.languages ?? [navigator.language]);
const t = translator(lang);
document.documentElement.lang = lang;
document.title = t('site.title');
// the display the pages' header switch remembered (or the URL's): the lecture hall sees the gallery as it sees them
document.body.classList.toggle(
  'projector',
  shownDisplay(params.get('display'), rememberedDisplay(), false) === 'projector',
);

/** The exercises card: how many are solved in this browser, the score (best of each), and a reset that asks first. */
function exercisesProgress(): HTMLElement {
  const store = progressStore();
  const line = h('p', { class: 'ex-progress' });
  const score = h('p', { class: 'ex-progress ex-score-all' }); // partial credit (issue 27): the best of each
  const show = () => {
    line.textContent = t('exercises.progressAll', { solved: store.solvedCount(ORDER), total: ORDER.length });
    score.textContent = t('exercises.scoreAll', { percent: percentText(store.meanBestScore(ORDER), lang) });
  };
  show();
  return h(
    'div',
    { class: 'ex-progress-row' },
    line,
    score,
    resetButton(
      { reset: t('exercises.reset'), confirm: t('exercises.resetConfirm'), done: t('exercises.resetDone') },
      () => {
        store.reset();
        show();
      },
    ),
  );
}

/**
 * A page's picture (issue 27), shown above its title (CSS order; after it in the DOM, so that a screen reader meets
 * the title first): lazy, decoded off the main thread, its size given (no layout shift). The offline files have none
 * (they are single pages, without public/).
 */
function picture(pageId: string): HTMLElement | null {
  const alt = PICTURE_ALT[pageId];
  if (import.meta.env.MODE === 'offline' || alt === undefined) return null;
  return h('img', {
    class: 'gallery-picture',
    loading: 'lazy', // before src: the fetch waits for the card to come near the window
    decoding: 'async',
    width: GALLERY_PICTURE.width,
    height: GALLERY_PICTURE.height,
    alt: t(alt),
    src: pictureFile(pageId),
  });
}

const parts = registry.parts.map((part) =>
  h(
    'section',
    { class: 'part', 'aria-labelledby': `part-${part.pages[0]!.id}` },
    h('h2', { id: `part-${part.pages[0]!.id}`, text: t(part.title) }),
    h(
      'ul',
      { class: 'gallery' },
      ...part.pages.map((meta) =>
        h(
          'li',
          {},
          h('h3', {}, h('a', { href: pageHref(meta.id, lang), text: t(meta.title) })),
          picture(meta.id),
          h('p', { text: t(meta.goal) }),
          h('p', { class: 'section', text: t('gallery.lecture', { section: t(meta.section) }) }),
          meta.id === 'exercises' ? exercisesProgress() : null,
        ),
      ),
    ),
  ),
);

document.body.append(
  h(
    'header',
    { class: 'site-header' },
    h('h1', { text: t('site.title') }),
    h(
      'nav',
      { class: 'languages', 'aria-label': t('site.language') },
      ...LANGS.map((l) =>
        h('a', {
          class: 'lang',
          href: `?lang=${l}`,
          hreflang: l,
          lang: l,
          'aria-current': l === lang ? 'true' : undefined,
          text: l.toUpperCase(),
        }),
      ),
    ),
  ),
  h(
    'main',
    {},
    h('p', { class: 'goal', text: t('site.tagline') }),
    ...parts,
    h(
      'section',
      { class: 'part', 'aria-labelledby': 'part-lecturers' },
      h('h2', { id: 'part-lecturers', text: t('gallery.forLecturers') }),
      h(
        'ul',
        { class: 'gallery' },
        h(
          'li',
          {},
          h('h3', {}, h('a', { href: pageHref('lecturer', lang), text: t('gallery.lecturerTitle') })),
          picture('lecturer'),
          h('p', { text: t('gallery.lecturerGoal') }),
        ),
        // TypeDoc's pages (English only) are part of the hosted site, not of the offline files
        import.meta.env.MODE === 'offline'
          ? null
          : h(
              'li',
              {},
              h('h3', {}, h('a', { href: './api/', hreflang: 'en', text: t('gallery.apiTitle') })),
              h('p', { text: t('gallery.apiGoal') }),
            ),
      ),
    ),
  ),
  h('footer', { class: 'site-footer' }, h('p', { text: t('site.footer') })),
);
// issue 27: every page kept for offline use once the gallery is idle
keepSiteOffline({ t, rootHref: './', quiet: window.parent !== window });
// the gallery has no 3D view to mark its first frame: the first one that shows the cards (read by `npm run bench`)
requestAnimationFrame(() => setTimeout(() => performance.mark('first-frame')));
