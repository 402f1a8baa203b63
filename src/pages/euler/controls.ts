/** Inputs → new states: the convention, α β γ, "go to gimbal lock", the other orientation of the path comparison. */
import { h } from '../../ui/dom';
import { eulerInputs } from '../../ui/euler-inputs';
import { numbersField } from '../../ui/widgets';
import { scrubber } from '../../ui/scrub';
import type { PageContext } from '../../ui/page';
import { middleRangeDeg } from '../../ui/euler-params';
import { formatAngle, listSeparator } from '../../i18n';
import type { Vec3 } from '../../math';
import { atLock, withAngle, withConvention, withLostAxisTurn, withTo, type State } from './state';
import { GREEK, angleTuple } from './view';

export interface Controls {
  readonly angles: HTMLElement;
  readonly paths: HTMLElement;
  readonly tryLost: HTMLElement;
  update(state: State): void;
}

export function createControls(
  ctx: PageContext<State>,
  readouts: { paths: HTMLElement; tryLost: HTMLElement },
): Controls {
  const { t, lang } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const inputs = eulerInputs(
    t,
    lang,
    (c) => set((s) => withConvention(s, c)),
    (i, deg) => set((s) => withAngle(s, i, deg)),
    ctx.angleUnit,
  );
  const lockButton = h('button', { type: 'button', class: 'primary', text: t('euler.lockButton') });
  lockButton.addEventListener('click', () => set(atLock));
  const applyTurn = h('button', { type: 'button', class: 'primary', text: t('euler.tryApply') });
  applyTurn.addEventListener('click', () => set(withLostAxisTurn));
  const angle = (deg: number) => formatAngle(deg, lang, ctx.angleUnit, 1);
  const tuple = (deg: readonly number[]) => angleTuple(deg, lang, ctx.angleUnit);
  const toField = numbersField({
    label: t('euler.to'),
    count: 3,
    t,
    lang,
    digits: 1,
    angleUnit: ctx.angleUnit,
    range: [-1e4, 1e4],
    // any angles within ±10000° (as the URL), kept as typed (as the sliders and the URL keep theirs);
    // beyond the sliders' ranges, the field says which canonical angles are the same orientation: the path interpolates
    // the typed ones
    onCommit: (values) => {
      const typed = values as unknown as Vec3;
      const { state, changed, canonicalDeg: shown } = withTo(ctx.getState(), typed);
      ctx.setState(state);
      if (!changed) return null;
      const from = tuple(state.anglesDeg);
      if (changed === 'orientation') {
        const [min, max] = middleRangeDeg(state.convention);
        return {
          note: t('euler.toSameOrientation', {
            typed: tuple(typed),
            shown: tuple(shown),
            min: angle(min),
            max: angle(max),
            from,
          }),
        };
      }
      const changes = typed.flatMap((x, i) =>
        x === shown[i] ? [] : [t('euler.toSameAngle', { name: GREEK[i]!, typed: angle(x), shown: angle(shown[i]!) })],
      );
      return { note: t('euler.toSameAngles', { changes: changes.join(listSeparator(lang)), from, to: tuple(typed) }) };
    },
  });
  // t moves a dot along each path and a frame with each; Play runs the whole path.
  const tScrubber = scrubber({ t, lang, playLabel: t('euler.play'), onT: (value) => set((s) => ({ ...s, t: value })) });
  return {
    angles: h(
      'section',
      { class: 'card', 'aria-labelledby': 'angles-heading' },
      h('h2', { id: 'angles-heading', text: t('shared.eulerAngles') }),
      ...inputs.elements,
      lockButton,
    ),
    paths: h(
      'section',
      { class: 'card secondary', 'aria-labelledby': 'paths-heading' },
      h('h2', { id: 'paths-heading', text: t('euler.paths') }),
      toField.el,
      tScrubber.el,
      readouts.paths,
    ),
    tryLost: h(
      'section',
      { class: 'card secondary', 'aria-labelledby': 'try-heading' },
      h('h2', { id: 'try-heading', text: t('euler.try') }),
      readouts.tryLost,
      applyTurn,
    ),
    update(state) {
      inputs.update(state.convention, state.anglesDeg);
      toField.set(state.toDeg);
      tScrubber.set(state.t);
    },
  };
}
