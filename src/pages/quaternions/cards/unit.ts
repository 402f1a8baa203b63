/** Unit or not: q v q* with a non-unit q scales v by ‖q‖². */
import { h, setText } from '../../../ui/dom';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, State } from '../state';
import { card, line, quaternionFormats } from './parts';

export function unitCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const { tuple, quatText, norm } = quaternionFormats(ctx.format);
  const unitNote = h('p', {});
  const unitNumbers = line();
  const el = card(
    'unit-heading',
    t('quaternions.unit'),
    unitNote,
    unitNumbers,
    h('p', { class: 'explain', text: t('quaternions.unitWhy') }),
  );
  return {
    id: 'unit',
    el,
    update(state, d) {
      const s = d.scaling;
      setText(
        unitNote,
        s.typed
          ? t('quaternions.unitTyped', { norm: norm(d.norm1), typed: quatText(state.q1) })
          : t('quaternions.unitExample', { q: quatText(s.q) }),
      );
      setText(
        unitNumbers,
        t('quaternions.unitNumbers', {
          result: tuple(s.result),
          factor: norm(s.normSquared),
          rotated: tuple(s.rotated),
        }),
      );
    },
  };
}
