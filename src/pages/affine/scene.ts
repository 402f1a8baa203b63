/**
 * Four lanes side by side (naive lerp, the seven steps, rigid, screw), each with the key frames as ghosts, an
 * onion skin and the body at M(t), its nose's path, and its name with det M(t). The screw's lane traces the origin
 * instead (its helix, beside rigid only's straight path of the origin, dashed) and draws the screw axis.
 */
import * as THREE from 'three';
import { homeScreenBasis, keepLabelsOff, type Viewport } from '../../render/viewport';
import { doubleSidedMarker, label, pathTube } from '../../render/objects';
import { trace } from '../../render/gimbal';
import { mat4ToThree } from '../../interop/three';
import type { Formats } from '../../ui/format';
import type { Translate } from '../../i18n';
import { mat4, vec3, type Mat4, type Vec3 } from '../../math';
import { METHODS, NOSE, ONION_T, type Derived, type Method, type State } from './state';
import { METHOD_COLOURS } from '../../ui/palette';
import { METHOD_COLOUR, METHOD_NAME } from './methods';

const LANE_SPACING = 3.2;
const LANE_SCALE = 1.05;
const BOX: [number, number, number] = [1.5, 0.5, 1.0];

/**
 * The body: a box with an orange nose, drawn as any 4×4 makes it (both faces lit: a reflection turns it inside out).
 * See-through, the screw's: the origin's paths and the axis run through it.
 */
function body(color: string, seeThrough = false): THREE.Group {
  const group = new THREE.Group();
  group.matrixAutoUpdate = false;
  const tint = new THREE.Color(color).lerp(new THREE.Color(0xffffff), 0.7);
  const box = new THREE.Mesh(
    new THREE.BoxGeometry(...BOX),
    new THREE.MeshStandardMaterial({
      color: tint,
      roughness: 0.6,
      side: THREE.DoubleSide,
      ...(seeThrough ? { transparent: true, opacity: 0.45, depthWrite: false } : {}),
    }),
  );
  const nose = new THREE.Mesh(
    new THREE.BoxGeometry(0.12, BOX[1], BOX[2]),
    new THREE.MeshStandardMaterial({ color: 0xe69f00, roughness: 0.5, side: THREE.DoubleSide }),
  );
  nose.position.x = BOX[0] / 2 + 0.06;
  const edges = new THREE.LineSegments(new THREE.EdgesGeometry(box.geometry), new THREE.LineBasicMaterial({ color }));
  group.add(box, nose, edges);
  return group;
}

/** The box's edges only: a key frame's ghost or a step of the onion skin. */
function outline(color: THREE.ColorRepresentation): THREE.LineSegments {
  const edges = new THREE.LineSegments(
    new THREE.EdgesGeometry(new THREE.BoxGeometry(...BOX)),
    new THREE.LineBasicMaterial({ color }),
  );
  edges.matrixAutoUpdate = false;
  return edges;
}

const setMatrix = (o: THREE.Object3D, m: Mat4) => {
  o.matrix.copy(mat4ToThree(m));
  o.matrixWorldNeedsUpdate = true;
};

/** One method's lane, the k-th from the left on the home view's screen: its objects, added to the scene. */
function createLane(viewport: Viewport, method: Method, k: number, right: THREE.Vector3) {
  const group = new THREE.Group();
  group.position
    .copy(right)
    .multiplyScalar((k - (METHODS.length - 1) / 2) * LANE_SPACING)
    .add(new THREE.Vector3(0, -0.2, 0));
  group.scale.setScalar(LANE_SCALE);
  const colour = METHOD_COLOUR[method];
  const ghosts = [outline(0x8a9099), outline(0x8a9099)];
  const onion = ONION_T.map(() => outline(new THREE.Color(colour).lerp(new THREE.Color(0xffffff), 0.55)));
  const moving = body(colour, method === 'screw');
  keepLabelsOff(moving); // the lane's names and the screw axis's move off the body it names
  const path = trace(new THREE.Color(colour).getHex());
  const tip = doubleSidedMarker(new THREE.Color(colour).getHex(), 0.07);
  const name = label('', 'method');
  name.element.style.color = colour;
  group.add(...ghosts, ...onion, moving, path.line, tip, name);
  viewport.scene.add(group);
  return { method, ghosts, onion, moving, path, tip, name };
}
type Lane = ReturnType<typeof createLane>;

