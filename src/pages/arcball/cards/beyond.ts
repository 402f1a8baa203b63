/** Beyond the slide: Shoemake's original ArcBall, and three.js's TrackballControls and ArcballControls. */
import { h } from '../../../ui/dom';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, State } from '../state';

export function beyondCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const el = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'arcball-beyond-heading' },
    h('h2', { id: 'arcball-beyond-heading', text: t('arcball.beyond') }),
    h('p', { text: t('arcball.shoemake') }),
    h('p', { text: t('arcball.three') }),
  );
  return { id: 'beyond', el };
}
