/**
 * Inputs → new states: the mode; look-at's eye, target, up; θ, φ, roll, radius (sliders or a drag on the small view);
 * p; the named views.
 */
import { h, setText } from '../../ui/dom';
import { angleSlider, numbersField, select, slider } from '../../ui/widgets';
import type { PageContext } from '../../ui/page';
import { formatAngle } from '../../i18n';
import type { Vec3 } from '../../math';
import {
  MODEL_TILT_DEG,
  MODES,
  droppedRollDeg,
  PHI_RANGE_DEG,
  PROBLEM_TEXT,
  RADIUS_RANGE,
  ROLL_RANGE_DEG,
  THETA_RANGE_DEG,
  lookAtOf,
  withLookAt,
  withMode,
  withP,
  withPreset,
  withSpherical,
  type Derived,
  type Mode,
  type Preset,
  type State,
} from './state';

export interface Controls {
  readonly main: HTMLElement;
  readonly stuck: HTMLElement;
  /** The small view dragged: θ and φ moved by these (degrees). */
  orbit(dThetaDeg: number, dPhiDeg: number): void;
  update(state: State, derived: Derived): void;
}

const MODE_TEXT = { lookat: 'camera.modeLookat', spherical: 'camera.modeSpherical', roll: 'camera.modeRoll' } as const;

export function createControls(ctx: PageContext<State>, readouts: { stuck: HTMLElement }): Controls {
  const { t, lang, angleUnit } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));

  // a mode that cannot hold the camera's roll drops it: said under the choice, until the state changes again
  const modeNote = h('p', { class: 'explain', role: 'status' });
  let noted: State | null = null;
  const modeChoice = select<Mode>(
    t('camera.mode'),
    MODES.map((value) => ({ value, text: t(MODE_TEXT[value]) })),
    (mode) => {
      const s = ctx.getState();
      const dropped = droppedRollDeg(s, mode);
      const next = withMode(s, mode);
      noted = dropped === null ? null : next;
      setText(
        modeNote,
        dropped === null ? '' : t('camera.rollDropped', { roll: formatAngle(dropped, lang, angleUnit, 2) }),
      );
      ctx.setState(next);
    },
  );
  /** A look-at vector typed: taken, or why camera.lookAt refuses it, at the field, and the camera kept. */
  const lookAtField = (label: string, which: 'eye' | 'target' | 'up') =>
    numbersField({
      label,
      count: 3,
      t,
      lang,
      onCommit: (values) => {
        const answer = withLookAt(ctx.getState(), { [which]: values as unknown as Vec3 });
        if (!answer.ok) return t('camera.refused', { why: t(PROBLEM_TEXT[answer.problem]), math: answer.message });
        ctx.setState(answer.state);
        return null;
      },
    });
  const eyeField = lookAtField(t('camera.eye'), 'eye');
  const targetField = lookAtField(t('camera.target'), 'target');
  const upField = lookAtField(t('camera.up'), 'up');
  const pField = numbersField({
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
  const spherical = (changes: Parameters<typeof withSpherical>[1]) => set((s) => withSpherical(s, changes));
  const theta = angleSlider({
    label: 'θ',
    name: 'theta',
    minDeg: THETA_RANGE_DEG[0],
    maxDeg: THETA_RANGE_DEG[1],
    t,
    lang,
    unit: angleUnit,
    onInput: (deg) => spherical({ thetaDeg: deg }),
  });
  const phi = angleSlider({
    label: 'φ',
    name: 'phi',
    minDeg: PHI_RANGE_DEG[0],
    maxDeg: PHI_RANGE_DEG[1],
    t,
    lang,
    unit: angleUnit,
    onInput: (deg) => spherical({ phiDeg: deg }),
  });
  const roll = angleSlider({
    label: t('camera.rollLabel'),
    name: 'roll',
    minDeg: ROLL_RANGE_DEG[0],
    maxDeg: ROLL_RANGE_DEG[1],
    t,
    lang,
    unit: angleUnit,
    onInput: (deg) => spherical({ rollDeg: deg }),
  });
  const radius = slider({
    label: t('camera.radius'),
    name: 'radius',
    min: RADIUS_RANGE[0],
    max: RADIUS_RANGE[1],
    step: 0.01,
    unit: '',
    digits: 2,
    t,
    lang,
    onInput: (r) => spherical({ radius: r }),
  });
  let radiusRange: [number, number] = [...RADIUS_RANGE];
  const lookAtGroup = h('div', { class: 'secondary' }, eyeField.el, targetField.el, upField.el);
  const main = h(
    'section',
    { class: 'card camera-controls', 'aria-labelledby': 'camera-controls-heading' },
    h('h2', { id: 'camera-controls-heading', text: t('camera.controls') }),
    modeChoice.el,
    modeNote,
    theta.el,
    phi.el,
    roll.el,
    radius.el,
    h('p', {
      class: 'explain secondary',
      text: t('camera.sphericalHint', { horizon: formatAngle(90, lang, angleUnit, 0) }),
    }),
    lookAtGroup,
    h('div', { class: 'secondary' }, pField.el),
  );

  const button = (text: string, preset: Preset) => {
    const b = h('button', { type: 'button', class: 'quiet', text });
    b.addEventListener('click', () => set((s) => withPreset(s, preset)));
    return b;
  };
  // a compact embed shows Cam and View instead: the page's subject, in a slide
  const stuck = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'camera-stuck-heading' },
    h('h2', { id: 'camera-stuck-heading', text: t('camera.stuck') }),
    h('p', {
      class: 'explain secondary',
      text: t('camera.stuckIntro', { tilt: formatAngle(MODEL_TILT_DEG, lang, angleUnit, 0) }),
    }),
    h(
      'div',
      { class: 'segments', role: 'group', 'aria-label': t('camera.presets') },
      button(t('camera.presetFront'), 'front'),
      button(t('camera.presetSide'), 'side'),
      button(t('camera.presetUpright'), 'upright'),
      button(t('camera.presetPole'), 'pole'),
    ),
    readouts.stuck,
  );

  return {
    main,
    stuck,
    orbit(dThetaDeg, dPhiDeg) {
      const s = ctx.getState();
      const { thetaDeg, phiDeg } = withSpherical(s, {});
      ctx.setState(withSpherical(s, { thetaDeg: thetaDeg + dThetaDeg, phiDeg: phiDeg + dPhiDeg }));
    },
    update(state, d) {
      if (noted !== state) {
        noted = null;
        setText(modeNote, '');
      }
      modeChoice.set(state.mode);
      const look = lookAtOf(state);
      eyeField.set(look.eye);
      targetField.set(look.target);
      upField.set(look.up);
      pField.set(state.p);
      theta.set(d.angles.thetaDeg);
      phi.set(d.angles.phiDeg);
      roll.set(d.angles.rollDeg);
      // a camera carried over from look-at keeps its distance: the slider widens to it (and stays so), never clamps it
      if (d.angles.radius < radiusRange[0] || d.angles.radius > radiusRange[1]) {
        radiusRange = [Math.min(radiusRange[0], d.angles.radius), Math.max(radiusRange[1], d.angles.radius)];
        radius.setRange(...radiusRange);
      }
      radius.set(d.angles.radius);
    },
  };
}