/** The traced point of a lane: the screw's traces the origin (its helix), every other lane the nose. */
const tracedPointOf = (method: Method): Vec3 => (method === 'screw' ? [0, 0, 0] : NOSE);

/** Half the length of the drawn screw axis; an axis farther than AXIS_FAR from the keys' origins is not drawn. */
const AXIS_HALF = 1.8;
const AXIS_FAR = 3;

/** A tube goes through every TUBE_STRIDE-th sample of its path, straight between them: fewer rings to build. */
const TUBE_STRIDE = 4;

/** The screw lane's own: its axis (named), the origin's helix, rigid only's path of the origin (gold) with its dot. */
function createScrewExtras(lane: Lane, t: Translate) {
  const axis = pathTube(METHOD_COLOURS.screw, 0.012);
  const helix = pathTube(METHOD_COLOURS.screw, 0.03, TUBE_STRIDE);
  const rigidPath = pathTube(METHOD_COLOURS.rigid, 0.03, TUBE_STRIDE);
  const rigidTip = doubleSidedMarker(new THREE.Color(METHOD_COLOURS.rigid).getHex(), 0.07);
  const axisName = label(t('affine.screwAxisLabel'), 'method');
  axisName.element.style.color = METHOD_COLOURS.screw;
  lane.path.line.visible = false; // the helix of the origin instead of the nose's line
  lane.moving.parent!.add(axis.group, helix.group, rigidPath.group, rigidTip, axisName);
  return { axis, axisName, helix, rigidPath, rigidTip };
}
type ScrewExtras = ReturnType<typeof createScrewExtras>;

/** Past the drawn bodies, the air before a name (lane units): half a two-line label and a little more. */
const NAME_CLEARANCE = 0.55;

/** The corners of a lane's drawn key frames and onion skins, in the lane's own frame (it is moved and scaled only). */
function laneCorners(lane: Lane): THREE.Vector3[] {
  const group = lane.moving.parent!;
  return [...lane.ghosts, ...lane.onion].flatMap((o) => {
    const box = new THREE.Box3().setFromObject(o);
    return [0, 1, 2, 3, 4, 5, 6, 7].map((i) =>
      group.worldToLocal(
        new THREE.Vector3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z),
      ),
    );
  });
}

/**
 * The axis line near the keys: through the axis point nearest the middle of p₁ and p₂; none when far or absent. Its
 * name goes at the end that points down the screen (or right, for an axis across it: the screw's lane is the last),
 * past the bodies along the axis, so that it names the line and not a body.
 */
function placeScrewAxis(extras: ScrewExtras, d: Derived, corners: readonly THREE.Vector3[], basis: ScreenBasis) {
  const { direction: n, point: c, p1, p2 } = d.screw;
  const mid = vec3.lerp(p1, p2, 0.5);
  const foot = n && c ? vec3.add(c, vec3.scale(n, vec3.dot(vec3.sub(mid, c), n))) : null;
  const shown = foot !== null && vec3.length(vec3.sub(foot, mid)) <= AXIS_FAR;
  extras.axis.group.visible = extras.axisName.visible = shown;
  if (!shown) return;
  const axis = new THREE.Vector3(...n!);
  const up = axis.dot(basis.up);
  const side = Math.abs(up) >= 0.3 ? (up > 0 ? -1 : 1) : axis.dot(basis.right) >= 0 ? 1 : -1;
  const along = (p: THREE.Vector3) => side * vec3.dot(vec3.sub([p.x, p.y, p.z], foot), n!);
  const reach = Math.max(AXIS_HALF, ...corners.map(along));
  const toward = vec3.scale(n!, side);
  const end = vec3.add(foot, vec3.scale(toward, reach));
  extras.axis.set([vec3.sub(foot, vec3.scale(toward, AXIS_HALF)), end]);
  extras.axisName.position.set(...vec3.add(end, vec3.scale(toward, NAME_CLEARANCE)));
}

