/**
 * The model matrix M = K · R_y(θ): a preset, θ, the scales and shears of K or the whole 3×3 typed, the
 * mesh and its arrows. Each input sets the state.
 */
import { h } from '../../../ui/dom';
import { angleSlider, checkbox, matrixField, numbersField, select } from '../../../ui/widgets';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat3, type Vec3 } from '../../../math';
import { MESH_IDS, type MeshId } from '../../../render/meshes';
import {
  ENTRY_RANGE,
  PRESETS,
  linearOf,
  presetOf,
  withBuild,
  withMatrix,
  withPreset,
  type Derived,
  type Preset,
  type State,
} from '../state';
import { MESH_NAME } from './renders';

const PRESET_NAME = {
  stretch: 'normals.presetStretch',
  shear: 'normals.presetShear',
  rotation: 'normals.presetRotation',
  uniform: 'normals.presetUniform',
  mirror: 'normals.presetMirror',
  flat: 'normals.presetFlat',
} as const satisfies Record<Preset, string>;

type Set = (f: (s: State) => State) => void;

/** The presets as segment buttons, the current one pressed. */
function presetButtons(ctx: PageContext<State>, set: Set) {
  const buttons = PRESETS.map((preset) => {
    const b = h('button', {
      type: 'button',
      class: 'segment',
      'aria-pressed': 'false',
      text: ctx.t(PRESET_NAME[preset]),
    });
    b.addEventListener('click', () => set((s) => withPreset(s, preset)));
    return { preset, b };
  });
  return {
    el: h(
      'div',
      { class: 'segments normals-presets', role: 'group', 'aria-label': ctx.t('normals.presets') },
      ...buttons.map((p) => p.b),
    ),
    update(state: State) {
      const current = presetOf(state);
      for (const { preset, b } of buttons) b.setAttribute('aria-pressed', String(preset === current));
    },
  };
}

/** M's linear part: K from its scales and shears, or the whole 3×3 typed (which then wins). */
function linearFields(ctx: PageContext<State>, set: Set) {
  const { t, lang, format } = ctx;
  const vectorField = (label: string, part: 'scale' | 'shear') =>
    numbersField({
      label,
      count: 3,
      t,
      lang,
      digits: format.decimals('entry'),
      range: ENTRY_RANGE,
      onCommit: (values) => {
        set((s) => withBuild(s, part, values as unknown as Vec3));
        return null;
      },
    });
  const scale = vectorField(t('normals.scale'), 'scale');
  const shear = vectorField(t('normals.shear'), 'shear');
  const mWins = h('p', { class: 'note normals-m-wins', role: 'status' });
  const matrix = matrixField({
    label: t('normals.typeM'),
    size: 3,
    t,
    lang,
    digits: format.decimals('entryFull'),
    range: ENTRY_RANGE,
    onCommit: (rows) => {
      set((s) => withMatrix(s, rows));
      return null;
    },
  });
  const matrixDetails = h(
    'details',
    { class: 'secondary normals-m' },
    h('summary', { text: t('normals.typeM') }),
    matrix.el,
    h('p', { class: 'hint', text: t('normals.mHint') }),
  );
  return {
    els: [
      h('div', { class: 'stack-fields' }, scale.el, h('div', { class: 'secondary' }, shear.el)),
      mWins,
      matrixDetails,
    ],
    update(state: State) {
      scale.set(state.scale);
      shear.set(state.shear);
      matrix.set(mat3.toRows(linearOf(state)));
      mWins.textContent = state.m ? t('normals.mWins') : '';
    },
  };
}

export function modelMatrixCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang, angleUnit } = ctx;
  const set: Set = (f) => ctx.setState(f(ctx.getState()));
  const presets = presetButtons(ctx, set);
  const turn = angleSlider({
    label: 'θ',
    name: 'turn',
    minDeg: -180,
    maxDeg: 180,
    t,
    lang,
    unit: angleUnit,
    onInput: (deg) => set((s) => ({ ...s, turnDeg: deg })),
  });
  const linear = linearFields(ctx, set);
  const mesh = select<MeshId>(
    t('normals.mesh'),
    MESH_IDS.map((value) => ({ value, text: t(MESH_NAME[value]) })),
    (value) => set((s) => ({ ...s, mesh: value })),
  );
  const arrows = checkbox(t('normals.arrows'), (checked) => set((s) => ({ ...s, arrows: checked })));
  const el = cardSection(
    'card normals-controls',
    'normals-controls-heading',
    t('normals.controlsHeading'),
    presets.el,
    h('p', { class: 'explain', text: t('normals.modelIs') }),
    turn.el,
    ...linear.els,
    h('div', { class: 'normals-row' }, mesh.el, arrows.el),
  );
  return {
    id: 'model-matrix',
    el,
    update(state) {
      presets.update(state);
      turn.set(state.turnDeg);
      linear.update(state);
      mesh.set(state.mesh);
      arrows.set(state.arrows);
    },
  };
}
