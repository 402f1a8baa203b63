/**
 * The stage: the 3D view (the scene of the view chosen, u1 and u2 dragged on the sphere) and the card under
 * it: the view's select and the legend.
 */
import * as THREE from 'three';
import { createViewport, type PointerAt, type Viewport } from '../../../render/viewport';
import { worldAxes } from '../../../render/objects';
import { h } from '../../../ui/dom';
import { select } from '../../../ui/widgets';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { DEG, type Vec3 } from '../../../math';
import { SPHERE_RADIUS, VIEWS, withU, type Derived, type SceneView, type State } from '../state';
import { betweenLayer, partsLayer, termsLayer } from './scene';
import { legend } from './legend';

/** How near (px) to a tip of u1 or u2 a press grabs it. */
const GRAB_PX = 28;
const VIEW_TEXT = {
  parts: 'axis-angle.viewParts',
  terms: 'axis-angle.viewTerms',
  between: 'axis-angle.viewBetween',
} as const;

export function stageCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const viewport = createViewport(t, 2.3);
  viewport.scene.add(worldAxes(2.3));
  const layers = { parts: partsLayer(format), terms: termsLayer(format), between: betweenLayer(t, format) };
  viewport.scene.add(layers.parts.group, layers.terms.group, layers.between.group);
  const key = legend(ctx);
  const viewChoice = select<SceneView>(
    t('axis-angle.view'),
    VIEWS.map((value) => ({ value, text: t(VIEW_TEXT[value]) })),
    (view) => ctx.setState({ ...ctx.getState(), view }),
  );
  viewChoice.el.classList.add('secondary'); // a compact embed shows the view its URL names
  const el = h('div', { class: 'stage' }, viewport.el, h('div', { class: 'card' }, viewChoice.el, ...key.els));
  let current: { state: State; derived: Derived } | null = null;
  dragTips(viewport, ctx, () => current);
  const tuple = (values: readonly number[]) => format.tuple(values, 'entryFull');
  const angle = (deg: number) => format.angle(deg, 'angleFine');

  return {
    id: 'stage',
    el,
    update(state, d) {
      current = { state, derived: d };
      for (const view of VIEWS) layers[view].group.visible = view === state.view;
      layers[state.view].update(state, d);
      viewport.requestRender();
      viewport.describe(
        state.view === 'between'
          ? t('axis-angle.describeBetween', {
              u1: tuple(d.between.u1.unit),
              u2: tuple(d.between.u2.unit),
              angle: angle(d.between.angleRad / DEG),
              n: tuple(d.between.axis),
              twist: angle(state.twistDeg),
            })
          : t('axis-angle.describe', {
              v: tuple(d.v),
              angle: angle(state.angleDeg),
              n: tuple(d.n.unit),
              prime: tuple(d.vPrime),
            }),
      );
      key.update(state, d);
      viewChoice.set(state.view);
    },
  };
}

/** u1 and u2 dragged by their tips on the sphere (the typed fields do the same from the keyboard). */
function dragTips(
  viewport: Viewport,
  ctx: PageContext<State>,
  current: () => { state: State; derived: Derived } | null,
): void {
  const { camera } = viewport;
  let dragging: 'u1' | 'u2' | null = null;
  const raycaster = new THREE.Raycaster();
  const sphere = new THREE.Sphere(new THREE.Vector3(), SPHERE_RADIUS);
  /** The handle under the pointer: the tip of u1 or u2 nearest to it on screen, within GRAB_PX. */
  const handleAt = (at: PointerAt): 'u1' | 'u2' | null => {
    const shown = current();
    if (!camera || !shown || shown.state.view !== 'between') return null;
    let best: 'u1' | 'u2' | null = null,
      bestPx = GRAB_PX;
    for (const which of ['u1', 'u2'] as const) {
      const tip = new THREE.Vector3(...shown.derived.between[which].unit).multiplyScalar(SPHERE_RADIUS).project(camera);
      const px = Math.hypot(((tip.x - at.ndc[0]) * at.size[0]) / 2, ((tip.y - at.ndc[1]) * at.size[1]) / 2);
      if (px < bestPx) [best, bestPx] = [which, px];
    }
    return best;
  };
  /** The point of the sphere under the pointer; off the sphere, the nearest point of its outline. */
  const pointOnSphere = (at: PointerAt): Vec3 => {
    raycaster.setFromCamera(new THREE.Vector2(...at.ndc), camera!);
    const hit =
      raycaster.ray.intersectSphere(sphere, new THREE.Vector3()) ??
      raycaster.ray.closestPointToPoint(sphere.center, new THREE.Vector3());
    return hit.normalize().toArray() as unknown as Vec3;
  };
  // a grabbed tip does not turn the view
  viewport.onDrag({
    grab: (at) => (dragging = handleAt(at)) !== null,
    move: (at) => {
      if (!dragging) return;
      const next = withU(ctx.getState(), dragging, pointOnSphere(at));
      if (next) ctx.setState(next);
    },
    release: () => void (dragging = null),
    hover: (at) => handleAt(at) !== null,
  });
}
