/**
 * The 3D pieces of the page, in the screen's frame (x right, y up, z towards the viewer; the plane z = 0 the screen,
 * the unit circle the ball's outline): the screen's disc and the lecture's projection surface over it.
 */
import * as THREE from 'three';
import { label } from '../../../render/objects';
import { trace } from '../../../render/gimbal';
import { quat, type Quat, type Vec3 } from '../../../math';
import { SCREEN_RADIUS, surfaceHeight } from '../state';

export const COLORS = {
  p1: 0x9a5b00,
  p2: 0xb2186b,
  axis: 0x222222,
  turn: 0x1b7837,
  path: 0x5e3c99,
  keyboard: 0x00697a,
  screen: 0x3b4350,
  seam: 0x5a6270,
  sphere: 0x6f9fd8,
  hyperbola: 0xe0b25a,
} as const;
export const css = (color: number): string => `#${color.toString(16).padStart(6, '0')}`;

/**
 * The screen's frame (x right, y up, z towards the viewer) laid in the world so that the surface's
 * height goes up: screen z is world y, screen y is world −z. The home view then sees the surface
 * from the side, its height plain.
 */
export const SCREEN_IN_WORLD: Quat = quat.fromAxisAngle([1, 0, 0], -Math.PI / 2);
export const toWorld = (q: Quat): Quat => quat.multiply(SCREEN_IN_WORLD, q);
export const toScreen = (q: Quat): Quat => quat.multiply(quat.conjugate(SCREEN_IN_WORLD), q);

/** The surface z = f(d) over the disc d ≤ SCREEN_RADIUS, coloured by its branch, translucent. */
function projectionSurface(): THREE.Mesh {
  // 3 000 triangles look as smooth as 9 000 here, and every frame of a drag draws them twice (the view
  // and the inset): a software renderer took a third less time per frame with these
  const rings = 24,
    sectors = 64;
  const positions: number[] = [],
    colors: number[] = [],
    index: number[] = [];
  const shade = new THREE.Color();
  const sphereTint = new THREE.Color(COLORS.sphere),
    hyperbolaTint = new THREE.Color(COLORS.hyperbola);
  for (let i = 0; i <= rings; i++) {
    const d = (i / rings) * SCREEN_RADIUS;
    const z = surfaceHeight(d);
    const tint = d < Math.SQRT1_2 ? sphereTint : hyperbolaTint;
    shade.copy(tint).lerp(new THREE.Color(0xffffff), 0.25 * z);
    for (let j = 0; j <= sectors; j++) {
      const a = (2 * Math.PI * j) / sectors;
      positions.push(d * Math.cos(a), d * Math.sin(a), z);
      colors.push(shade.r, shade.g, shade.b);
      if (i < rings && j < sectors) {
        const k = i * (sectors + 1) + j;
        index.push(k, k + sectors + 1, k + 1, k + 1, k + sectors + 1, k + sectors + 2);
      }
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
  geometry.setIndex(index);
  return new THREE.Mesh(
    geometry,
    new THREE.MeshBasicMaterial({
      vertexColors: true,
      transparent: true,
      opacity: 0.32,
      side: THREE.DoubleSide,
      depthWrite: false,
    }),
  );
}

/**
 * The screen's disc, its colour as vertex colours and without normals (an unlit material reads neither): the disc and
 * the projection surface then share their two shader programs, two fewer to compile before the first frame.
 */
function screenDiscGeometry(): THREE.BufferGeometry {
  const geometry = new THREE.CircleGeometry(SCREEN_RADIUS, 96);
  geometry.deleteAttribute('normal');
  const { r, g, b } = new THREE.Color(0xeef0f3);
  const count = geometry.getAttribute('position').count;
  const colors = new Float32Array(3 * count);
  for (let i = 0; i < count; i++) colors.set([r, g, b], 3 * i);
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  return geometry;
}

/** A circle of radius r at height z (about the z axis). */
const circle = (r: number, z: number, samples = 96): Vec3[] =>
  Array.from({ length: samples + 1 }, (_, i) => [
    r * Math.cos((2 * Math.PI * i) / samples),
    r * Math.sin((2 * Math.PI * i) / samples),
    z,
  ]);

/** The surface's profile along a direction: its shape at a glance, the seam included. */
const profile = (a: number): Vec3[] =>
  Array.from({ length: 61 }, (_, i) => {
    const d = (i / 60) * SCREEN_RADIUS;
    return [d * Math.cos(a), d * Math.sin(a), surfaceHeight(d)];
  });

/** The screen's disc, the ball's outline on it, its axes, and the projection surface over it, added to `screen`. */
export function addScreen(screen: THREE.Group): void {
  const disc = new THREE.Mesh(
    screenDiscGeometry(),
    new THREE.MeshBasicMaterial({
      vertexColors: true,
      transparent: true,
      opacity: 0.7,
      side: THREE.DoubleSide,
      depthWrite: false,
    }),
  );
  const outline = trace(COLORS.screen);
  outline.set(circle(1, 0));
  const screenEdge = trace(0xa9afb8);
  screenEdge.set(circle(SCREEN_RADIUS, 0));
  const seam = trace(COLORS.seam, true);
  seam.set(circle(Math.SQRT1_2, Math.SQRT1_2));
  const profiles = [0, 1, 2, 3].map((k) => {
    const line = trace(0x8a93a0);
    line.set(profile((k * Math.PI) / 4));
    return line.line;
  });
  const xTag = label('x', 'x'),
    yTag = label('y', 'y');
  xTag.position.set(SCREEN_RADIUS + 0.12, 0, 0);
  yTag.position.set(0, SCREEN_RADIUS + 0.12, 0);
  const axes = trace(0xa9afb8);
  axes.set([
    [-SCREEN_RADIUS, 0, 0],
    [SCREEN_RADIUS, 0, 0],
    [0, 0, 0],
    [0, -SCREEN_RADIUS, 0],
    [0, SCREEN_RADIUS, 0],
  ]);
  screen.add(disc, outline.line, screenEdge.line, seam.line, ...profiles, projectionSurface(), xTag, yTag, axes.line);
}
