/**
 * The 3D view: four bodies side by side (matrix lerp, Euler lerp, LERP, SLERP), each on its unit sphere with
 * the path of one body point, ticked every 0.1 of t; at t = 0 or 1, dragging a body turns that end.
 */
import * as THREE from 'three';
import { createViewport, homeScreenBasis } from '../../../render/viewport';
import { glassSphere, label, marker, rotatedBody, tracedPoint } from '../../../render/objects';
import { trace } from '../../../render/gimbal';
import { arcballControl } from '../../../render/arcball-control';
import { mat3ToThreeMatrix4, vec3ToThree } from '../../../interop/three';
import { METHOD_COLOURS } from '../../../ui/palette';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat3, type Quat, type Vec3 } from '../../../math';
import {
  KEY_METHODS,
  METHODS,
  SAMPLES,
  TIP,
  perMethod,
  withEndTurned,
  type Derived,
  type KeyMethod,
  type KeysDerived,
  type Method,
  type State,
} from '../state';
import { KEY_METHOD_COLOUR, KEY_METHOD_NAME, METHOD_COLOUR, METHOD_LABEL } from './methods';

const BODY_SCALE = 0.55; // the body and its frame inside the unit sphere
/** Where each method sits on screen (right, up), in units of the scene: a 2×2 grid facing the home view. */
const SLOTS: Readonly<Record<Method, readonly [number, number]>> = {
  matrix: [-1.25, 1.3],
  euler: [1.25, 1.3],
  lerp: [-1.25, -1.3],
  slerp: [1.25, -1.3],
};
const FAINT_SLERP = new THREE.Color(METHOD_COLOURS.slerp).lerp(new THREE.Color(0xffffff), 0.6).getHex();
const OTHER_WAY = 0x6b7280;
/** Ticks along each path every 0.1 of t: their spacing is the method's speed. */
const TICK_EVERY = SAMPLES / 10;

interface Slot {
  readonly group: THREE.Group;
  readonly body: THREE.Group;
  readonly path: ReturnType<typeof trace>;
  readonly faint: ReturnType<typeof trace> | null;
  readonly ticks: THREE.Points;
  readonly dot: THREE.Mesh;
}

/** A method's body on its sphere, its path, ticks and dot; `faint`: SLERP's path drawn under it, to compare. */
function createSlot(css: string, name: string, position: THREE.Vector3, faint: boolean): Slot {
  const colour = new THREE.Color(css).getHex();
  const group = new THREE.Group();
  group.position.copy(position);
  const sphere = glassSphere();
  // its frame's x′ y′ z′ names, four times over, would hide the paths: the coloured arrows say it
  const body = rotatedBody(false);
  body.matrixAutoUpdate = false;
  const tip = tracedPoint(0, 1 / BODY_SCALE, 0x5a6270);
  tip.quaternion.setFromUnitVectors(new THREE.Vector3(1, 0, 0), vec3ToThree(TIP));
  body.add(tip);
  const path = trace(colour);
  const faintPath = faint ? trace(FAINT_SLERP) : null;
  const ticks = new THREE.Points(
    new THREE.BufferGeometry(),
    new THREE.PointsMaterial({ color: colour, size: 6, sizeAttenuation: false }),
  );
  ticks.frustumCulled = false;
  const dot = marker(colour, 0.075);
  const tag = label(name, 'method');
  tag.element.style.color = css;
  tag.position.set(0, 1.2, 0);
  group.add(sphere, body, path.line, ...(faintPath ? [faintPath.line] : []), ticks, dot, tag);
  return { group, body, path, faint: faintPath, ticks, dot };
}

const tickPoints = (points: readonly Vec3[]) =>
  new THREE.Float32BufferAttribute(points.filter((_, i) => i % TICK_EVERY === 0).flat(), 3);

