/**
 * Where things fall on the home view's screen plane, in its right and up coordinates: the teapot's box,
 * a label beside it, the world axes' lengths that keep their labels clear, and the points the view frames.
 */
import * as THREE from 'three';
import { homeScreenBasis } from '../../../render/viewport';
import { meshData } from '../../../render/meshes';
import { mat4, type Mat4, type Vec3 } from '../../../math';
import { MESH, meshCentres } from '../state';

/** A box on the home view's screen plane: minRight, minUp, maxRight, maxUp. */
export type ScreenBox = readonly [number, number, number, number];
/** The world axes' lengths to try, the usual one first: its labels go where no teapot, point or name is. */
const AXIS_LENGTHS = [1.7, 1.4, 2.2, 2.6, 3.0, 3.4, 3.8, 4.2, 1.1, 0.8];
export const AXIS_LENGTH = AXIS_LENGTHS[0]!;
/** Half a label on the home view (scene units, at the framed distance) and the gap to what it names. */
const LABEL_HALF = 0.16;

export const { right, up } = homeScreenBasis();
const onScreen = (p: THREE.Vector3) => [p.dot(right), p.dot(up)] as const;

/** Where the teapot placed by m covers the home view. */
export function teapotBox(m: Mat4): ScreenBox {
  const pts = meshData(MESH).positions.map((c) => onScreen(new THREE.Vector3(...mat4.transformPoint(m, c))));
  return [
    Math.min(...pts.map((p) => p[0])),
    Math.min(...pts.map((p) => p[1])),
    Math.max(...pts.map((p) => p[0])),
    Math.max(...pts.map((p) => p[1])),
  ];
}

export function pointBox(p: THREE.Vector3, half = LABEL_HALF): ScreenBox {
  const [x, y] = onScreen(p);
  return [x - half, y - half, x + half, y + half];
}

/** A label's point just above (side 1) or below (−1) the teapot placed by m, on screen. */
export function besideTeapot(m: Mat4, side: 1 | -1): THREE.Vector3 {
  const centre = new THREE.Vector3(...mat4.transformPoint(m, meshCentres().boxCentre));
  const box = teapotBox(m);
  const edge = side === 1 ? box[3] : box[1];
  return centre.addScaledVector(up, edge - onScreen(centre)[1] + side * 0.14);
}

/** Each axis as long as the first length whose label is clear of the obstacles (its line and label scaled together). */
export function placeAxes(axes: THREE.Group, obstacles: readonly ScreenBox[]): void {
  [0, 1, 2].forEach((i) => {
    const line = axes.children[2 * i]!,
      tag = axes.children[2 * i + 1]!;
    const direction = new THREE.Vector3().setComponent(i, 1);
    const at = (length: number) => direction.clone().multiplyScalar(length + 0.15);
    // how far the label is outside the nearest obstacle (negative: inside it)
    const clearance = (length: number) => {
      const [x, y] = onScreen(at(length));
      return Math.min(
        ...obstacles.map((b) =>
          Math.max(b[0] - LABEL_HALF - x, x - b[2] - LABEL_HALF, b[1] - LABEL_HALF - y, y - b[3] - LABEL_HALF),
        ),
      );
    };
    const length =
      AXIS_LENGTHS.find((l) => clearance(l) > 0) ??
      AXIS_LENGTHS.reduce((a, b) => (clearance(b) > clearance(a) ? b : a));
    line.scale.setScalar(length / AXIS_LENGTH);
    tag.position.copy(at(length));
  });
}

/**
 * The points that keep the teapot whole about every eighth point of a path (at `offset`), as the home view sees it:
 * a disc of radius `reach` in its screen plane.
 */
export function framedAbout(path: readonly Vec3[], offset: THREE.Vector3, reach: number): [number, number, number][] {
  const framed: [number, number, number][] = [];
  path.forEach((p, k) => {
    if (k % 8 !== 0) return;
    for (const [a, b] of [
      [1, 0],
      [-1, 0],
      [0, 1],
      [0, -1],
    ] as const) {
      framed.push(
        new THREE.Vector3(...p)
          .add(offset)
          .addScaledVector(right, a * reach)
          .addScaledVector(up, b * reach)
          .toArray(),
      );
    }
  });
  return framed;
}
