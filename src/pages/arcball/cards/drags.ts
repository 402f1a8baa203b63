/**
 * Dragging on the stage: p₁'s or p₂'s handle where it shows (not hidden by the object: a press on the object turns it),
 * then the object, turned by the spherical camera, the ArcBall or Shoemake's (the page's mode). Every drag sets the
 * state.
 */
import * as THREE from 'three';
import type { PointerAt, Viewport } from '../../../render/viewport';
import { arcballControl, pointerInBall } from '../../../render/arcball-control';
import type { PageContext } from '../../../ui/page';
import { quat, type Quat, type Vec2 } from '../../../math';
import { SCREEN_RADIUS, turnFromPress, withCursorDragged, withTurn, type Derived, type State } from '../state';
import { toScreen, toWorld } from './scene';

/** How near (CSS px) to a handle a press grabs it: a fingertip. */
const GRAB_PX = 26;

/** What the drags read: the state and derived the stage shows now (null before its first update). */
export type Shown = () => { state: State; derived: Derived } | null;

/**
 * p₁ and p₂ dragged on the screen (the plane z = 0 of `screen`), kept on the drawn disc. A handle behind `body` (the
 * object, over the ball's centre) is not grabbed: the press is on the object, and turns it.
 */
export function dragCursors(
  ctx: PageContext<State>,
  viewport: Viewport,
  screen: THREE.Group,
  body: THREE.Object3D,
  shown: Shown,
): void {
  const camera = viewport.camera;
  const raycaster = new THREE.Raycaster();
  const screenPlane = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0); // the world's image of z = 0
  const onScreen = (at: PointerAt): Vec2 | null => {
    if (!camera) return null;
    raycaster.setFromCamera(new THREE.Vector2(at.ndc[0], at.ndc[1]), camera);
    const world = raycaster.ray.intersectPlane(screenPlane, new THREE.Vector3());
    if (!world) return null;
    const hit = screen.worldToLocal(world);
    const d = Math.hypot(hit.x, hit.y);
    const k = d > SCREEN_RADIUS ? SCREEN_RADIUS / d : 1; // kept on the drawn screen
    return [hit.x * k, hit.y * k];
  };
  const handleAt = (at: PointerAt): 'p1' | 'p2' | null => {
    const current = shown();
    if (!camera || !current) return null;
    raycaster.setFromCamera(new THREE.Vector2(at.ndc[0], at.ndc[1]), camera);
    // its faces only: a line is hit within Raycaster's threshold, a whole unit wide
    const onBody = raycaster.intersectObject(body, true).find((hit) => hit.object instanceof THREE.Mesh)?.distance;
    let best: 'p1' | 'p2' | null = null,
      bestPx = GRAB_PX;
    for (const which of ['p1', 'p2'] as const) {
      const p = current.state[which];
      const world = screen.localToWorld(new THREE.Vector3(p[0], p[1], 0));
      if (onBody !== undefined && onBody < world.distanceTo(camera.position)) continue; // the object is in front of it
      const s = world.project(camera);
      const px = Math.hypot(((s.x - at.ndc[0]) * at.size[0]) / 2, ((s.y - at.ndc[1]) * at.size[1]) / 2);
      if (px < bestPx) [best, bestPx] = [which, px];
    }
    return best;
  };
  let dragging: 'p1' | 'p2' | null = null;
  viewport.onDrag({
    grab(at) {
      dragging = handleAt(at);
      return dragging !== null;
    },
    move(at) {
      const p = dragging && onScreen(at);
      if (!p) return;
      const next = withCursorDragged(ctx.getState(), dragging!, p);
      if (next) ctx.setState(next);
    },
    release() {
      dragging = null;
    },
    hover: (at) => handleAt(at) !== null,
  });
}

/**
 * The object dragged: from the press in the spherical and Shoemake modes (the turn from the press to the cursor, on
 * the orientation at the press), else by the ArcBall, move by move.
 */
export function dragObject(ctx: PageContext<State>, viewport: Viewport, shown: Shown): void {
  const camera = viewport.camera;
  const turn = (q: Quat) => ctx.setState(withTurn(ctx.getState(), toScreen(q)));
  // the spherical camera or Shoemake's ArcBall: the turn from the press to the cursor, in the main view's frame
  let pressed: { mode: 'spherical' | 'shoemake'; from: Vec2; q0: Quat; view: Quat } | null = null;
  /** The pointer in the ball's units (its outline the unit circle), on the main view. */
  const inBall = (at: PointerAt): Vec2 | null => (camera ? pointerInBall(camera, at, [0, 0, 0], 1) : null);
  viewport.onDrag({
    grab(at) {
      const p = inBall(at);
      const current = shown();
      const mode = current?.state.mode;
      if (!current || !p || mode === undefined || mode === 'arcball' || Math.hypot(...p) > 1) return false;
      const c = camera!.quaternion;
      pressed = { mode, from: p, q0: toWorld(current.derived.unitQ), view: [c.x, c.y, c.z, c.w] };
      return true;
    },
    move(at) {
      const p = inBall(at);
      if (!pressed || !p) return;
      const { mode, from, q0, view } = pressed;
      const inWorld = quat.multiply(quat.multiply(view, turnFromPress(mode, from, p)), quat.conjugate(view));
      turn(quat.multiply(inWorld, q0));
    },
    release() {
      pressed = null;
    },
  });
  arcballControl(viewport, {
    radius: 1,
    orientation: () => toWorld(shown()?.derived.unitQ ?? [0, 0, 0, 1]),
    onTurn: turn,
  });
}
