/**
 * The lecture's ArcBall as the way to turn an object with the pointer, on every page that shows a free
 * orientation: a press inside the object's ball (its outline on screen) grabs it; each move turns it by
 * the rotation between the projections of the last two cursor positions (arcball.rotation: the sphere
 * z = √(1 − d²), then the hyperbola z = 1/(2d)), composed with what was turned before. Outside the ball
 * the view orbits as usual.
 */
import * as THREE from 'three';
import { arcball, quat, type Quat, type Vec2, type Vec3 } from '../math';
import type { PointerAt, Viewport } from './viewport';

/**
 * One step of the drag, pure: the rotation from p1 to p2 (the lecture's normalized screen units, the
 * unit circle being the ball, y up) happens in the camera's frame; `cameraOrientation` (view → world)
 * carries it into the world, where it turns the object after what it already was: `Δ q`.
 */
export function arcballStep(q: Quat, p1: Vec2, p2: Vec2, cameraOrientation: Quat): Quat {
  const inView = arcball.rotation(p1, p2);
  const inWorld = quat.multiply(quat.multiply(cameraOrientation, inView), quat.conjugate(cameraOrientation));
  return quat.normalize(quat.multiply(inWorld, q));
}

/**
 * The pointer in the lecture's normalized screen units for a ball (centre and radius in the world) seen
 * by `camera`: its outline on screen is the unit circle, y up.
 */
export function pointerInBall(camera: THREE.PerspectiveCamera, at: PointerAt, center: Vec3, radius: number): Vec2 {
  camera.updateMatrixWorld();
  const toPx = (p: THREE.Vector3) => [((p.x + 1) / 2) * at.size[0], ((1 - p.y) / 2) * at.size[1]] as const;
  const middle = new THREE.Vector3(...center);
  const c = toPx(middle.clone().project(camera));
  const distance = camera.position.distanceTo(middle);
  // the outline of a sphere seen from `distance` is a circle of angular radius asin(r / distance)
  const edge = new THREE.Vector3(
    0,
    Math.tan(Math.asin(Math.min(1, radius / distance))) * distance,
    -distance,
  ).applyMatrix4(camera.matrixWorld);
  const e = toPx(edge.project(camera));
  const r = Math.max(8, Math.hypot(e[0] - c[0], e[1] - c[1]));
  return [(at.px[0] - c[0]) / r, (c[1] - at.px[1]) / r];
}

export function arcballControl(
  viewport: Viewport,
  o: {
    /** The ball's centre in the world (default: the origin). */
    readonly center?: Vec3;
    /** The ball's radius in world units: a press inside its outline on screen grabs the object. */
    readonly radius: number;
    /** When the object may be dragged now (default: always). */
    enabled?(): boolean;
    orientation(): Quat;
    /** The new orientation, after each move: write it to the state as the page's sliders do. */
    onTurn(next: Quat): void;
  },
): void {
  const camera = viewport.camera;
  if (!camera) return;
  const center: Vec3 = o.center ?? [0, 0, 0];
  const screen = (at: PointerAt) => pointerInBall(camera, at, center, o.radius);
  const inside = (at: PointerAt) => (o.enabled?.() ?? true) && Math.hypot(...screen(at)) <= 1;
  let last: Vec2 | null = null;
  viewport.onDrag({
    grab(at) {
      if (!inside(at)) return false;
      last = screen(at);
      return true;
    },
    move(at) {
      if (!last) return;
      const next = screen(at);
      const c = camera.quaternion;
      o.onTurn(arcballStep(o.orientation(), last, next, [c.x, c.y, c.z, c.w]));
      last = next;
    },
    release() {
      last = null;
    },
    hover: inside,
  });
}
