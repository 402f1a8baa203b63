/** The shortest path: the check, q1 · q2 and both ways round, the one SLERP takes, and the code behind it. */
import { h, setText } from '../../../ui/dom';
import { checkbox } from '../../../ui/widgets';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, State } from '../state';

export function shortestCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const shortestBox = checkbox(t('interpolation.shortest'), (checked) =>
    ctx.setState({ ...ctx.getState(), shortest: checked }),
  );
  const dotLine = h('p', { class: 'value' });
  const bothWays = h('p', {});
  const takenWay = h('p', { class: 'warning', role: 'status' });
  const minusDet = h('p', { class: 'value' });
  const readout = h(
    'div',
    {},
    dotLine,
    bothWays,
    takenWay,
    h('pre', {
      class: 'code',
      'aria-label': t('interpolation.codeLabel'),
      text: 'if dot(q1, q2) < 0:\n    q2 = −q2\nq(t) = SLERP(q1, q2, t)',
    }),
    h('p', { class: 'explain', text: t('interpolation.minusQ') }),
    h('p', { class: 'explain', text: t('interpolation.notAffected') }),
    minusDet,
  );
  return {
    id: 'shortest',
    el: cardSection(
      'card secondary',
      'interp-shortest-heading',
      t('interpolation.shortestHeading'),
      shortestBox.el,
      readout,
    ),
    update(state, { ends }) {
      shortestBox.set(state.shortest);
      const theta = format.angle(ends.thetaDeg);
      const long = format.angle(360 - ends.thetaDeg);
      // a q1 · q2 that 4 decimals would show as 0 is shown in × 10ⁿ form: its sign decides the sentences below
      setText(
        dotLine,
        t('interpolation.dot', {
          dot: format.number(ends.dot, 'entryFull', 'scientific'),
          q1: format.tuple(ends.q1, 'entryFull'),
          q2: format.tuple(ends.q2, 'entryFull'),
        }),
      );
      setText(
        bothWays,
        ends.shortAlready ? t('interpolation.oneWay', { theta }) : t('interpolation.bothWays', { long, theta }),
      );
      const taken = ends.way === 'short' ? 'interpolation.takesShort' : 'interpolation.takesLong';
      setText(takenWay, ends.way === null ? '' : t(taken, { long, theta }));
      setText(minusDet, t('interpolation.minusDet', { det: format.number(ends.minusR2Det, 'det') }));
    },
  };
}
