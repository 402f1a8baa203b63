/** The same rotation written otherwise: (−n, −θ), θ ± 360°, the canonical pair; buttons that take each. */
import { h, setText } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { vec3 } from '../../../math';
import { otherTurnDeg, withAngle, withOppositeAxis, withOtherTurn, type Derived, type State } from '../state';
import { quietButton } from './inputs';

export function equivalencesCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const presetAngle = (deg: number) =>
    quietButton(t('axis-angle.presetAngle', { angle: format.angle(deg, 'angleWhole') }), () =>
      set((s) => withAngle(s, deg)),
    );
  const otherTurn = quietButton('', () => set(withOtherTurn));
  const sameNote = h('p', {});
  const canonicalNote = h('p', { class: 'value' });
  const el = cardSection(
    'card secondary',
    'aa-same-heading',
    t('axis-angle.equivalences'),
    h('div', {}, sameNote, canonicalNote, h('p', { class: 'explain', text: t('axis-angle.specialCases') })),
    h(
      'div',
      { class: 'segments', role: 'group', 'aria-label': t('axis-angle.presets') },
      presetAngle(0),
      presetAngle(180),
      quietButton(t('axis-angle.useOpposite'), () => set(withOppositeAxis)),
      otherTurn,
    ),
  );
  const tuple = (values: readonly number[]) => format.tuple(values, 'entryFull');
  const angle = (deg: number) => format.angle(deg, 'angleFine');

  return {
    id: 'equivalences',
    el,
    update(state, d) {
      const n = d.n.unit;
      setText(otherTurn, t('axis-angle.useOtherTurn', { angle: format.angle(otherTurnDeg(state.angleDeg)) }));
      setText(
        sameNote,
        t('axis-angle.same', {
          n: tuple(n),
          angle: angle(state.angleDeg),
          minusN: tuple(vec3.scale(n, -1)),
          minusAngle: angle(-state.angleDeg),
          plus: angle(otherTurnDeg(state.angleDeg)),
          diff1: format.magnitude(d.oppositeDiff, 'error'),
          diff2: format.magnitude(d.otherTurnDiff, 'error'),
        }),
      );
      setText(
        canonicalNote,
        d.special === 'identity'
          ? t('axis-angle.canonicalIdentity')
          : t('axis-angle.canonical', {
              n: tuple(d.canonical.axis),
              angle: angle(d.canonical.angleDeg),
              half: format.angle(180, 'angleWhole'),
            }),
      );
    },
  };
}
