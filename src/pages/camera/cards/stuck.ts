/**
 * The spherical camera is stuck: the named views (front, side, upright, the pole), the tilt of the model on screen and
 * why, and the pole where a naive look-at is refused.
 */
import { h, setText } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { MODEL_TILT_DEG, withPreset, type Derived, type Preset, type State } from '../state';

/** The model's tilt on screen, and why the camera cannot take it out (the roll, the pole, the spherical camera). */
function tiltTexts(ctx: PageContext<State>, state: State, d: Derived): { tilt: string; why: string } {
  const { t, format } = ctx;
  const tilt = d.modelTiltDeg;
  const why = {
    roll: () => t('camera.tiltRoll', { roll: format.angle(state.rollDeg, 'angleFine') }),
    pole: () => t('camera.tiltPole', { theta: format.angle(d.uprightThetaDeg!, 'angleFine') }),
    stuck: () => t('camera.tiltSpherical'),
  } as const;
  return {
    tilt:
      tilt === null
        ? t('camera.tiltNone')
        : d.upright
          ? t('camera.tiltUpright')
          : t('camera.tilt', { tilt: format.angle(tilt, 'angleFine', 'scientific') }),
    why: d.tiltWhy === null ? '' : why[d.tiltWhy](),
  };
}

/** At the pole, near it, or the naive look-at's refusal. */
function poleText(ctx: PageContext<State>, d: Derived): string {
  const { t, format } = ctx;
  const angle = (deg: number) => format.angle(deg, 'angleFine');
  const phi = d.angles.phiDeg;
  const refusal = d.refusal === null ? '' : t('camera.poleRefusal', { math: d.refusal });
  if (d.atPole) return `${t('camera.pole', { phi: angle(phi), pole: angle(d.poleDeg) })} ${refusal}`.trim();
  return d.nearPole ? t('camera.nearPole', { phi: angle(phi) }) : refusal;
}

export function stuckCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const button = (text: string, preset: Preset) => {
    const b = h('button', { type: 'button', class: 'quiet', text });
    b.addEventListener('click', () => ctx.setState(withPreset(ctx.getState(), preset)));
    return b;
  };
  const tiltNote = h('p', { class: 'value' });
  const tiltWhy = h('p', { class: 'explain' });
  const poleNote = h('p', { class: 'warning secondary', role: 'status' }); // long: a compact embed has no room for it
  // a compact embed shows Cam and View instead: the page's subject, in a slide
  const el = cardSection(
    'card secondary',
    'camera-stuck-heading',
    t('camera.stuck'),
    h('p', {
      class: 'explain secondary',
      text: t('camera.stuckIntro', { tilt: format.angle(MODEL_TILT_DEG, 'angleWhole') }),
    }),
    h(
      'div',
      { class: 'segments', role: 'group', 'aria-label': t('camera.presets') },
      button(t('camera.presetFront'), 'front'),
      button(t('camera.presetSide'), 'side'),
      button(t('camera.presetUpright'), 'upright'),
      button(t('camera.presetPole'), 'pole'),
    ),
    h('div', {}, tiltNote, tiltWhy, poleNote),
  );
  return {
    id: 'stuck',
    el,
    update(state, d) {
      const { tilt, why } = tiltTexts(ctx, state, d);
      setText(tiltNote, tilt);
      setText(tiltWhy, why);
      tiltWhy.hidden = tiltWhy.textContent === '';
      setText(poleNote, poleText(ctx, d));
    },
  };
}
