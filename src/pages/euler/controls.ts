/** Inputs → new states: the convention, α β γ, "go to gimbal lock", the other orientation of the path comparison. */
import { euler, type EulerConvention } from '../../math';
import { h } from '../../ui/dom';
import { angleSlider, numbersField, select } from '../../ui/widgets';
import type { PageContext } from '../../ui/page';
import { atLock, middleRangeDeg, withAngle, withConvention, type State } from './state';

const GREEK = ['α', 'β', 'γ'] as const;

export interface Controls {
  readonly angles: HTMLElement;
  readonly paths: HTMLElement;
  readonly tryLost: HTMLElement;
  update(state: State): void;
}

export function createControls(ctx: PageContext<State>, readouts: { paths: HTMLElement; tryLost: HTMLElement }): Controls {
  const { t, lang } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const conventionSelect = select<EulerConvention>(t('rep.convention'),
    euler.CONVENTIONS.map((c) => ({ value: c, text: c, group: c === c.toUpperCase() ? 'intrinsic' : 'extrinsic' })),
    (c) => set((s) => withConvention(s, c)));
  const sliders = GREEK.map((name, i) =>
    angleSlider({ label: name, name, minDeg: -180, maxDeg: 180, t, lang, onInput: (deg) => set((s) => withAngle(s, i as 0 | 1 | 2, deg)) }));
  const lockButton = h('button', { type: 'button', class: 'primary', text: t('euler.lockButton') });
  lockButton.addEventListener('click', () => set(atLock));
  const toField = numbersField({
    label: t('euler.to'), count: 3, t, lang, digits: 1,
    onCommit: (values) => {
      const [lo, hi] = middleRangeDeg(ctx.getState().convention);
      if (Math.abs(values[0]!) > 180 || Math.abs(values[2]!) > 180 || values[1]! < lo || values[1]! > hi) {
        return t('input.outOfRange', { value: values.join(', '), min: `(−180, ${lo}, −180)`, max: `(180, ${hi}, 180)` });
      }
      set((s) => ({ ...s, toDeg: [values[0]!, values[1]!, values[2]!] }));
      return null;
    },
  });
  let lastConvention: EulerConvention | undefined;
  return {
    angles: h('section', { class: 'card', 'aria-labelledby': 'angles-heading' },
      h('h2', { id: 'angles-heading', text: t('rep.euler') }), conventionSelect.el, ...sliders.map((s) => s.el), lockButton),
    paths: h('section', { class: 'card', 'aria-labelledby': 'paths-heading' },
      h('h2', { id: 'paths-heading', text: t('euler.paths') }), toField.el, readouts.paths),
    tryLost: h('section', { class: 'card', 'aria-labelledby': 'try-heading' },
      h('h2', { id: 'try-heading', text: t('euler.try') }), readouts.tryLost),
    update(state) {
      conventionSelect.set(state.convention);
      if (state.convention !== lastConvention) {
        const [lo, hi] = middleRangeDeg(state.convention);
        sliders[1]!.setRange(lo, hi);
        lastConvention = state.convention;
      }
      sliders.forEach((s, i) => s.set(state.anglesDeg[i]!));
      toField.set(state.toDeg);
    },
  };
}
