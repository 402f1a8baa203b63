/**
 * The stage: the world, with the camera drawn as a frustum carrying its frame (right, up, back, eye: Cam's columns)
 * and p's path in that frame (View · p); in a corner, what that camera sees, through the View matrix of src/math,
 * dragged to orbit it. Under them, the legend with Cam's columns and p.
 */
import * as THREE from 'three';
import { createViewport, type PointerAt, type Viewport } from '../../../render/viewport';
import { arrow, marker, worldAxes } from '../../../render/objects';
import { trace } from '../../../render/gimbal';
import { quatToThree } from '../../../interop/three';
import { h, setText } from '../../../ui/dom';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat4, vec3 } from '../../../math';
import { MODEL_ORIENTATION, orbited, sceneOutOfSight, type Derived, type State } from '../state';
import {
  COLORS,
  coloredLabel,
  css,
  FRAME_LENGTH,
  frustum,
  FRUSTUM_DEPTH,
  house,
  INSET_ASPECT,
  INSET_FAR,
  INSET_FOV_DEG,
  INSET_NEAR,
  mainOnly,
} from './scene';

/** Dragging the small view across its own height turns θ (or φ) by this much. */
const DRAG_DEG_PER_HEIGHT = 180;

/** The camera, drawn in its own frame: the group's matrix is Cam, so what is in it is in view coordinates. */
function drawnCamera(viewport: Viewport) {
  const group = new THREE.Group();
  group.matrixAutoUpdate = false;
  const frameArrows = (['right', 'up', 'back'] as const)
    .map((name, i) => {
      const direction = new THREE.Vector3(i === 0 ? 1 : 0, i === 1 ? 1 : 0, i === 2 ? 1 : 0);
      const a = arrow(direction, FRAME_LENGTH, COLORS[name], 0.02);
      const tag = coloredLabel(name, COLORS[name]);
      tag.position.copy(direction).multiplyScalar(FRAME_LENGTH + 0.14);
      return [a, tag];
    })
    .flat();
  const eyeDot = marker(COLORS.eye, 0.05);
  const eyeTag = coloredLabel('eye', COLORS.eye);
  eyeTag.position.set(0, -0.16, 0);
  const sight = trace(0x8a909a, true);
  // p = eye + x right + y up + z back: its view coordinates walked along the camera's axes
  const pPath = (['right', 'up', 'back'] as const).map((name) => trace(COLORS[name], true));
  group.add(...frameArrows, eyeDot, eyeTag, frustum(), sight.line, ...pPath.map((p) => p.line));
  mainOnly(group);
  viewport.scene.add(group);
  return (d: Derived) => {
    const c = d.camera;
    group.matrix.fromArray(mat4.toColumnMajor(c.Cam));
    group.matrixWorldNeedsUpdate = true;
    const distance = vec3.length(vec3.sub(c.eye, c.target));
    sight.set([
      [0, 0, 0],
      [0, 0, -distance],
    ]);
    const [x, y, z] = d.pView;
    pPath[0]!.set([
      [0, 0, 0],
      [x, 0, 0],
    ]);
    pPath[1]!.set([
      [x, 0, 0],
      [x, y, 0],
    ]);
    pPath[2]!.set([
      [x, y, 0],
      [x, y, z],
    ]);
  };
}

/** The small view: what the camera sees, through View; a drag on it orbits the camera (θ across, φ up and down). */
function seenView(ctx: PageContext<State>, viewport: Viewport) {
  const seen = new THREE.PerspectiveCamera(INSET_FOV_DEG, INSET_ASPECT, INSET_NEAR, INSET_FAR);
  seen.matrixAutoUpdate = false;
  // the renderer would otherwise rebuild matrixWorldInverse by inverting: View is ours
  seen.matrixWorldAutoUpdate = false;
  const inset = viewport.inset({
    camera: seen,
    place(width, height, caption) {
      const w = Math.round(Math.min(width * 0.42, height * 0.5 * INSET_ASPECT));
      const hgt = Math.round(w / INSET_ASPECT) + caption; // the camera's picture keeps its aspect under the caption
      return { x: width - w - 8, y: 8, width: w, height: hgt };
    },
    label: ctx.t('camera.insetLabel'),
  });
  let dragFrom: PointerAt | null = null;
  viewport.onDrag({
    grab(at) {
      if (!inset.contains(at)) return false;
      dragFrom = at;
      return true;
    },
    move(at) {
      if (!dragFrom) return;
      const height = inset.rect().height;
      const dThetaDeg = -((at.px[0] - dragFrom.px[0]) / height) * DRAG_DEG_PER_HEIGHT;
      const dPhiDeg = -((at.px[1] - dragFrom.px[1]) / height) * DRAG_DEG_PER_HEIGHT;
      ctx.setState(orbited(ctx.getState(), dThetaDeg, dPhiDeg));
      dragFrom = at;
    },
    release() {
      dragFrom = null;
    },
    hover: (at) => inset.contains(at),
  });
  return (d: Derived) => {
    seen.matrixWorld.fromArray(mat4.toColumnMajor(d.camera.Cam));
    seen.matrixWorldInverse.fromArray(mat4.toColumnMajor(d.camera.View));
  };
}

