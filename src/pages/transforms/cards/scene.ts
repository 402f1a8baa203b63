/**
 * The scene: the teapot moved by the mode's M one step at a time (two lanes side by side for TR and RT, each
 * with the world's axes at its origin), the path of its origin (straight for a translation, an arc about the
 * origin for a turn), the pivot or the barycenter. What does not depend on t is set when it changes.
 */
import * as THREE from 'three';
import type { Viewport } from '../../../render/viewport';
import { setText } from '../../../ui/dom';
import type { Translate } from '../../../i18n';
import { mat4, vec3, type Vec3 } from '../../../math';
import { stepsProduct, type Derived, type Lane, type LaneId, type State } from '../state';
import { COLOURS } from './colours';
import { besideTeapot, framedAbout, placeAxes, pointBox, right, teapotBox, type ScreenBox } from './scene-layout';
import {
  bodyColour,
  laneObjects,
  markerObjects,
  setMatrix,
  teapotGeometry,
  type LaneObjects,
  type Markers,
} from './scene-objects';

const LANE_COLOUR: Record<LaneId, string> = {
  m1: COLOURS.m1,
  m2: COLOURS.m2,
  pivot: COLOURS.m1,
  barycenter: COLOURS.m1,
  inverse: COLOURS.m1,
};
const LANE_NAME: Record<LaneId, string> = { m1: 'M₁ = TR', m2: 'M₂ = RT', pivot: 'M', barycenter: 'M', inverse: 'M' };
/** Along the home view's right, TR on the left and RT on the right. */
const LANE_SPACING = 4.4;

/** A lane where it starts: its place, its colour, its path, the radii of its turns and its name (order mode). */
function showLane(l: LaneObjects, lane: Lane | undefined, i: number, order: boolean): void {
  l.group.visible = lane !== undefined;
  if (!lane) return;
  const colour = LANE_COLOUR[lane.id];
  l.group.position.copy(right).multiplyScalar(order ? (i - 0.5) * LANE_SPACING : 0);
  setMatrix(l.ghost, lane.start);
  (l.moving.material as THREE.MeshStandardMaterial).color.set(bodyColour(colour));
  (l.path.line.material as THREE.LineBasicMaterial).color.set(colour);
  (l.centre.material as THREE.MeshStandardMaterial).color.set(colour);
  l.path.set(lane.path);
  // each turn's start and end joined to the origin: the arc is about the origin, whatever was done before
  const per = (lane.path.length - 1) / lane.steps.length;
  const radii = lane.steps.flatMap((s, k) =>
    s.kind === 'rotate' ? [lane.path[k * per]!, [0, 0, 0] as Vec3, lane.path[(k + 1) * per]!] : [],
  );
  l.radii.set(radii.length > 0 && radii.some((p) => vec3.length(p) > 1e-9) ? radii : []);
  l.name.element.style.color = colour;
  setText(l.name.element, order ? LANE_NAME[lane.id] : '');
  l.name.visible = order;
  l.name.position.set(0, -1.45, 0);
}

/** The pivot p₀ or p̄ (and the point it carries), p₀'s arc under R alone, the bounding box: shown in their modes. */
function showPoints(m: Markers, t: Translate, state: State, d: Derived): void {
  const mode = state.mode;
  const pivotLike = mode === 'pivot' || mode === 'barycenter';
  const point = mode === 'pivot' ? d.pivot.point : d.barycenter.point;
  const colour = mode === 'pivot' ? COLOURS.p0 : COLOURS.barycenter;
  for (const o of [m.pivotDot, m.pivotTag, m.carried]) o.visible = pivotLike;
  // R p₀ = p₀: no arc to draw
  for (const o of [m.aloneArc.line, m.aloneDot, m.aloneTag]) o.visible = mode === 'pivot' && d.pivot.fixed === null;
  for (const o of [m.boxDot, m.boxTag, m.boxOutline]) o.visible = mode === 'barycenter';
  (m.pivotDot.material as THREE.MeshStandardMaterial).color.set(colour);
  (m.carried.material as THREE.MeshStandardMaterial).color.set(colour);
  m.pivotTag.element.style.color = colour;
  setText(m.pivotTag.element, mode === 'pivot' ? 'p₀' : 'p̄');
  m.pivotDot.position.set(...point);
  // p̄ and the box centre are 0.07 apart: their names on either side
  m.pivotTag.position.set(...point).add(new THREE.Vector3(mode === 'pivot' ? 0 : -0.28, 0.2, 0));
  if (mode === 'pivot') {
    m.aloneArc.set(d.pivot.aloneArc);
    m.aloneDot.position.set(...d.pivot.Rp);
    m.aloneTag.position
      .set(...d.pivot.Rp)
      .addScaledVector(right, -0.4)
      .add(new THREE.Vector3(0, 0.12, 0)); // off the y axis's name
  }
  if (mode === 'barycenter') {
    const b = d.barycenter;
    m.boxDot.position.set(...b.boxCentre);
    m.boxOutline.position.set(...b.boxCentre);
    m.boxOutline.scale.set(...vec3.sub(b.mesh.boxMax, b.mesh.boxMin));
    m.boxTag.position.set(...b.boxCentre).add(new THREE.Vector3(0.35, -0.22, 0));
    setText(m.boxTag.element, t('transforms.boxCentreShort'));
  }
}

