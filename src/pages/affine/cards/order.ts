/** The order of operations in M(t) = T(p(t)) R(t) D(t), and where the transforms page shows it. */
import { h } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { siblingHref } from '../../../ui/links';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, State } from '../state';

export function orderCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang, angleUnit } = ctx;
  const orderFormula = formula();
  orderFormula.set(
    '\\begin{aligned}M(t) &= T(p(t))\\,R(t)\\,D(t)\\\\ M(t)\\,x &= p(t) + R(t)\\,\\big(D(t)\\,x\\big)\\end{aligned}',
  );
  const transformsLink = h('a', { href: siblingHref('transforms', lang, angleUnit), text: t('affine.transformsLink') });
  return {
    id: 'order',
    el: cardSection(
      'card secondary',
      'order-heading',
      t('affine.orderHeading'),
      orderFormula.el,
      h('p', { text: t('affine.order') }),
      h('p', { class: 'explain' }, t('affine.orderLink'), ' ', transformsLink),
    ),
  };
}
