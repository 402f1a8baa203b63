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
import { METHODS, SAMPLES, TIP, perMethod, withEndTurned, type Derived, type Method, type State } from '../state';
import { METHOD_COLOUR, METHOD_LABEL } from './methods';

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

function createSlot(method: Method, name: string, position: THREE.Vector3): Slot {
  const colour = new THREE.Color(METHOD_COLOUR[method]).getHex();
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
  const faint = method === 'slerp' ? null : trace(FAINT_SLERP);
  const ticks = new THREE.Points(
    new THREE.BufferGeometry(),
    new THREE.PointsMaterial({ color: colour, size: 6, sizeAttenuation: false }),
  );
  ticks.frustumCulled = false;
  const dot = marker(colour, 0.075);
  const tag = label(name, 'method');
  tag.element.style.color = METHOD_COLOUR[method];
  tag.position.set(0, 1.2, 0);
  group.add(sphere, body, path.line, ...(faint ? [faint.line] : []), ticks, dot, tag);
  return { group, body, path, faint, ticks, dot };
}

const tickPoints = (points: readonly Vec3[]) =>
  new THREE.Float32BufferAttribute(points.filter((_, i) => i % TICK_EVERY === 0).flat(), 3);

export function methodsScene(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const viewport = createViewport(t, 2.6);
  const { right, up } = homeScreenBasis();
  const slots = perMethod((m) => {
    const [r, u] = SLOTS[m];
    const slot = createSlot(m, t(METHOD_LABEL[m]), right.clone().multiplyScalar(r).add(up.clone().multiplyScalar(u)));
    viewport.scene.add(slot.group);
    return slot;
  });
  // at t = 0 every body shows R1 and at t = 1 R2: there, dragging any of them turns that end (the ArcBall)
  let shownEnds: { t: number; q1: Quat; q2: Quat } | null = null;
  const atEnd = () => shownEnds !== null && (shownEnds.t === 0 || shownEnds.t === 1);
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
  const orUndefined = (x: number | null) => (x === null ? t('interpolation.undefined') : format.angle(x));
  return {
    id: 'methods-view',
    el: viewport.el,
    update(state, { at, curves, ends }) {
      shownEnds = { t: state.t, q1: ends.q1, q2: ends.q2 };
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
