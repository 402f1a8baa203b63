/** Beyond the slide: Shoemake's original ArcBall, and three.js's TrackballControls and ArcballControls. */
import { h } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, State } from '../state';

export function beyondCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const el = cardSection(
    'card secondary',
    'arcball-beyond-heading',
    t('arcball.beyond'),
    h('p', { text: t('arcball.shoemake') }),
    h('p', { text: t('arcball.three') }),
  );
  return { id: 'beyond', el };
}
