/** Inputs → new states: the convention, α β γ, "go to gimbal lock", the other orientation of the path comparison. */
import { h } from '../../ui/dom';
import { eulerInputs } from '../../ui/euler-inputs';
import { numbersField, slider } from '../../ui/widgets';
import { playback } from '../../ui/playback';
import type { PageContext } from '../../ui/page';
import { canonicalAnglesDeg, wrapDeg } from '../../ui/euler-params';
import { atLock, withAngle, withConvention, withLostAxisTurn, type State } from './state';

export interface Controls {
  readonly angles: HTMLElement;
  readonly paths: HTMLElement;
  readonly tryLost: HTMLElement;
  update(state: State): void;
}

export function createControls(ctx: PageContext<State>, readouts: { paths: HTMLElement; tryLost: HTMLElement }): Controls {
  const { t, lang } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const inputs = eulerInputs(t, lang, (c) => set((s) => withConvention(s, c)), (i, deg) => set((s) => withAngle(s, i, deg)), ctx.angleUnit);
  const lockButton = h('button', { type: 'button', class: 'primary', text: t('euler.lockButton') });
  lockButton.addEventListener('click', () => set(atLock));
  const applyTurn = h('button', { type: 'button', class: 'primary', text: t('euler.tryApply') });
  applyTurn.addEventListener('click', () => set(withLostAxisTurn));
  const toField = numbersField({
    label: t('euler.to'), count: 3, t, lang, digits: 1,
    // any finite angles, kept as the same orientation's canonical angles (as the sliders and the URL do)
    onCommit: (values) => {
      set((s) => ({ ...s, toDeg: canonicalAnglesDeg([wrapDeg(values[0]!), wrapDeg(values[1]!), wrapDeg(values[2]!)], s.convention) }));
      return null;
    },
  });
  // t moves a dot along each path; Play runs it to the other orientation (in still steps for reduced motion).
  const tSlider = slider({ label: t('euler.t'), name: 't', min: 0, max: 1, step: 0.01, unit: '', digits: 2, t, lang, onInput: (value) => {
    player.stop();
    set((s) => ({ ...s, t: value }));
  } });
  const playButton = h('button', { type: 'button', class: 'primary', text: t('euler.play') });
  const player = playback({
    durationMs: 2500,
    onValue: (value) => set((s) => ({ ...s, t: value })),
    onPlaying: (playing) => void (playButton.textContent = t(playing ? 'euler.stop' : 'euler.play')),
  });
  playButton.addEventListener('click', () => (player.playing ? player.stop() : player.start(ctx.getState().t)));
  return {
    angles: h('section', { class: 'card', 'aria-labelledby': 'angles-heading' },
      h('h2', { id: 'angles-heading', text: t('rep.euler') }), ...inputs.elements, lockButton),
    paths: h('section', { class: 'card secondary', 'aria-labelledby': 'paths-heading' },
      h('h2', { id: 'paths-heading', text: t('euler.paths') }), toField.el, tSlider.el, playButton, readouts.paths),
    tryLost: h('section', { class: 'card secondary', 'aria-labelledby': 'try-heading' },
      h('h2', { id: 'try-heading', text: t('euler.try') }), readouts.tryLost, applyTurn),
    update(state) {
      inputs.update(state.convention, state.anglesDeg);
      toField.set(state.toDeg);
      tSlider.set(state.t);
    },
  };
}
