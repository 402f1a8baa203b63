/**
 * The yaw/pitch camera beside the spherical one (issue 26): one turns about its eye, the other about its target; the
 * current view direction as yaw, pitch and as the spherical camera's θ, φ from the same eye; neither has a roll.
 */
import { h, setText } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { vec3 } from '../../../math';
import type { Derived, State } from '../state';

export function yawPitchCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const now = h('p', { class: 'value' });
  const el = cardSection(
    'card secondary',
    'camera-yawpitch-heading',
    t('camera.yawPitch'),
    h('p', { class: 'explain', text: t('camera.yawPitchIntro') }),
    h('p', { class: 'explain', text: t('camera.yawPitchFront', { quarterBack: format.angle(-90, 'angleWhole') }) }),
    now,
    h('p', { class: 'explain', text: t('camera.yawPitchRoll') }),
  );
  return {
    id: 'yawpitch',
    el,
    update(_state, d) {
      const angle = (deg: number) => format.angle(deg, 'angleFine');
      setText(
        now,
        t('camera.yawPitchNow', {
          front: format.tuple(vec3.scale(d.camera.back, -1), 'entryFull'),
          yaw: angle(d.yawPitch.yawDeg),
          pitch: angle(d.yawPitch.pitchDeg),
          theta: angle(d.sameSpherical.thetaDeg),
          phi: angle(d.sameSpherical.phiDeg),
          quarter: format.angle(90, 'angleWhole'),
          quarterBack: format.angle(-90, 'angleWhole'),
        }),
      );
    },
  };
}
