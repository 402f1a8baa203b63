/**
 * The kit's contents: links to its sections and to the API reference; it takes the reader to the URL's #section.
 * The offline files have no API reference (TypeDoc's pages come with the hosted site): there, a line says so.
 */
import { h } from '../../ui/dom';
import type { Card } from '../../ui/card';
import type { PageContext } from '../../ui/page';
import type { Derived, State } from './state';

const OFFLINE = import.meta.env.MODE === 'offline';

export function contentsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const el = h(
    'nav',
    { class: 'card lecturer-contents secondary', 'aria-label': t('lecturer.contents') },
    h(
      'ul',
      {},
      h('li', {}, h('a', { href: '#slides', text: t('lecturer.mapHeading') })),
      h('li', {}, h('a', { href: '#api', text: t('lecturer.apiHeading') })),
      h('li', {}, h('a', { href: '#builder', text: t('lecturer.builderHeading') })),
      h(
        'li',
        {},
        OFFLINE
          ? h('span', { class: 'lecturer-api-offline', text: t('lecturer.apiReferenceOffline') })
          : h('a', { href: `../api/?lang=${ctx.lang}`, text: t('lecturer.apiReference') }),
      ),
    ),
  );
  return {
    id: 'contents',
    el,
    update(_state, _derived, previous) {
      if (previous) return;
      // the sections are built after the browser read the URL's #fragment: go there now that they are in the page
      const target = window.location.hash && document.getElementById(decodeURIComponent(window.location.hash.slice(1)));
      if (target) requestAnimationFrame(() => target.scrollIntoView());
    },
  };
}
