/**
 * The stage: the object turned by q1 q2 and by q2 q1 (each turns under the pointer), v turned by q1 into
 * v′ about n1, and the legend under the view.
 */
import * as THREE from 'three';
import { createViewport, HOME_DIRECTION, type Viewport } from '../../../render/viewport';
import { axisArrow, label, rotatedBody, vectorArrow, worldAxes } from '../../../render/objects';
import { arcballControl } from '../../../render/arcball-control';
import { trace } from '../../../render/gimbal';
import { quatToThree } from '../../../interop/three';
import { h, setText } from '../../../ui/dom';
import { select } from '../../../ui/widgets';
import { scrubber } from '../../../ui/scrub';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { quat, vec3, type Vec3 } from '../../../math';
import { VIEWS, withProductTurned, type Derived, type SceneView, type State } from '../state';
import { line, quaternionFormats } from './parts';
import { s3Layer } from './s3-scene';
import { familyReadout } from './s3';

const V_COLOR = 0x5a6270; // grey
const V_PRIME_COLOR = 0xcc79a7; // reddish purple (Okabe-Ito): none of the axes' colours
const AXIS_COLOR = 0x222222;
/** The home view's direction (viewport.ts): the bodies sit left and right of the centre as seen from it. */
export const HOME = HOME_DIRECTION.toArray() as Vec3;
export const SCREEN_RIGHT = vec3.normalize(vec3.cross([0, 1, 0], HOME));
export const SCREEN_UP = vec3.cross(HOME, SCREEN_RIGHT);
const BODY_OFFSET = 1.8;
// below the centre, where v and v′ seldom go (they start at the origin and are drawn up to 1.5 long)
const BODY_DROP = 0.45;
const BODY_SCALE = 0.6;

/** The two products' bodies, each turned by the ArcBall under the pointer. */
function productBodies(
  ctx: PageContext<State>,
  viewport: Viewport,
  parent: THREE.Group,
  shown: () => Derived['product'] | null,
) {
  const enabled = () => ctx.getState().view === 'products';
  return ([-1, 1] as const).map((side, i) => {
    const body = rotatedBody();
    body.scale.setScalar(BODY_SCALE);
    const at = vec3.add(vec3.scale(SCREEN_RIGHT, side * BODY_OFFSET), [0, -BODY_DROP, 0]);
    body.position.set(...at);
    const title = label(i === 0 ? 'q₁q₂' : 'q₂q₁', 'product');
    title.position.set(at[0], at[1] + 1.15, at[2]);
    parent.add(body, title);
    // each product's body turns under the pointer (the ArcBall); q₁ takes the turn, q₂ stays: the other body turns
    // otherwise
    const product = i === 0 ? 'q1q2' : 'q2q1';
    arcballControl(viewport, {
      center: at,
      radius: 0.95 * BODY_SCALE,
      enabled,
      orientation: () => shown()?.[product === 'q1q2' ? 'p12' : 'p21'] ?? [0, 0, 0, 1],
      onTurn: (next) => {
        const before = shown()![product === 'q1q2' ? 'p12' : 'p21'];
        ctx.setState(withProductTurned(ctx.getState(), product, quat.multiply(next, quat.conjugate(before))));
      },
    });
    return body;
  }) as [THREE.Group, THREE.Group];
}

const VIEW_TEXT = { products: 'quaternions.viewProducts', s3: 'quaternions.viewS3' } as const;
/** The S³ view's controls under the view: the view's select (both views) and the family's scrub (S³ only). */
function viewControls(ctx: PageContext<State>) {
  const { t } = ctx;
  const viewChoice = select<SceneView>(
    t('quaternions.view'),
    VIEWS.map((value) => ({ value, text: t(VIEW_TEXT[value]) })),
    (view) => ctx.setState({ ...ctx.getState(), view }),
  );
  viewChoice.el.classList.add('secondary'); // a compact embed shows the view its URL names
  const familyScrub = scrubber({
    t,
    lang: ctx.lang,
    playLabel: t('quaternions.familyPlay'),
    durationMs: 6000,
    onT: (value) => ctx.setState({ ...ctx.getState(), t: value }),
  });
  return { viewChoice, familyScrub };
}

