/**
 * Beyond the slide: Shoemake's original ArcBall (the page's Shoemake mode, and the surface it projects on), and what
 * three.js's ArcballControls and TrackballControls do, each named by a link to its documentation.
 */
import { h } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { MessageKey } from '../../../i18n';
import type { Derived, State } from '../state';

const DOCS = 'https://threejs.org/docs/#examples/en/controls/';

export function beyondCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  // the class name, linked to its page, starts the sentence in both languages
  const control = (name: string, key: MessageKey) => h('p', {}, h('a', { href: `${DOCS}${name}`, text: name }), t(key));
  const el = cardSection(
    'card secondary',
    'arcball-beyond-heading',
    t('arcball.beyond'),
    h('p', { text: t('arcball.shoemake') }),
    h('p', { text: t('arcball.shoemakeSurface') }),
    control('ArcballControls', 'arcball.threeArcball'),
    control('TrackballControls', 'arcball.threeTrackball'),
  );
  return { id: 'beyond', el };
}
