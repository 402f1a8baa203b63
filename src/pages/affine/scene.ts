/**
 * Three lanes side by side (naive lerp, the seven steps, rigid), each with the key frames as ghosts, an
 * onion skin and the body at M(t), its nose's path, and its name with det M(t).
 */
import * as THREE from 'three';
import { homeScreenBasis, type Viewport } from '../../render/viewport';
import { doubleSidedMarker, label } from '../../render/objects';
import { trace } from '../../render/gimbal';
import { mat4ToThree } from '../../interop/three';
import type { Formats } from '../../ui/format';
import type { Translate } from '../../i18n';
import { mat4, type Mat4 } from '../../math';
import { METHODS, NOSE, ONION_T, type Derived, type Method, type State } from './state';
import { METHOD_COLOUR, METHOD_NAME } from './methods';

const LANE_SPACING = 3.6;
const LANE_SCALE = 1.05;
const BOX: [number, number, number] = [1.5, 0.5, 1.0];

/**
 * The body: a box with an orange nose, drawn as any 4×4 makes it (both faces lit: a reflection turns it inside out).
 */
function body(color: string): THREE.Group {
  const group = new THREE.Group();
  group.matrixAutoUpdate = false;
  const tint = new THREE.Color(color).lerp(new THREE.Color(0xffffff), 0.7);
  const box = new THREE.Mesh(
    new THREE.BoxGeometry(...BOX),
    new THREE.MeshStandardMaterial({ color: tint, roughness: 0.6, side: THREE.DoubleSide }),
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
    .multiplyScalar((k - 1) * LANE_SPACING)
    .add(new THREE.Vector3(0, -0.2, 0));
  group.scale.setScalar(LANE_SCALE);
  const colour = METHOD_COLOUR[method];
  const ghosts = [outline(0x8a9099), outline(0x8a9099)];
  const onion = ONION_T.map(() => outline(new THREE.Color(colour).lerp(new THREE.Color(0xffffff), 0.55)));
  const moving = body(colour);
  const path = trace(new THREE.Color(colour).getHex());
  const tip = doubleSidedMarker(new THREE.Color(colour).getHex(), 0.07);
  const name = label('', 'method');
  name.element.style.color = colour;
  name.position.set(0, k === 1 ? 2.3 : -1.25, 0); // the middle lane's name above: at 1024 px the three would touch
  group.add(...ghosts, ...onion, moving, path.line, tip, name);
  viewport.scene.add(group);
  return { method, ghosts, onion, moving, path, tip, name };
}
type Lane = ReturnType<typeof createLane>;

interface Scene {
  readonly viewport: Viewport;
  readonly lanes: readonly Lane[];
  readonly keyLabels: readonly THREE.Object3D[];
  /** The home view's right, along which the lanes lie. */
  readonly right: THREE.Vector3;
}

/** What depends on the keys only: the ghosts, the onion skins, the paths, the home view, the keys' names. */
function placeKeys(scene: Scene, state: State, d: Derived) {
  const { viewport, lanes, keyLabels, right } = scene;
  for (const lane of lanes) {
    setMatrix(lane.ghosts[0]!, state.m1);
    setMatrix(lane.ghosts[1]!, state.m2);
    lane.onion.forEach((o, i) => setMatrix(o, d.onion[i]![lane.method]));
    lane.path.set(d.nosePaths[lane.method]);
  }
  // the three lanes are wider than they are tall: the home view keeps the outer ones whole (a phone, a compact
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
  // each key named beside its centre, M₁ on the left and M₂ on the right: apart even when the two boxes overlap
  keyLabels.forEach((l, i) =>
    l.position
      .set(...mat4.transformPoint(i === 0 ? state.m1 : state.m2, [0, 0, 0]))
      .addScaledVector(right, i === 0 ? -1.35 : 1.35),
  );
}

/** The lanes in the viewport's scene; their update sets them to the state (the keys' part only when they change). */
export function createLanes(viewport: Viewport, t: Translate, format: Formats) {
  const { right } = homeScreenBasis();
  const lanes = METHODS.map((method, k) => createLane(viewport, method, k, right));
  // the key frames named once, in the first lane
  const keyLabels = [label('M₁', 'key'), label('M₂', 'key')];
  lanes[0]!.moving.parent!.add(...keyLabels);
  const scene: Scene = { viewport, lanes, keyLabels, right };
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
        lane.tip.position.set(...mat4.transformPoint(M, NOSE));
        const text = `${t(METHOD_NAME[lane.method])}\ndet ${format.number(d.at.det[lane.method], 'det')}`;
        if (lane.name.element.textContent !== text) lane.name.element.textContent = text;
      }
      viewport.requestRender();
    },
  };
}
