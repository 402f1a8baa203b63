/**
 * The camera: its mode; look-at's eye, target, up; θ, φ, roll, radius; and p. A mode that cannot hold the camera's
 * roll drops it, and says so under the choice.
 */
import { h, setText } from '../../../ui/dom';
import { angleSlider, numbersField, select, slider } from '../../../ui/widgets';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Vec3 } from '../../../math';
import {
  droppedRollDeg,
  lookAtOf,
  MODES,
  PHI_RANGE_DEG,
  PITCH_LIMIT_DEG,
  PITCH_RANGE_DEG,
  PROBLEM_TEXT,
  RADIUS_RANGE,
  ROLL_RANGE_DEG,
  THETA_RANGE_DEG,
  YAW_RANGE_DEG,
  withLookAt,
  withMode,
  withP,
  withSpherical,
  withYawPitch,
  type Derived,
  type Mode,
  type State,
} from '../state';
import { singularText } from './libraries';

type Range = readonly [number, number];

const MODE_TEXT = {
  lookat: 'camera.modeLookat',
  spherical: 'camera.modeSpherical',
  roll: 'camera.modeRoll',
  yawpitch: 'camera.modeYawPitch',
} as const;

/** The mode's choice, and its note: the roll a choice dropped, said until the state changes again. */
function modeChoice(ctx: PageContext<State>) {
  const { t, format } = ctx;
  const note = h('p', { class: 'explain', role: 'status' });
  let noted: State | null = null;
  const choice = select<Mode>(
    t('camera.mode'),
    MODES.map((value) => ({ value, text: t(MODE_TEXT[value]) })),
    (mode) => {
      const s = ctx.getState();
      const dropped = droppedRollDeg(s, mode);
      const next = withMode(s, mode);
      noted = dropped === null ? null : next;
      const droppedKey = mode === 'yawpitch' ? 'camera.rollDroppedYawPitch' : 'camera.rollDropped';
      setText(note, dropped === null ? '' : t(droppedKey, { roll: format.angle(dropped, 'angleFine') }));
      ctx.setState(next);
    },
  );
  const show = (state: State) => {
    if (noted !== state) {
      noted = null;
      setText(note, '');
    }
    choice.set(state.mode);
  };
  return { els: [choice.el, note], show };
}

/** Look-at's eye, target and up, and p: each typed vector taken, or why it is refused, at its field. */
function vectorFields(ctx: PageContext<State>) {
  const { t, lang } = ctx;
  const lookAtField = (label: string, which: 'eye' | 'target' | 'up') =>
    numbersField({
      label,
      count: 3,
      t,
      lang,
      onCommit: (values) => {
        const state = ctx.getState();
        // the yaw/pitch camera stands at the eye: it stays first-person
        if (which === 'eye' && state.mode === 'yawpitch') {
          ctx.setState(withYawPitch(state, { eye: values as unknown as Vec3 }));
          return null;
        }
        const answer = withLookAt(state, { [which]: values as unknown as Vec3 });
        if (!answer.ok) {
          const tried = { ...lookAtOf(state), [which]: values as unknown as Vec3 };
          const libraries = answer.problem === 'nonFinite' ? '' : ` ${singularText(t, ctx.format, tried)}`;
          return t('camera.refused', { why: t(PROBLEM_TEXT[answer.problem]), math: answer.message, libraries });
        }
        ctx.setState(answer.state);
        return null;
      },
    });
  const eye = lookAtField(t('camera.eye'), 'eye');
  const target = lookAtField(t('camera.target'), 'target');
  const up = lookAtField(t('camera.up'), 'up');
  const p = numbersField({
    label: t('camera.p'),
    count: 3,
    t,
    lang,
    onCommit: (values) => {
      const next = withP(ctx.getState(), values as unknown as Vec3);
      if (!next) return t('camera.pNotFinite');
      ctx.setState(next);
      return null;
    },
  });
  const show = (state: State) => {
    const look = lookAtOf(state);
    eye.set(look.eye);
    target.set(look.target);
    up.set(look.up);
    p.set(state.p);
  };
  return { lookAt: [eye.el, target.el, up.el], p: p.el, show };
}

