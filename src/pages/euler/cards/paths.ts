/**
 * The two paths to another orientation: its angles (typed), t and Play, and how far each path turns the body
 * (the Euler path's angles interpolated, SLERP's the shortest).
 */
import { h, setText } from '../../../ui/dom';
import { eulerAnglesField } from '../../../ui/euler-field';
import { scrubber } from '../../../ui/scrub';
import { middleRangeDeg } from '../../../ui/euler-params';
import { listSeparator } from '../../../i18n';
import { cardSection, type Card } from '../../../ui/card';
import type { FieldAnswer } from '../../../ui/widgets';
import type { PageContext } from '../../../ui/page';
import type { Vec3 } from '../../../math';
import { withTo, type Derived, type State } from '../state';
import { GREEK } from './names';

/**
 * Any angles within ±10000° (as the URL), kept as typed (as the sliders and the URL keep theirs); beyond the
 * sliders' ranges, the field says which canonical angles are the same orientation: the path interpolates the typed
 * ones.
 */
function commitTo(ctx: PageContext<State>, typed: Vec3): FieldAnswer {
  const { t, format } = ctx;
  const { state, changed, canonicalDeg: shown } = withTo(ctx.getState(), typed);
  ctx.setState(state);
  if (!changed) return null;
  const from = format.angles(state.anglesDeg);
  if (changed === 'orientation') {
    const [min, max] = middleRangeDeg(state.convention);
    return {
      note: t('euler.toSameOrientation', {
        typed: format.angles(typed),
        shown: format.angles(shown),
        min: format.angle(min),
        max: format.angle(max),
        from,
      }),
    };
  }
  const changes = typed.flatMap((x, i) =>
    x === shown[i]
      ? []
      : [t('euler.toSameAngle', { name: GREEK[i]!, typed: format.angle(x), shown: format.angle(shown[i]!) })],
  );
  return {
    note: t('euler.toSameAngles', { changes: changes.join(listSeparator(ctx.lang)), from, to: format.angles(typed) }),
  };
}

export function pathsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const toField = eulerAnglesField({
    label: t('euler.to'),
    t,
    lang: ctx.lang,
    digits: format.decimals('angle'),
    angleUnit: ctx.angleUnit,
    onCommit: (typed) => commitTo(ctx, typed),
  });
  // t moves a dot along each path and a frame with each; Play runs the whole path.
  const tScrubber = scrubber({
    t,
    lang: ctx.lang,
    playLabel: t('euler.play'),
    onT: (value) => ctx.setState({ ...ctx.getState(), t: value }),
  });
  const pathEuler = h('p', {});
  const pathSlerp = h('p', {});
  const pathAt = h('p', { class: 'value' });
  return {
    id: 'paths',
    el: cardSection(
      'card secondary',
      'paths-heading',
      t('euler.paths'),
      toField.el,
      tScrubber.el,
      h('div', {}, pathAt, pathEuler, pathSlerp),
    ),
    update(state, d) {
      toField.set(state.toDeg);
      tScrubber.set(state.t);
      const { paths } = d;
      const length = (x: number) => format.number(x, 'length');
      setText(
        pathEuler,
        t('euler.pathEuler', { turn: format.angle(paths.eulerTurnDeg), length: length(paths.eulerTipLength) }),
      );
      setText(
        pathSlerp,
        t('euler.pathSlerp', { turn: format.angle(paths.slerpTurnDeg), length: length(paths.slerpTipLength) }),
      );
      setText(
        pathAt,
        t('euler.at', {
          t: format.number(state.t, 't'),
          euler: format.angle(paths.at.eulerTurnDeg),
          slerp: format.angle(paths.at.slerpTurnDeg),
          apart: format.angle(paths.at.apartDeg),
        }),
      );
    },
  };
}
