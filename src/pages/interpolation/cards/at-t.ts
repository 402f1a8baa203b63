/** Under the view: t and Play, each method at t in one row (its name in its colour), a jump, and M(t)'s verdict. */
import { h, setText } from '../../../ui/dom';
import { scrubber } from '../../../ui/scrub';
import { methodTag } from '../../../ui/palette';
import { cardGroup, type Card } from '../../../ui/card';
import type { MessageKey } from '../../../i18n';
import type { PageContext } from '../../../ui/page';
import { METHODS, perMethod, tMaxOf, type Derived, type State } from '../state';
import { METHOD_COLOUR, METHOD_LABEL, METHOD_NAME } from './methods';
import { methodsScene } from './scene';
import { keysAtT } from './keys-at-t';

/** The table of the methods at t: the angle turned so far, the speed, the whole turn. */
function methodsTable(ctx: PageContext<State>) {
  const { t } = ctx;
  const rows = perMethod((m) => {
    const cells = {
      angle: h('td', { class: 'value' }),
      speed: h('td', { class: 'value' }),
      turn: h('td', { class: 'value' }),
    };
    const row = h(
      'tr',
      {},
      h('th', { scope: 'row' }, methodTag(t(METHOD_LABEL[m]), METHOD_COLOUR[m])),
      cells.angle,
      cells.speed,
      cells.turn,
    );
    return { row, ...cells };
  });
  const caption = h('caption', { class: 'sr-only' }); // the t field above says it to the eye
  const column = (key: MessageKey, vars?: Record<string, string>) => h('th', { scope: 'col', text: t(key, vars) });
  const speedUnitShort = ctx.angleUnit === 'rad' ? 'rad/t' : '°/t';
  const el = h(
    'table',
    { class: 'interp-methods' },
    caption,
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        column('interpolation.method'),
        column('interpolation.angleFromStart'),
        column('interpolation.speed', { unit: speedUnitShort }),
        column('interpolation.totalTurn'),
      ),
    ),
    h('tbody', {}, ...METHODS.map((m) => rows[m].row)),
  );
  return { el, caption, rows };
}

function atTReadout(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const tScrubber = scrubber({
    t,
    lang: ctx.lang,
    playLabel: t('interpolation.play'),
    onT: (value) => ctx.setState({ ...ctx.getState(), t: value }),
  });
  const table = methodsTable(ctx);
  const matrixAtT = h('p', { class: 'explain matrix-at' }); // a compact embed leaves it to the picture
  const jumpNote = h('p', { class: 'explain' });
  const keys = keysAtT(ctx); // many keys: their two methods instead of the four
  const undefinedOr = (x: number | null, f: (x: number) => string) =>
    x === null ? t('interpolation.undefined') : f(x);
  return {
    id: 'at-t',
    el: h('div', { class: 'card' }, h('div', {}, tScrubber.el), table.el, jumpNote, matrixAtT, keys.el),
    update(state, derived) {
      const { at, curves } = derived;
      tScrubber.setRange(tMaxOf(state), t(state.keysDeg ? 'interpolation.keysPlay' : 'interpolation.play'));
      tScrubber.set(state.t);
      keys.update!(state, derived, undefined);
      const keyMode = derived.keys !== null;
      for (const el of [table.el, matrixAtT]) el.hidden = keyMode;
      if (keyMode) return void (jumpNote.hidden = true);
      setText(table.caption, t('interpolation.atT', { t: format.number(state.t, 't') }));
      for (const m of METHODS) {
        const r = table.rows[m];
        setText(
          r.angle,
          undefinedOr(at.angleDeg[m], (x) => format.angle(x)),
        );
        setText(
          r.speed,
          undefinedOr(at.speedDeg[m], (x) => format.angleNumber(x)),
        );
        setText(r.turn, format.angle(curves.totalTurnDeg[m]));
      }
      const jumps = METHODS.flatMap((m) => {
        const jump = curves.jump[m];
        if (jump === null) return [];
        const [from, to] = [format.number(jump.fromT, 't'), format.number(jump.toT, 't')];
        return [t('interpolation.jump', { method: t(METHOD_NAME[m]), jump: format.angle(jump.turnDeg), from, to })];
      });
      setText(jumpNote, jumps.join(' '));
      jumpNote.hidden = jumps.length === 0;
      setText(
        matrixAtT,
        t(at.isRotation ? 'interpolation.matrixNoteRotation' : 'interpolation.matrixNote', {
          det: format.number(at.det, 'det'),
          error: format.magnitude(at.orthogonalityError, 'magnitude'),
        }),
      );
    },
  };
}

/** The stage: the four bodies, and the methods at t under them. */
export function methodsCard(ctx: PageContext<State>): Card<State, Derived> {
  const view = methodsScene(ctx);
  const readout = atTReadout(ctx);
  return cardGroup('stage', h('div', { class: 'stage' }, view.el, readout.el), [view, readout]);
}