/** The inverse's teapot at M, and the name of where the teapot starts (every mode but TR against RT). */
function showEnds(m: Markers, t: Translate, state: State, d: Derived): void {
  const mode = state.mode;
  for (const o of [m.atM, m.atMTag]) o.visible = mode === 'inverse';
  m.startTag.visible = mode !== 'order';
  if (mode === 'inverse') {
    setMatrix(m.atM, d.inverse.M);
    m.atMTag.position.copy(besideTeapot(d.inverse.M, 1));
  }
  setText(m.startTag.element, t(mode === 'inverse' ? 'transforms.startInverse' : 'transforms.start'));
  m.startTag.position.copy(besideTeapot(d.lanes[0]!.start, -1));
}

/** The axes' labels clear of each teapot where it starts and ends, of the points and of their names. */
function clearAxes(lanes: readonly LaneObjects[], m: Markers, state: State, d: Derived): void {
  lanes.forEach((l, i) => {
    const lane = d.lanes[i];
    if (!lane) return;
    const obstacles: ScreenBox[] = [
      teapotBox(lane.start),
      teapotBox(mat4.multiply(stepsProduct(lane.steps, 1), lane.start)),
    ];
    if (state.mode === 'order') obstacles.push(pointBox(l.name.position));
    if (i === 0) {
      const named = [m.pivotDot, m.pivotTag, m.aloneDot, m.aloneTag, m.boxDot, m.boxTag, m.atMTag, m.startTag];
      obstacles.push(...named.filter((o) => o.visible).map((o) => pointBox(o.position)));
      if (state.mode === 'inverse') obstacles.push(teapotBox(d.inverse.M));
    }
    placeAxes(l.axes, obstacles);
  });
}

/**
 * What moves, centred on the view's target (the teapot may sit at t, far from the origin), and kept whole by the
 * home view: every lane's path with the teapot about it (a phone, a compact embed).
 */
function centreAndFrame(viewport: Viewport, lanes: readonly LaneObjects[], state: State, d: Derived): void {
  const box = new THREE.Box3();
  lanes.forEach((l, i) => {
    for (const p of d.lanes[i]?.path ?? []) box.expandByPoint(new THREE.Vector3(...p).add(l.group.position));
  });
  const centre = box.getCenter(new THREE.Vector3());
  for (const l of lanes) l.group.position.sub(centre);
  const reach = state.mode === 'inverse' ? Math.max(1, Math.abs(state.s)) : 1;
  viewport.frame(lanes.flatMap((l, i) => framedAbout(d.lanes[i]?.path ?? [], l.group.position, reach)));
}

/** The scene of the stage: its update sets the lanes and points when they change, and moves the teapots with t. */
export function sceneOf(viewport: Viewport, t: Translate): { update(state: State, d: Derived): void } {
  const geometry = teapotGeometry();
  const lanes = laneObjects(viewport.scene, geometry);
  const markers = markerObjects(lanes[0]!.group, geometry);
  let shownLanes: Derived['lanes'] | null = null;
  return {
    update(state, d) {
      if (shownLanes !== d.lanes) {
        shownLanes = d.lanes;
        lanes.forEach((l, i) => showLane(l, d.lanes[i], i, state.mode === 'order'));
        showPoints(markers, t, state, d);
        showEnds(markers, t, state, d);
        clearAxes(lanes, markers, state, d);
        centreAndFrame(viewport, lanes, state, d);
      }
      lanes.forEach((l, i) => {
        const lane = d.lanes[i];
        if (!lane) return;
        const m = mat4.multiply(d.at[i]!, lane.start);
        setMatrix(l.moving, m);
        l.centre.position.set(...mat4.transformPoint(m, [0, 0, 0]));
      });
      const mode = state.mode;
      if (mode === 'pivot' || mode === 'barycenter') {
        const point = mode === 'pivot' ? d.pivot.point : d.barycenter.point;
        markers.carried.position.set(...mat4.transformPoint(d.at[0]!, point));
      }
      viewport.requestRender();
    },
  };
}