/** Each lane's name above or below its bodies (every other one above: side by side at 1024 px they would touch). */
function placeLaneName(lane: Lane, k: number, corners: readonly THREE.Vector3[]) {
  const ys = corners.map((p) => p.y);
  lane.name.position.set(0, k % 2 === 1 ? Math.max(...ys) + NAME_CLEARANCE : Math.min(...ys) - NAME_CLEARANCE, 0);
}

type ScreenBasis = ReturnType<typeof homeScreenBasis>;

interface Scene {
  readonly viewport: Viewport;
  readonly lanes: readonly Lane[];
  readonly screw: ScrewExtras;
  readonly keyLabels: readonly THREE.Object3D[];
  /** The home view's right, along which the lanes lie. */
  readonly right: THREE.Vector3;
  readonly basis: ScreenBasis;
}

/** What depends on the keys only: the ghosts, the onion skins, the paths, the home view, the keys' names. */
function placeKeys(scene: Scene, state: State, d: Derived) {
  const { viewport, lanes, keyLabels, right } = scene;
  for (const lane of lanes) {
    setMatrix(lane.ghosts[0]!, state.m1);
    setMatrix(lane.ghosts[1]!, state.m2);
    lane.onion.forEach((o, i) => setMatrix(o, d.onion[i]![lane.method]));
    if (lane.method !== 'screw') lane.path.set(d.nosePaths[lane.method]);
  }
  scene.screw.helix.set(d.originPaths.screw);
  scene.screw.rigidPath.set(d.originPaths.rigid);
  // the four lanes are wider than they are tall: the home view keeps the outer ones whole (a phone, a compact
  // embed); each key frame's own box, not one box around the lanes (it lies across the home view's diagonal and
  // would keep the camera far from bodies that fill a wide view)
  viewport.scene.updateMatrixWorld();
  const corners = lanes.flatMap((lane) =>
    lane.ghosts
      .map((ghost) => new THREE.Box3().expandByObject(ghost))
      .flatMap((box) =>
        [0, 1, 2, 3, 4, 5, 6, 7].map(
          (i) => [i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z] as const,
        ),
      ),
  );
  viewport.frame(corners);
  lanes.forEach((lane, k) => {
    const own = laneCorners(lane);
    placeLaneName(lane, k, own);
    if (lane.method === 'screw') placeScrewAxis(scene.screw, d, own, scene.basis);
  });
  // each key named beside its centre, M₁ on the left and M₂ on the right: apart even when the two boxes overlap
  keyLabels.forEach((l, i) =>
    l.position
      .set(...mat4.transformPoint(i === 0 ? state.m1 : state.m2, [0, 0, 0]))
      .addScaledVector(right, i === 0 ? -1.35 : 1.35),
  );
}

/** The lanes in the viewport's scene; their update sets them to the state (the keys' part only when they change). */
export function createLanes(viewport: Viewport, t: Translate, format: Formats) {
  const basis = homeScreenBasis();
  const { right } = basis;
  const lanes = METHODS.map((method, k) => createLane(viewport, method, k, right));
  // the key frames named once, in the first lane
  const keyLabels = [label('M₁', 'key'), label('M₂', 'key')];
  lanes[0]!.moving.parent!.add(...keyLabels);
  const screw = createScrewExtras(
    lanes.find((lane) => lane.method === 'screw')!,
    t,
  );
  const scene: Scene = { viewport, lanes, keyLabels, right, basis, screw };
  let shownKeys: readonly Mat4[] | null = null;
  return {
    update(state: State, d: Derived) {
      if (shownKeys?.[0] !== state.m1 || shownKeys[1] !== state.m2) {
        shownKeys = [state.m1, state.m2];
        placeKeys(scene, state, d);
      }
      for (const lane of lanes) {
        const M = d.at.M[lane.method];
        setMatrix(lane.moving, M);
        lane.tip.position.set(...mat4.transformPoint(M, tracedPointOf(lane.method)));
        const text = `${t(METHOD_NAME[lane.method])}\ndet ${format.number(d.at.det[lane.method], 'det')}`;
        if (lane.name.element.textContent !== text) lane.name.element.textContent = text;
      }
      screw.rigidTip.position.set(...d.at.origin.rigid);
      viewport.requestRender();
    },
  };
}
