/** R_{q1 q2} = R_{q1} ∘ R_{q2}, step by step on v, and the other order. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import type { MessageKey } from '../../../i18n';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, State, VectorOrder } from '../state';
import { card, line, quaternionFormats } from './parts';
import { COMPOSITION_TEX } from './tex';

const OTHER_ORDER: Readonly<Record<VectorOrder, MessageKey>> = {
  other: 'quaternions.stepOther',
  same: 'quaternions.stepOtherSameV',
  zero: 'quaternions.stepOtherZero',
};

export function compositionCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const { tuple, magnitude } = quaternionFormats(ctx.format);
  const compositionFormula = formula();
  compositionFormula.set(COMPOSITION_TEX);
  const stepR2 = line(),
    stepR1 = line(),
    stepProduct = line(),
    stepOther = line(),
    matrixCheck = line();
  const el = card(
    'composition-heading',
    t('quaternions.composition'),
    h('p', { text: t('quaternions.compositionIntro') }),
    compositionFormula.el,
    stepR2,
    stepR1,
    stepProduct,
    stepOther,
    matrixCheck,
  );
  return {
    id: 'composition',
    el,
    update(_state, d) {
      const c = d.composition;
      setText(stepR2, t('quaternions.stepR2', { value: tuple(c.R2v) }));
      setText(stepR1, t('quaternions.stepR1', { value: tuple(c.R1R2v) }));
      setText(stepProduct, t('quaternions.stepProduct', { value: tuple(c.p12v) }));
      setText(
        stepOther,
        t(d.claims.order === 'neither' ? OTHER_ORDER[d.claims.vector] : 'quaternions.stepOtherCommute', {
          value: tuple(c.R2R1v),
          distance: magnitude(d.claims.vectorDistance),
        }),
      );
      setText(
        matrixCheck,
        t('quaternions.matrixCheck', { error: magnitude(c.matrixError), order: magnitude(c.orderDifference) }),
      );
    },
  };
}