/** The products' view: the two bodies, v turned into v′ about n₁, and their legend's lines. */
function productsScene(ctx: PageContext<State>, viewport: Viewport) {
  const { t } = ctx;
  const { tuple, magnitude } = quaternionFormats(ctx.format);
  let shown: Derived['product'] | null = null;
  const group = new THREE.Group();
  const bodies = productBodies(ctx, viewport, group, () => shown);
  const vArrow = vectorArrow(V_COLOR);
  const vPrimeArrow = vectorArrow(V_PRIME_COLOR);
  const axis = axisArrow(1.35, AXIS_COLOR, 'n₁');
  const arc = trace(V_PRIME_COLOR, true);
  group.add(vArrow.group, vPrimeArrow.group, axis.group, arc.line);
  return {
    group,
    update(state: State, d: Derived, legendProducts: HTMLElement, drawnNote: HTMLElement) {
      const v = state.v;
      const rotation = d.rotation;
      shown = d.product;
      bodies[0].quaternion.copy(quatToThree(d.product.p12));
      bodies[1].quaternion.copy(quatToThree(d.product.p21));
      const drawn = d.scene.drawnScale;
      vArrow.set([0, 0, 0], vec3.scale(v, drawn), `v ${tuple(v)}`);
      vPrimeArrow.set([0, 0, 0], vec3.scale(rotation.vPrime, drawn), `v′ ${tuple(rotation.vPrime)}`);
      arc.set(d.scene.arc.map((p) => vec3.scale(p, drawn)));
      axis.aim(state.axis1);
      viewport.describe(t('quaternions.describe', { v: tuple(v), vPrime: tuple(rotation.vPrime) }));
      setText(
        legendProducts,
        t('quaternions.legendProducts', { p12: tuple(d.product.p12), p21: tuple(d.product.p21) }),
      );
      setText(drawnNote, drawn === 1 ? '' : t('quaternions.drawnScale', { factor: magnitude(drawn) }));
    },
  };
}

/** The S³ view's description of the 3D view, with its numbers. */
function describeS3(ctx: PageContext<State>, d: Derived): string {
  const { tuple } = quaternionFormats(ctx.format);
  const point = (p: Vec3 | null) => (p ? tuple(p) : ctx.t('quaternions.s3NoPoint'));
  return ctx.t('quaternions.describeS3', {
    p: point(d.s3.p),
    minus: point(d.s3.pMinus),
    family: point(d.family.p),
    theta: ctx.format.angle(d.family.thetaDeg),
  });
}

export function stageCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const viewport = createViewport(t, 2.3);
  viewport.scene.add(worldAxes(1.6));
  const products = productsScene(ctx, viewport);
  const s3 = s3Layer(t);
  viewport.scene.add(products.group, s3.group);
  const { viewChoice, familyScrub } = viewControls(ctx);
  const family = familyReadout(ctx);
  const familyBox = h('div', {}, ...family.els);
  const legend = h('p', { text: t('quaternions.legend') });
  const legendProducts = line();
  const drawnNote = h('p', { class: 'explain' });
  // a compact embed leaves the legend out: the scene's own labels name the two products and the vectors
  const el = h(
    'div',
    { class: 'stage' },
    viewport.el,
    h(
      'div',
      { class: 'card' },
      // one block that sticks at the card's top as the readout under it scrolls
      h('div', { class: 'quat-view-controls' }, viewChoice.el, familyScrub.el),
      familyBox,
      h('div', { class: 'secondary' }, legend, legendProducts, drawnNote),
    ),
  );
  let view: SceneView | null = null;
  return {
    id: 'stage',
    el,
    update(state, d) {
      if (state.view !== view) {
        view = state.view;
        products.group.visible = view === 'products';
        s3.group.visible = view === 's3';
        familyScrub.el.hidden = familyBox.hidden = view !== 's3';
        if (view !== 's3') familyScrub.stop();
        setText(legend, t(view === 's3' ? 'quaternions.s3Legend' : 'quaternions.legend'));
      }
      viewChoice.set(state.view);
      familyScrub.set(state.t);
      if (state.view === 's3') {
        s3.update(d);
        family.update(d.family);
        viewport.describe(describeS3(ctx, d));
        setText(legendProducts, '');
        setText(drawnNote, '');
      } else products.update(state, d, legendProducts, drawnNote);
      viewport.requestRender();
    },
  };
}
