/** q and −q: the same rotation; −R is no rotation. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat3 } from '../../../math';
import type { Derived, State } from '../state';
import { card, line, quaternionFormats } from './parts';

export function negationCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, angleUnit, format } = ctx;
  const { quatText, angle, magnitude } = quaternionFormats(format);
  const minusLine = line(),
    sameR = h('p', {});
  const minusRFormula = formula();
  const minusRNote = h('p', { text: t('quaternions.minusRNote') });
  const el = card(
    'negation-heading',
    t('quaternions.negation'),
    minusLine,
    sameR,
    h('p', { text: t('quaternions.minusR') }),
    minusRFormula.el,
    minusRNote,
  );
  return {
    id: 'negation',
    el,
    update(_state, d) {
      const n = d.negation;
      setText(
        minusLine,
        t('quaternions.minus', {
          value: quatText(n.minus),
          angle: angle(d.angle1Deg),
          minusAngle: angle(n.angleDeg),
          otherAngle: angle(-n.angleDeg),
          full: angleUnit === 'deg' ? '360°' : '2π',
        }),
      );
      setText(sameR, t('quaternions.sameR', { value: magnitude(n.sameR) }));
      minusRFormula.set(
        `-R(q_1) = ${format.texMatrix(mat3.toRows(n.minusR), 'entryFull')},\\quad \\det(-R) = ${format.tex(n.minusRDeterminant, 'entryFull')}`,
      );
    },
  };
}