/** θ, φ, roll and radius; the radius slider widens to a camera carried over from look-at (and stays so). */
function sphericalSliders(ctx: PageContext<State>) {
  const { t, lang, angleUnit } = ctx;
  const spherical = (changes: Parameters<typeof withSpherical>[1]) =>
    ctx.setState(withSpherical(ctx.getState(), changes));
  type Changes = Parameters<typeof withSpherical>[1];
  const angle = (label: string, name: string, [minDeg, maxDeg]: Range, changes: (deg: number) => Changes) =>
    angleSlider({ label, name, minDeg, maxDeg, t, lang, unit: angleUnit, onInput: (deg) => spherical(changes(deg)) });
  const theta = angle('θ', 'theta', THETA_RANGE_DEG, (thetaDeg) => ({ thetaDeg }));
  const phi = angle('φ', 'phi', PHI_RANGE_DEG, (phiDeg) => ({ phiDeg }));
  const roll = angle(t('camera.rollLabel'), 'roll', ROLL_RANGE_DEG, (rollDeg) => ({ rollDeg }));
  const radius = slider({
    label: t('camera.radius'),
    name: 'radius',
    min: RADIUS_RANGE[0],
    max: RADIUS_RANGE[1],
    step: 0.01,
    unit: '',
    digits: ctx.format.decimals('length'),
    t,
    lang,
    onInput: (r) => spherical({ radius: r }),
  });
  let radiusRange: [number, number] = [...RADIUS_RANGE];
  const show = (d: Derived) => {
    theta.set(d.angles.thetaDeg);
    phi.set(d.angles.phiDeg);
    roll.set(d.angles.rollDeg);
    // a camera carried over from look-at keeps its distance: the slider widens to it (and stays so), never clamps it
    if (d.angles.radius < radiusRange[0] || d.angles.radius > radiusRange[1]) {
      radiusRange = [Math.min(radiusRange[0], d.angles.radius), Math.max(radiusRange[1], d.angles.radius)];
      radius.setRange(...radiusRange);
    }
    radius.set(d.angles.radius);
  };
  return { els: [theta.el, phi.el, roll.el, radius.el], show };
}

/**
 * Yaw and pitch (the first-person camera at the eye), the same widgets as θ and φ; under them, a pitch held at the
 * limit (the field keeps what was typed) and why the limit.
 */
function yawPitchSliders(ctx: PageContext<State>) {
  const { t, lang, angleUnit, format } = ctx;
  type Changes = Parameters<typeof withYawPitch>[1];
  const angle = (label: string, name: string, [minDeg, maxDeg]: Range, changes: (deg: number) => Changes) =>
    angleSlider({
      label,
      name,
      minDeg,
      maxDeg,
      t,
      lang,
      unit: angleUnit,
      onInput: (deg) => ctx.setState(withYawPitch(ctx.getState(), changes(deg))),
    });
  const yaw = angle(t('camera.yawLabel'), 'yaw', YAW_RANGE_DEG, (yawDeg) => ({ yawDeg }));
  const pitch = angle(t('camera.pitchLabel'), 'pitch', PITCH_RANGE_DEG, (pitchDeg) => ({ pitchDeg }));
  const held = h('p', { class: 'warning', role: 'status' });
  const why = h('p', { class: 'explain' });
  const show = (state: State, d: Derived) => {
    yaw.set(d.yawPitch.yawDeg);
    pitch.set(d.pitchShownDeg);
    const limit = format.angle(Math.sign(d.yawPitch.pitchDeg) * PITCH_LIMIT_DEG, 'angleWhole');
    setText(
      held,
      d.pitchHeld ? t('camera.pitchHeld', { typed: format.angle(state.pitchDeg, 'angleTyped'), limit }) : '',
    );
    held.hidden = !d.pitchHeld;
    setText(
      why,
      d.pitchAtLimit
        ? t('camera.pitchLimitWhy', {
            limit,
            pole: format.angle(90, 'angleWhole'),
            cross: format.number(d.upCrossBack, 'dot'),
          })
        : '',
    );
    why.hidden = !d.pitchAtLimit;
  };
  return { els: [yaw.el, pitch.el, held, why], show };
}

export function controlsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const mode = modeChoice(ctx);
  const vectors = vectorFields(ctx);
  const sliders = sphericalSliders(ctx);
  const yawPitch = yawPitchSliders(ctx);
  // the hint speaks of the angles that make the camera: about its target (θ, φ) or about its eye (yaw, pitch)
  const hint = h('p', { class: 'explain secondary' });
  const hintText = {
    spherical: t('camera.sphericalHint', { horizon: format.angle(90, 'angleWhole') }),
    yawpitch: t('camera.yawPitchHint', {
      quarterBack: format.angle(-90, 'angleWhole'),
      limit: format.angle(PITCH_LIMIT_DEG, 'angleWhole'),
    }),
  };
  const el = cardSection(
    'card camera-controls',
    'camera-controls-heading',
    t('camera.controls'),
    ...mode.els,
    ...sliders.els,
    ...yawPitch.els,
    hint,
    h('div', { class: 'secondary' }, ...vectors.lookAt),
    h('div', { class: 'secondary' }, vectors.p),
  );
  return {
    id: 'camera',
    el,
    update(state, d) {
      mode.show(state);
      vectors.show(state);
      sliders.show(d);
      yawPitch.show(state, d);
      setText(hint, state.mode === 'yawpitch' ? hintText.yawpitch : hintText.spherical);
    },
  };
}
