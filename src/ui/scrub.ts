/**
 * The parameter t ∈ [0, 1] of an interpolation: a slider with its field, and a Play button that runs
 * t from 0 to 1 (smoothly, or in still steps when the reader asked for reduced motion). Every page
 * that interpolates uses this one, so they look and behave alike.
 */
import { h } from './dom';
import { playback } from './playback';
import { slider } from './widgets';
import { DECIMALS, type Lang, type Translate } from '../i18n';

export interface Scrubber {
  readonly el: HTMLElement;
  /** Shows the state's t (no callback). */
  set(t: number): void;
  stop(): void;
  /** t from 0 to `max` (many keys: n − 1), Play running over all of it, and what Play says. */
  setRange(max: number, playLabel: string): void;
}

export function scrubber(o: {
  t: Translate;
  lang: Lang;
  /** What Play runs, e.g. "Play both paths". */
  playLabel: string;
  /** The slider's name on screen, when "t" already names something else on the page (the lecture's translation t). */
  label?: string;
  durationMs?: number;
  onT: (t: number) => void;
}): Scrubber {
  const tSlider = slider({
    label: o.label ?? o.t('shared.t'),
    name: 't',
    min: 0,
    max: 1,
    step: 0.01,
    unit: '',
    digits: DECIMALS.t,
    t: o.t,
    lang: o.lang,
    onInput: (value) => {
      player.stop();
      o.onT(value);
    },
  });
  const playButton = h('button', { type: 'button', class: 'primary', text: o.playLabel });
  const range = { max: 1, playLabel: o.playLabel }; // playback runs u ∈ [0, 1]: t = u · max
  const player = playback({
    durationMs: o.durationMs ?? 2500,
    onValue: (u) => o.onT(Math.min(1, Math.max(0, u)) * range.max), // a frame stamped before the start gives u < 0
    onPlaying: (playing) => void (playButton.textContent = playing ? o.t('shared.stop') : range.playLabel),
  });
  playButton.addEventListener('click', () => (player.playing ? player.stop() : player.start(0)));
  return {
    el: h('div', { class: 'scrubber' }, tSlider.el, playButton),
    set: (t) => tSlider.set(t),
    stop: () => player.stop(),
    setRange(max, playLabel) {
      if (max === range.max && playLabel === range.playLabel) return;
      range.max = max;
      range.playLabel = playLabel;
      tSlider.setRange(0, max);
      if (!player.playing) playButton.textContent = playLabel;
    },
  };
}
