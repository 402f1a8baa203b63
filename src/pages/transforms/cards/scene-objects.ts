/**
 * The scene's objects: per lane, the teapot where it starts (a ghost) and moving, its origin's path, the
 * radii of its turns and the world's axes; in the first lane, the pivot, R p₀, the bounding box, M and the
 * start's names.
 */
import * as THREE from 'three';
import { doubleSidedMarker, label, worldAxes } from '../../../render/objects';
import { trace } from '../../../render/gimbal';
import { meshData, meshGeometry } from '../../../render/meshes';
import { mat4ToThree } from '../../../interop/three';
import type { Mat4 } from '../../../math';
import { MESH } from '../state';
import { COLOURS } from './colours';
import { AXIS_LENGTH } from './scene-layout';

export const hex = (colour: string): number => new THREE.Color(colour).getHex();
/** A lane's colour on a teapot: lighter, for shading. */
export const bodyColour = (colour: string): THREE.Color =>
  new THREE.Color(colour).lerp(new THREE.Color(0xffffff), 0.45);

export const setMatrix = (o: THREE.Object3D, m: Mat4): void => {
  o.matrix.copy(mat4ToThree(m));
  o.matrixWorldNeedsUpdate = true;
};

export function coloured(text: string, colour: string): ReturnType<typeof label> {
  const tag = label(text, 'vector');
  tag.element.style.color = colour;
  return tag;
}

/** The teapot's geometry: every teapot of the scene draws it. */
export const teapotGeometry = (): THREE.BufferGeometry => meshGeometry(meshData(MESH));

function body(geometry: THREE.BufferGeometry, colour: string, opacity = 1): THREE.Mesh {
  const mesh = new THREE.Mesh(
    geometry,
    new THREE.MeshStandardMaterial({
      color: bodyColour(colour),
      roughness: 0.55,
      side: THREE.DoubleSide,
      transparent: opacity < 1,
      opacity,
      depthWrite: opacity === 1,
    }),
  );
  mesh.matrixAutoUpdate = false;
  return mesh;
}

export type LaneObjects = ReturnType<typeof laneObjects>[number];

/** Two lanes (TR and RT side by side; one in the other modes), each in its own group. */
export function laneObjects(scene: THREE.Scene, geometry: THREE.BufferGeometry) {
  const ghostMaterial = new THREE.MeshBasicMaterial({
    color: 0x9aa0aa,
    transparent: true,
    opacity: 0.22,
    depthWrite: false,
  });
  return [0, 1].map(() => {
    const group = new THREE.Group();
    const ghost = new THREE.Mesh(geometry, ghostMaterial);
    ghost.matrixAutoUpdate = false;
    const moving = body(geometry, COLOURS.m1);
    const path = trace(hex(COLOURS.m1));
    // the origin to where a turn starts and ends: it turns about the origin
    const radii = trace(hex(COLOURS.reference), true);
    const centre = doubleSidedMarker(hex(COLOURS.m1), 0.05);
    const name = label('', 'method');
    const axes = worldAxes(AXIS_LENGTH);
    group.add(axes, ghost, moving, path.line, radii.line, centre, name);
    scene.add(group);
    return { group, axes, ghost, moving, path, radii, centre, name };
  });
}

export type Markers = ReturnType<typeof markerObjects>;

/** The pivot p₀ (or p̄), fixed, and the same point carried along by M(t); R alone, in faint; the box; M; the start. */
export function markerObjects(group: THREE.Group, geometry: THREE.BufferGeometry) {
  const markers = {
    pivotDot: doubleSidedMarker(hex(COLOURS.p0), 0.06),
    pivotTag: coloured('p₀', COLOURS.p0),
    carried: doubleSidedMarker(hex(COLOURS.p0), 0.04),
    aloneArc: trace(hex(COLOURS.reference), true), // where R alone would carry p₀: about the origin
    aloneDot: doubleSidedMarker(hex(COLOURS.reference), 0.045),
    aloneTag: coloured('R p₀', COLOURS.reference),
    boxDot: doubleSidedMarker(hex(COLOURS.box), 0.035),
    boxTag: coloured('', COLOURS.box),
    // the bounding box itself, about the teapot where it starts: its centre is then plainly the box's, and p̄ is not
    boxOutline: new THREE.LineSegments(
      new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1)),
      new THREE.LineBasicMaterial({ color: hex(COLOURS.box), transparent: true, opacity: 0.55 }),
    ),
    atM: body(geometry, COLOURS.m1, 0.3), // inverse: the teapot at M, while it goes there and comes back
    atMTag: coloured('M', COLOURS.m1),
    startTag: coloured('', COLOURS.reference),
  };
  const m = markers;
  group.add(m.pivotDot, m.pivotTag, m.carried, m.aloneArc.line, m.aloneDot, m.aloneTag);
  group.add(m.boxDot, m.boxTag, m.atM, m.atMTag, m.startTag, m.boxOutline);
  return markers;
}
