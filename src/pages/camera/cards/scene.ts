/** The 3D pieces of the page: the colours of Cam's columns and p, the badly oriented model, the camera's frustum. */
import * as THREE from 'three';
import { LAYER_MAIN_ONLY } from '../../../render/viewport';
import { label } from '../../../render/objects';

/** Cam's columns and p: dark enough for their labels on the near-white view, apart from the world axes' hues. */
export const COLORS = { right: 0xb2186b, up: 0x5e3c99, back: 0x00697a, eye: 0x222222, p: 0x9a5b00 } as const;
/** Cam's columns in order: right, up, back, eye. */
export const COLUMN_COLORS = [COLORS.right, COLORS.up, COLORS.back, COLORS.eye] as const;
export const css = (color: number): string => `#${color.toString(16).padStart(6, '0')}`;
/** The drawn camera: its frame's arrows and its frustum's depth, in world units. */
export const FRAME_LENGTH = 0.8;
export const FRUSTUM_DEPTH = 0.7;
/** The camera's field of view (vertical), for the small view and the frustum drawn. */
export const INSET_FOV_DEG = 40;
export const INSET_ASPECT = 4 / 3;
/** The small view's near and far planes (world units). */
export const INSET_NEAR = 0.05;
export const INSET_FAR = 100;

/** Every object of `o` (labels too: layers are not inherited) drawn in the world view only. */
export function mainOnly(o: THREE.Object3D): void {
  o.traverse((child) => child.layers.set(LAYER_MAIN_ONLY));
}

export function coloredLabel(text: string, color: number): ReturnType<typeof label> {
  const tag = label(text, 'vector');
  tag.element.style.color = css(color);
  return tag;
}

/**
 * The badly oriented model: a house with a door on its front (+z), a chimney on its right and its lawn: upright reads
 * at a glance.
 */
export function house(): THREE.Group {
  const group = new THREE.Group();
  const paint = (color: number) => new THREE.MeshStandardMaterial({ color, roughness: 0.6 });
  const walls = new THREE.Mesh(new THREE.BoxGeometry(1, 0.7, 0.8), paint(0xe8dcc4));
  const shape = new THREE.Shape([new THREE.Vector2(-0.62, 0), new THREE.Vector2(0.62, 0), new THREE.Vector2(0, 0.45)]);
  const roof = new THREE.Mesh(
    new THREE.ExtrudeGeometry(shape, { depth: 0.9, bevelEnabled: false }).translate(0, 0.35, -0.45),
    paint(0xa23b2a),
  );
  const door = new THREE.Mesh(new THREE.BoxGeometry(0.22, 0.38, 0.04), paint(0x5a3a1e));
  door.position.set(-0.18, -0.16, 0.41);
  const window_ = new THREE.Mesh(new THREE.BoxGeometry(0.2, 0.18, 0.04), paint(0x5b8fb9));
  window_.position.set(0.22, 0, 0.41);
  const chimney = new THREE.Mesh(new THREE.BoxGeometry(0.14, 0.34, 0.14), paint(0x7a4a3a));
  chimney.position.set(0.3, 0.62, -0.1);
  const lawn = new THREE.Mesh(new THREE.BoxGeometry(1.5, 0.04, 1.3), paint(0x6a9a4a));
  lawn.position.y = -0.37;
  const edges = new THREE.LineSegments(
    new THREE.EdgesGeometry(walls.geometry),
    new THREE.LineBasicMaterial({ color: 0x5a6270 }),
  );
  group.add(walls, roof, door, window_, chimney, lawn, edges);
  return group;
}

/**
 * Lines from the eye to the four corners of the picture at FRUSTUM_DEPTH, and the picture's edge (camera coordinates).
 */
export function frustum(): THREE.LineSegments {
  const y = Math.tan((INSET_FOV_DEG * Math.PI) / 360) * FRUSTUM_DEPTH,
    x = y * INSET_ASPECT,
    z = -FRUSTUM_DEPTH;
  const corners = [
    [-x, -y, z],
    [x, -y, z],
    [x, y, z],
    [-x, y, z],
  ];
  const points = corners.flatMap((c, i) => [[0, 0, 0], c, c, corners[(i + 1) % 4]!]).flat();
  const geometry = new THREE.BufferGeometry().setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0x444a55 }));
}
