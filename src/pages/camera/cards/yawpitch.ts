/**
 * The yaw/pitch camera beside the spherical one (issue 26): one turns about its eye, the other about its target; the
 * current view direction as yaw, pitch and as the spherical camera's θ, φ from the same eye; neither has a roll. Along
 * ±y (the poles) the yaw is its limit, a pitch beyond ±89° is what the yaw/pitch camera holds, and the spherical camera
 * it hands over to takes the pitch as given: each said.
 */
import { h, setText } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { vec3 } from '../../../math';
import { PITCH_LIMIT_DEG, handedOverPitchDeg, type Derived, type State } from '../state';

export function yawPitchCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const now = h('p', { class: 'value' });
  const poles = h('p', { class: 'explain', role: 'status' });
  const el = cardSection(
    'card secondary',
    'camera-yawpitch-heading',
    t('camera.yawPitch'),
    h('p', { class: 'explain', text: t('camera.yawPitchIntro') }),
    h('p', { class: 'explain', text: t('camera.yawPitchFront', { quarterBack: format.angle(-90, 'angleWhole') }) }),
    now,
    poles,
    h('p', { class: 'explain', text: t('camera.yawPitchRoll') }),
  );
  return {
    id: 'yawpitch',
    el,
    update(state, d) {
      const angle = (deg: number) => format.angle(deg, 'angleFine');
      const quarterBack = format.angle(-90, 'angleWhole');
      setText(
        now,
        t('camera.yawPitchNow', {
          front: format.tuple(vec3.scale(d.camera.back, -1), 'entryFull'),
          yaw: angle(d.yawPitch.yawDeg),
          pitch: angle(d.yawPitch.pitchDeg),
          theta: angle(d.sameSpherical.thetaDeg),
          phi: angle(d.sameSpherical.phiDeg),
          quarter: format.angle(90, 'angleWhole'),
          quarterBack,
        }),
      );
      const limit = (sign: number) => format.angle(Math.sign(sign) * PITCH_LIMIT_DEG, 'angleWhole');
      const sentences = [
        d.alongY ? t('camera.yawPitchAlongY', { quarterBack }) : '',
        d.beyondPitchLimit
          ? t('camera.yawPitchBeyond', {
              pitch: angle(d.yawPitch.pitchDeg),
              limit: format.angle(PITCH_LIMIT_DEG, 'angleWhole'),
              held: limit(d.yawPitch.pitchDeg),
            })
          : '',
        d.handedOver
          ? t('camera.yawPitchHandedOver', {
              typed: format.angle(state.pitchDeg, 'angleTyped'),
              limit: limit(state.pitchDeg),
              pitch: angle(handedOverPitchDeg(state.pitchDeg)),
              theta: angle(d.handedOver.thetaDeg),
              phi: angle(d.handedOver.phiDeg),
            })
          : '',
      ].filter((s) => s !== '');
      setText(poles, sentences.join(' '));
      poles.hidden = sentences.length === 0;
    },
  };
}
