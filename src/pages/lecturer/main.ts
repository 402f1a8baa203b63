import { runPage } from '../../ui/page';
import { h } from '../../ui/dom';
import { meta } from './meta';
import { messages } from './messages';
import { derive, parse, serialize, type Derived, type State } from './state';
import { postMessageApi, slideMap } from './view';
import { embedBuilder } from './controls';

runPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  compactZoom: false, // no 3D view of its own
  mount(ctx) {
    const { t } = ctx;
    document.body.classList.add('lecturer-page');
    const builder = embedBuilder(ctx);
    const contents = h(
      'nav',
      { class: 'card lecturer-contents secondary', 'aria-label': t('lecturer.contents') },
      h(
        'ul',
        {},
        h('li', {}, h('a', { href: '#slides', text: t('lecturer.mapHeading') })),
        h('li', {}, h('a', { href: '#api', text: t('lecturer.apiHeading') })),
        h('li', {}, h('a', { href: '#builder', text: t('lecturer.builderHeading') })),
        h('li', {}, h('a', { href: `../api/?lang=${ctx.lang}`, text: t('lecturer.apiReference') })),
      ),
    );
    ctx.demo.append(contents, slideMap(ctx), builder.el, postMessageApi(ctx));
    // the sections are built after the browser read the URL's #fragment: go there now
    const target = window.location.hash && document.getElementById(decodeURIComponent(window.location.hash.slice(1)));
    if (target) requestAnimationFrame(() => target.scrollIntoView());
    return { update: (state, derived, previous) => builder.update(state, derived, previous) };
  },
});
