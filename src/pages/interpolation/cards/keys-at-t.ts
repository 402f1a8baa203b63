/** Many keys, under the view: piecewise SLERP and SQUAD at t side by side, their quaternions and speeds. */
import { h, setText } from '../../../ui/dom';
import { methodTag } from '../../../ui/palette';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { KEY_METHODS, type Derived, type KeyMethod, type State } from '../state';
import { KEY_METHOD_COLOUR, KEY_METHOD_NAME } from './methods';

const COMPONENTS = ['x', 'y', 'z', 'w'] as const;

export function keysAtT(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const caption = h('caption', {});
  const row = () => ({ q: COMPONENTS.map(() => h('td', { class: 'value' })), speed: h('td', { class: 'value' }) });
  const cells: Record<KeyMethod, ReturnType<typeof row>> = { keySlerp: row(), squad: row() };
  const speedUnitShort = ctx.angleUnit === 'rad' ? 'rad/t' : '°/t';
  const table = h(
    'table',
    { class: 'interp-methods interp-keys' },
    caption,
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col', text: t('interpolation.method') }),
        ...COMPONENTS.map((c) => h('th', { scope: 'col', text: c })),
        h('th', { scope: 'col', text: t('interpolation.speed', { unit: speedUnitShort }) }),
      ),
    ),
    h(
      'tbody',
      {},
      ...KEY_METHODS.map((m) =>
        h(
          'tr',
          { 'data-method': m },
          h('th', { scope: 'row' }, methodTag(t(KEY_METHOD_NAME[m]), KEY_METHOD_COLOUR[m])),
          ...cells[m].q,
          cells[m].speed,
        ),
      ),
    ),
  );
  const apart = h('p', { class: 'explain' });
  const el = h('div', { class: 'interp-keys-at' }, table, apart);
  return {
    id: 'keys-at-t',
    el,
    update(state, { keys }) {
      el.hidden = keys === null;
      if (keys === null) return;
      const from = Math.min(Math.floor(state.t), keys.n - 2);
      setText(caption, t('interpolation.keysAt', { t: format.number(state.t, 't'), from, to: from + 1 }));
      for (const m of KEY_METHODS) {
        keys.at.q[m].forEach((x, i) => setText(cells[m].q[i]!, format.number(x, 'entryFull')));
        setText(cells[m].speed, format.angleNumber(keys.at.speedDeg[m]));
      }
      setText(
        apart,
        t('interpolation.keysApart', { t: format.number(state.t, 't'), angle: format.angle(keys.at.apartDeg) }),
      );
    },
  };
}
