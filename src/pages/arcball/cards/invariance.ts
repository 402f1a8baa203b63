/** No preferred axis: the same move p₁ → p₂ from q and from q turned about x turns both by the same rotation. */
import { h, setText } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { DEG } from '../../../math';
import { SECOND_START_DEG, type Derived, type Residual, type State } from '../state';

export function invarianceCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const note = h('p', { class: 'value' });
  const el = cardSection(
    'card secondary',
    'arcball-invariance-heading',
    t('arcball.invariance'),
    h('p', {
      class: 'explain',
      text: t('arcball.invarianceIntro', { angle: format.angle(SECOND_START_DEG, 'angleWhole') }),
    }),
    note,
  );
  const turnText = (r: Residual) =>
    r.axis
      ? t('arcball.turnAbout', {
          angle: format.angle(r.angleRad / DEG, 'angleFine'),
          axis: format.tuple(r.axis, 'entryFull'),
        })
      : t('arcball.turnNone');
  return {
    id: 'invariance',
    el,
    update(_state, d) {
      const [a, b] = d.invariance.residuals;
      const diff = format.magnitude(d.invariance.difference, 'error');
      setText(note, t('arcball.invarianceResult', { turn1: turnText(a), turn2: turnText(b), diff }));
    },
  };
}