/** The legend: each of Cam's columns and p, its colour, its value and its role. */
function legend(ctx: PageContext<State>) {
  const { t } = ctx;
  const row = (color: number, name: string, role: string) => {
    const value = h('span', { class: 'value' });
    const el = h(
      'li',
      {},
      h('span', { 'aria-hidden': 'true', style: `color:${css(color)}`, text: '━ ' }),
      h('span', { class: 'legend-name', style: `color:${css(color)}`, text: name }),
      ' ',
      value,
      h('span', { class: 'explain', text: ` — ${role}` }),
    );
    return { el, value };
  };
  const rows = {
    right: row(COLORS.right, 'right', t('camera.legendRight')),
    up: row(COLORS.up, 'up', t('camera.legendUp')),
    back: row(COLORS.back, 'back', t('camera.legendBack')),
    eye: row(COLORS.eye, 'eye', t('camera.legendEye')),
    p: row(COLORS.p, 'p', t('camera.legendP')),
  };
  const el = h(
    'div',
    { class: 'card secondary' }, // a compact embed keeps the labels on the arrows
    h('ul', { class: 'legend', 'aria-label': t('camera.legend') }, ...Object.values(rows).map((r) => r.el)),
    h('p', { class: 'explain', text: t('camera.dragHint') }),
  );
  const show = (state: State, d: Derived) => {
    const tuple = (values: readonly number[]) => ctx.format.tuple(values, 'entryFull');
    const c = d.camera;
    setText(rows.right.value, tuple(c.right));
    setText(rows.up.value, tuple(c.up));
    setText(rows.back.value, tuple(c.back));
    setText(rows.eye.value, tuple(c.eye));
    setText(rows.p.value, tuple(state.p));
  };
  return { el, show };
}

export function stageCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const tuple = (values: readonly number[]) => format.tuple(values, 'entryFull');
  const viewport = createViewport(t, 3);
  viewport.scene.add(worldAxes(1.8));
  const model = house();
  model.quaternion.copy(quatToThree(MODEL_ORIENTATION));
  const pDot = marker(COLORS.p, 0.06);
  const pTag = coloredLabel('p', COLORS.p);
  viewport.scene.add(model, pDot, pTag);
  const showCamera = drawnCamera(viewport);
  const showSeen = seenView(ctx, viewport);
  const legendCard = legend(ctx);
  // the small view blank because the camera looks away: said, not left for a bug
  const outOfSight = h('p', { class: 'warning', role: 'status', hidden: true });
  const view = { fovDeg: INSET_FOV_DEG, aspect: INSET_ASPECT, near: INSET_NEAR, far: INSET_FAR };
  return {
    id: 'stage',
    el: h('div', { class: 'stage' }, viewport.el, outOfSight, legendCard.el),
    update(state, d) {
      const c = d.camera;
      showCamera(d);
      showSeen(d);
      pDot.position.set(...state.p);
      pTag.position.set(state.p[0], state.p[1] + 0.16, state.p[2]);
      setText(pTag.element, `p ${tuple(state.p)}`);
      viewport.frame([c.eye, vec3.add(c.eye, vec3.scale(c.back, -FRUSTUM_DEPTH)), state.p]);
      viewport.requestRender();
      viewport.describe(t('camera.describe', { eye: tuple(c.eye), target: tuple(c.target), pv: tuple(d.pView) }));
      legendCard.show(state, d);
      const blank = sceneOutOfSight(c, state.p, view);
      setText(outOfSight, blank ? t('camera.outOfSight') : '');
      outOfSight.hidden = !blank;
    },
  };
}
