/**
 * The stage: the body turned by R (dragged as the lecture's ArcBall turns it; the fields follow) and the card
 * under it: the convention's product of factors, R in numbers, its family and its gimbal lock.
 */
import { createViewport } from '../../../render/viewport';
import { rotatedBody, worldAxes } from '../../../render/objects';
import { arcballControl } from '../../../render/arcball-control';
import { quatToThree } from '../../../interop/three';
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat3, type Quat } from '../../../math';
import { withRotation, type Derived, type State } from '../state';

const GREEK = ['α', 'β', 'γ'] as const;

export function stageCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const viewport = createViewport(t);
  const body = rotatedBody();
  viewport.scene.add(worldAxes(), body);
  // the body itself turns under the pointer, as the lecture's ArcBall turns it; the fields follow
  let shown: Quat = [0, 0, 0, 1];
  arcballControl(viewport, {
    radius: 0.95,
    orientation: () => shown,
    onTurn: (q) => ctx.setState(withRotation(ctx.getState(), q)),
  });

  const conventionNote = h('p', { class: 'explain' });
  const familyNote = h('p', { class: 'explain' });
  const gimbalNote = h('p', { class: 'warning', role: 'status' });
  const product = formula();
  const el = h(
    'div',
    { class: 'stage' },
    viewport.el,
    h('div', { class: 'card secondary' }, conventionNote, product.el, familyNote, gimbalNote),
  );

  return {
    id: 'stage',
    el,
    update(state, d) {
      shown = d.q;
      body.quaternion.copy(quatToThree(d.q));
      viewport.requestRender();
      viewport.describe(
        t('representations.describe', { summary: `${state.convention} ${format.angles(state.anglesDeg)}` }),
      );

      const factors = d.product.map((f) => `R${f.axis}(${GREEK[f.index]})`).join(' ');
      setText(
        conventionNote,
        t(d.intrinsic ? 'representations.intrinsic' : 'representations.extrinsic', {
          name: state.convention,
          product: factors,
        }),
      );
      setText(familyNote, t(d.properEuler ? 'representations.proper' : 'representations.tait'));
      const texFactors = d.product.map((f) => `R_${f.axis}(${format.texAngle(state.anglesDeg[f.index]!)})`).join('\\,');
      product.set(
        `\\begin{aligned}R &= ${texFactors}\\\\ &= ${format.texMatrix(mat3.toRows(d.R), 'entry')}\\end{aligned}`,
      );
      setText(gimbalNote, d.lockedCombination ? t('representations.gimbal', { what: d.lockedCombination }) : '');
    },
  };
}
