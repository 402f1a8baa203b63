/** A small turn about the direction the angles control least (the lost axis at the lock): what it asks of them. */
import { h, setText } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { TRY_DEG, withLostAxisTurn, type Derived, type State } from '../state';

const TRY_VERDICT = { locked: 'euler.tryLocked', near: 'euler.tryNear', free: 'euler.tryFree' } as const;

export function tryLostCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const tryIntro = h('p', {});
  const tryRates = h('p', { class: 'value' });
  const tryExact = h('p', { class: 'value', role: 'status' });
  const tryVerdict = h('p', { class: 'explain' });
  const applyTurn = h('button', { type: 'button', class: 'primary', text: t('euler.tryApply') });
  applyTurn.addEventListener('click', () => ctx.setState(withLostAxisTurn(ctx.getState())));
  return {
    id: 'try-lost',
    el: cardSection(
      'card secondary',
      'try-heading',
      t('euler.try'),
      h('div', {}, tryIntro, tryRates, tryExact, tryVerdict),
      applyTurn,
    ),
    update(_state, d) {
      const lost = d.lostAxis;
      const turn = format.angle(TRY_DEG);
      setText(
        tryIntro,
        t(d.locked ? 'euler.tryIntroLocked' : 'euler.tryIntro', { deg: turn, axis: format.tuple(lost.axis, 'entry') }),
      );
      // σ_min is the one whose scale matters: the rates are of size 1/σ_min
      if (lost.rates) {
        const [a, b, c] = lost.rates.map((x) => format.number(x, 'rate'));
        const inverse = format.magnitude(1 / d.sigma[2], 'magnitude');
        setText(tryRates, t('euler.tryRates', { a: a!, b: b!, c: c!, inverse }));
      } else {
        setText(tryRates, t('euler.tryRatesNone', { sigma: format.magnitude(d.sigma[2], 'magnitude') }));
      }
      setText(
        tryExact,
        t('euler.tryExact', { deg: turn, angles: format.angles(lost.turnedDeg), jump: format.angle(lost.jumpDeg) }),
      );
      setText(tryVerdict, t(TRY_VERDICT[lost.verdict], { deg: turn }));
    },
  };
}