export function methodsScene(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const viewport = createViewport(t, 2.6);
  const { right, up } = homeScreenBasis();
  const slots = perMethod((m) => {
    const [r, u] = SLOTS[m];
    const at = right.clone().multiplyScalar(r).add(up.clone().multiplyScalar(u));
    const slot = createSlot(METHOD_COLOUR[m], t(METHOD_LABEL[m]), at, m !== 'slerp');
    viewport.scene.add(slot.group);
    return slot;
  });
  // at t = 0 every body shows R1 and at t = 1 R2: there, dragging any of them turns that end (the ArcBall)
  let shownEnds: { t: number; q1: Quat; q2: Quat } | null = null;
  let keyMode = false;
  const atEnd = () => !keyMode && shownEnds !== null && (shownEnds.t === 0 || shownEnds.t === 1);
  for (const m of METHODS) {
    arcballControl(viewport, {
      center: slots[m].group.position.toArray(),
      radius: 1,
      enabled: atEnd,
      orientation: () => (shownEnds!.t === 0 ? shownEnds!.q1 : shownEnds!.q2),
      onTurn: (next) => ctx.setState(withEndTurned(ctx.getState(), shownEnds!.t === 0 ? 'from' : 'to', next)),
    });
  }
  const otherWay = trace(OTHER_WAY, true); // in the SLERP slot: the way round not taken, when q1 · q2 < 0
  slots.slerp.group.add(otherWay.line);
  const bodyMatrix = new THREE.Matrix4();
  const scale = new THREE.Matrix4().makeScale(BODY_SCALE, BODY_SCALE, BODY_SCALE);
  let shownCurves: Derived['curves'] | null = null;
  const keys = keysScene(ctx, viewport);
  const orUndefined = (x: number | null) => (x === null ? t('interpolation.undefined') : format.angle(x));
  return {
    id: 'methods-view',
    el: viewport.el,
    update(state, derived) {
      const { at, curves, ends } = derived;
      shownEnds = { t: state.t, q1: ends.q1, q2: ends.q2 };
      keyMode = derived.keys !== null;
      for (const m of METHODS) slots[m].group.visible = !keyMode;
      if (keys.update(state, derived.keys)) return;
      if (curves !== shownCurves) {
        // only when the ends change: scrubbing t hands back the same curves
        shownCurves = curves;
        for (const m of METHODS) {
          slots[m].path.set(curves.paths[m]);
          slots[m].faint?.set(curves.paths.slerp);
          slots[m].ticks.geometry.setAttribute('position', tickPoints(curves.paths[m]));
        }
        otherWay.set(curves.otherSlerpPath);
        otherWay.line.visible = !ends.shortAlready;
      }
      // the bodies: the matrix lerp's is M(t) as it is (it shrinks and shears), the others their rotation
      for (const m of METHODS) {
        const M = m === 'matrix' ? at.M : mat3.fromQuat(at.q[m] ?? at.q.slerp!);
        slots[m].body.matrix.copy(bodyMatrix.copy(mat3ToThreeMatrix4(M)).multiply(scale));
        slots[m].body.matrixWorldNeedsUpdate = true;
        slots[m].dot.position.set(...at.points[m]);
      }
      viewport.requestRender();
      viewport.describe(
        t('interpolation.describe', {
          t: format.number(state.t, 't'),
          det: format.number(at.det, 'det'),
          euler: orUndefined(at.angleDeg.euler),
          lerp: orUndefined(at.angleDeg.lerp),
          slerp: orUndefined(at.angleDeg.slerp),
        }),
      );
    },
  };
}

/** Where the two methods of many keys sit on screen (right, up): side by side. */
const KEY_SLOTS: Readonly<Record<KeyMethod, readonly [number, number]>> = { keySlerp: [-1.25, 0], squad: [1.25, 0] };

/**
 * Many keys: piecewise SLERP and SQUAD on their spheres, each with its path, its ticks every 0.1 of t and the traced
 * point at the keys. `update` shows them (true) with many keys, hides them (false) with two.
 */
function keysScene(ctx: PageContext<State>, viewport: ReturnType<typeof createViewport>) {
  const { t, format } = ctx;
  const { right, up } = homeScreenBasis();
  const bodyMatrix = new THREE.Matrix4();
  const scale = new THREE.Matrix4().makeScale(BODY_SCALE, BODY_SCALE, BODY_SCALE);
  const keySlot = (m: KeyMethod) => {
    const [r, u] = KEY_SLOTS[m];
    const at = right.clone().multiplyScalar(r).add(up.clone().multiplyScalar(u));
    const slot = createSlot(KEY_METHOD_COLOUR[m], t(KEY_METHOD_NAME[m]), at, false);
    const keyMarks = new THREE.Points(
      new THREE.BufferGeometry(),
      new THREE.PointsMaterial({ color: OTHER_WAY, size: 11, sizeAttenuation: false }),
    );
    keyMarks.frustumCulled = false;
    slot.group.add(keyMarks);
    slot.group.visible = false;
    viewport.scene.add(slot.group);
    return { ...slot, keyMarks };
  };
  const slots = { keySlerp: keySlot('keySlerp'), squad: keySlot('squad') };
  let shownCurves: KeysDerived['curves'] | null = null;
  return {
    update(state: State, keys: KeysDerived | null): boolean {
      for (const m of KEY_METHODS) slots[m].group.visible = keys !== null;
      if (keys === null) return false;
      if (keys.curves !== shownCurves) {
        shownCurves = keys.curves;
        for (const m of KEY_METHODS) {
          slots[m].path.set(keys.curves.paths[m]);
          slots[m].ticks.geometry.setAttribute('position', tickPoints(keys.curves.paths[m]));
          slots[m].keyMarks.geometry.setAttribute(
            'position',
            new THREE.Float32BufferAttribute(keys.curves.keyPoints.flat(), 3),
          );
        }
      }
      for (const m of KEY_METHODS) {
        slots[m].body.matrix.copy(bodyMatrix.copy(mat3ToThreeMatrix4(mat3.fromQuat(keys.at.q[m]))).multiply(scale));
        slots[m].body.matrixWorldNeedsUpdate = true;
        slots[m].dot.position.set(...keys.at.points[m]);
      }
      viewport.requestRender();
      viewport.describe(
        t('interpolation.keysDescribe', {
          t: format.number(state.t, 't'),
          n: keys.n,
          apart: format.angle(keys.at.apartDeg),
        }),
      );
      return true;
    },
  };
}
