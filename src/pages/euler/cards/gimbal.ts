/**
 * The stage: the gimbal with the body at α, β, γ, the lost axis, both paths traced with the body's frame where
 * each has turned it at t; under it, the rings' order and the lock diagnostics.
 */
import * as THREE from 'three';
import { createViewport } from '../../../render/viewport';
import { axisArrow, disposeObject, marker, rotatedBody, tracedPoint, worldAxes } from '../../../render/objects';
import { createGimbal, trace } from '../../../render/gimbal';
import { quatToThree, vec3ToThree } from '../../../interop/three';
import { h, setText } from '../../../ui/dom';
import { cardGroup, type Card } from '../../../ui/card';
import { listSeparator } from '../../../i18n';
import type { PageContext } from '../../../ui/page';
import { vec3, type EulerConvention, type Vec3 } from '../../../math';
import { TIP, type Derived, type State } from '../state';
import { AXES, GREEK, lockCombination } from './names';

const BODY_SCALE = 0.7;
const FRAME_LENGTH = 1.45 * BODY_SCALE; // the body's arrows x′, y′, z′
const EULER_PATH_COLOR = 0xe69f00; // orange, dashed
const SLERP_PATH_COLOR = 0x0a5fa0; // blue, solid
const LOST_AXIS_COLOR = 0x222222; // black: the one colour the axes, rings and paths do not use

/**
 * A light copy of the body's frame x′, y′, z′ and of its rod to the traced point, in a path's colour,
 * to be turned to that path's orientation at t: thin rods, of the meshes' shader program (a 1 px line
 * was lost among the rings).
 */
function ghostFrame(color: number): THREE.Group {
  const ends: Vec3[] = [[FRAME_LENGTH, 0, 0], [0, FRAME_LENGTH, 0], [0, 0, FRAME_LENGTH], TIP];
  const material = new THREE.MeshStandardMaterial({ color, emissive: color, emissiveIntensity: 0.5 });
  const ghost = new THREE.Group();
  for (const end of ends) {
    const to = vec3ToThree(end);
    const rod = new THREE.Mesh(new THREE.CylinderGeometry(0.011, 0.011, to.length(), 6), material);
    rod.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), to.clone().normalize());
    rod.position.copy(to).multiplyScalar(0.5);
    ghost.add(rod);
  }
  return ghost;
}

/** The 3D view: the world axes, the rings of the convention with the body inside, the lost axis and the paths. */
function gimbalView(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const viewport = createViewport(t, 2.45); // the outer ring and its labels
  viewport.scene.add(worldAxes(2.6));
  const eulerTrace = trace(EULER_PATH_COLOR, true);
  const slerpTrace = trace(SLERP_PATH_COLOR);
  const eulerMarker = marker(EULER_PATH_COLOR);
  const slerpMarker = marker(SLERP_PATH_COLOR);
  const lostAxis = axisArrow(2.15, LOST_AXIS_COLOR, 'n');
  // t shown on the body itself: its frame where each path has turned it by then (the body stays at α, β, γ)
  const eulerGhost = ghostFrame(EULER_PATH_COLOR);
  const slerpGhost = ghostFrame(SLERP_PATH_COLOR);
  viewport.scene.add(
    eulerTrace.line,
    slerpTrace.line,
    eulerMarker,
    slerpMarker,
    eulerGhost,
    slerpGhost,
    lostAxis.group,
  );
  let gimbal: ReturnType<typeof createGimbal> | null = null;
  let gimbalConvention: EulerConvention | null = null;
  const body = rotatedBody();
  body.scale.setScalar(BODY_SCALE);
  const tip = tracedPoint(0, vec3.length(TIP) / BODY_SCALE, 0x5a6270); // along +x, from the body's centre
  tip.quaternion.setFromUnitVectors(new THREE.Vector3(1, 0, 0), vec3ToThree(vec3.normalize(TIP)));
  body.add(tip);
  return {
    id: 'gimbal-view',
    el: viewport.el,
    update(state, d) {
      if (gimbalConvention !== state.convention) {
        body.removeFromParent(); // the body moves on to the new rings; the old ones go, labels and all
        if (gimbal) disposeObject(gimbal.root);
        gimbal = createGimbal(d.ringFactors.map((f) => ({ axis: f.axis, name: GREEK[f.index]! })));
        gimbal.inner.add(body);
        viewport.scene.add(gimbal.root);
        gimbalConvention = state.convention;
      }
      gimbal!.set(d.ringAnglesRad, d.locked !== null);
      lostAxis.aim(d.lostAxis.axis);
      // scrubbing t hands back the same paths (derive is memoized): the traces keep them on the GPU
      eulerTrace.set(d.paths.euler);
      slerpTrace.set(d.paths.slerp);
      eulerMarker.position.set(...d.paths.at.euler);
      slerpMarker.position.set(...d.paths.at.slerp);
      eulerGhost.quaternion.copy(quatToThree(d.paths.at.eulerQ));
      slerpGhost.quaternion.copy(quatToThree(d.paths.at.slerpQ));
      viewport.requestRender();
      const named = state.anglesDeg.map((x, i) => `${GREEK[i]} = ${format.angle(x)}`).join(listSeparator(ctx.lang));
      viewport.describe(
        t('euler.describe', { conv: state.convention, angles: named, lock: d.locked ? t('euler.lockedShort') : '' }),
      );
    },
  };
}

/** Under the view: the rings in order, the lock (now, and how far), the rank of the angles' Jacobian. */
function lockReadout(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const ringsNote = h('p', { class: 'explain secondary' }); // a compact embed keeps the lock readout only
  const lockNote = h('p', { class: 'warning', role: 'status' });
  const distanceNote = h('p', { class: 'value' });
  const rankNote = h('p', { class: 'value' });
  return {
    id: 'lock-readout',
    el: h('div', { class: 'card' }, ringsNote, lockNote, distanceNote, rankNote),
    update(_state, d) {
      const rings = d.ringFactors.map((f) => `${GREEK[f.index]} (${AXES[f.axis]})`).join(' → ');
      const product = d.ringFactors.map((f) => `R${AXES[f.axis]}(${GREEK[f.index]})`).join(' ');
      setText(ringsNote, t(d.intrinsic ? 'euler.ringsIntrinsic' : 'euler.ringsExtrinsic', { rings, product }));
      setText(lockNote, d.locked ? t('euler.lockNow', { what: lockCombination(d) }) : '');
      // a distance to the lock of 10⁻⁴° is not 0,00°: tiny non-zero values in × 10ⁿ form
      const distance = format.angle(d.distanceShownDeg, 'angleDistance', 'scientific');
      setText(distanceNote, t('euler.lockDistance', { distance }));
      // σ_max and σ_mid stay in [1, √2]; σ_min is the one whose scale matters
      const sigma = [
        format.number(d.sigma[0], 'det'),
        format.number(d.sigma[1], 'det'),
        format.magnitude(d.sigma[2], 'magnitude'),
      ].join(listSeparator(ctx.lang));
      setText(rankNote, t(d.rank < 3 ? 'euler.rankSingular' : 'euler.rank', { rank: d.rank, sigma }));
    },
  };
}

export function gimbalCard(ctx: PageContext<State>): Card<State, Derived> {
  const view = gimbalView(ctx);
  const readout = lockReadout(ctx);
  return cardGroup('stage', h('div', { class: 'stage' }, view.el, readout.el), [view, readout]);
}
