/** Inputs → new states: a preset, θ, the scales and shears of K or the whole 3×3 m, the mesh, the winding fix. */
import { h } from '../../ui/dom';
import { angleSlider, checkbox, matrixField, numbersField, select } from '../../ui/widgets';
import type { PageContext } from '../../ui/page';
import { mat3, type Vec3 } from '../../math';
import { MESH_IDS, type MeshId } from '../../render/meshes';
import {
  ENTRY_RANGE,
  PRESETS,
  linearOf,
  presetOf,
  withBuild,
  withMatrix,
  withPreset,
  type Preset,
  type State,
} from './state';
import { MESH_NAME } from './view';

export interface Controls {
  readonly main: HTMLElement;
  readonly flip: HTMLElement;
  update(state: State): void;
}

const PRESET_NAME = {
  stretch: 'normals.presetStretch',
  shear: 'normals.presetShear',
  rotation: 'normals.presetRotation',
  uniform: 'normals.presetUniform',
  mirror: 'normals.presetMirror',
  flat: 'normals.presetFlat',
} as const satisfies Record<Preset, string>;

export function createControls(ctx: PageContext<State>): Controls {
  const { t, lang, angleUnit } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));

  const presetButtons = PRESETS.map((preset) => {
    const b = h('button', { type: 'button', class: 'segment', 'aria-pressed': 'false', text: t(PRESET_NAME[preset]) });
    b.addEventListener('click', () => set((s) => withPreset(s, preset)));
    return { preset, b };
  });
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
  const vectorField = (label: string, part: 'scale' | 'shear') =>
    numbersField({
      label,
      count: 3,
      t,
      lang,
      digits: 3,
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
    digits: 4,
    range: ENTRY_RANGE,
    onCommit: (rows) => {
      set((s) => withMatrix(s, rows));
      return null;
    },
  });
  const mesh = select<MeshId>(
    t('normals.mesh'),
    MESH_IDS.map((value) => ({ value, text: t(MESH_NAME[value]) })),
    (value) => set((s) => ({ ...s, mesh: value })),
  );
  const arrows = checkbox(t('normals.arrows'), (checked) => set((s) => ({ ...s, arrows: checked })));
  const flip = checkbox(t('normals.flip'), (checked) => set((s) => ({ ...s, flip: checked })));
  const matrixDetails = h(
    'details',
    { class: 'secondary normals-m' },
    h('summary', { text: t('normals.typeM') }),
    matrix.el,
    h('p', { class: 'hint', text: t('normals.mHint') }),
  );

  const main = h(
    'section',
    { class: 'card normals-controls', 'aria-labelledby': 'normals-controls-heading' },
    h('h2', { id: 'normals-controls-heading', text: t('normals.controlsHeading') }),
    h(
      'div',
      { class: 'segments normals-presets', role: 'group', 'aria-label': t('normals.presets') },
      ...presetButtons.map((p) => p.b),
    ),
    h('p', { class: 'explain', text: t('normals.modelIs') }),
    turn.el,
    h('div', { class: 'stack-fields' }, scale.el, h('div', { class: 'secondary' }, shear.el)),
    mWins,
    matrixDetails,
    h('div', { class: 'normals-row' }, mesh.el, arrows.el),
  );

  return {
    main,
    flip: flip.el,
    update(state) {
      const current = presetOf(state);
      for (const { preset, b } of presetButtons) b.setAttribute('aria-pressed', String(preset === current));
      turn.set(state.turnDeg);
      scale.set(state.scale);
      shear.set(state.shear);
      matrix.set(mat3.toRows(linearOf(state)));
      mWins.textContent = state.m ? t('normals.mWins') : '';
      mesh.set(state.mesh);
      flip.set(state.flip);
      arrows.set(state.arrows);
    },
  };
}
