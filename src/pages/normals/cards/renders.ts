/** The stage: the two renders, and under them their names, the largest error and det M. */
import { createViewport } from '../../../render/viewport';
import type { MeshId } from '../../../render/meshes';
import { h, setText } from '../../../ui/dom';
import { methodTag } from '../../../ui/palette';
import { cardGroup, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { MessageKey } from '../../../i18n';
import { RIGHT_COLOUR, WRONG_COLOUR, createRenders } from '../scene';
import { readings, type Readings } from '../readings';
import type { Derived, State } from '../state';

export const MESH_NAME = {
  sphere: 'normals.meshSphere',
  torus: 'normals.meshTorus',
  cube: 'normals.meshCube',
  teapot: 'normals.meshTeapot',
} as const satisfies Record<MeshId, MessageKey>;

/** The card under the view: the lanes named (the right one after what it uses: N, or C when M is singular). */
function lanesCard(ctx: PageContext<State>, read: Readings): Card<State, Derived> {
  const { t } = ctx;
  const rightTag = methodTag(t('normals.byN'), RIGHT_COLOUR),
    cofactorTag = methodTag(t('normals.byC'), RIGHT_COLOUR);
  cofactorTag.hidden = true;
  const maxLine = h('p', { class: 'normals-max' });
  const detLine = h('p', { class: 'value' });
  const stageWarning = h('p', { class: 'warning', role: 'status' });
  const el = h(
    'section',
    { class: 'card', 'aria-labelledby': 'normals-lanes-heading' },
    h('h2', { id: 'normals-lanes-heading', class: 'sr-only', text: t('normals.lanesHeading') }),
    h(
      'p',
      { class: 'normals-legend secondary' },
      methodTag(t('normals.byM'), WRONG_COLOUR),
      ' ',
      rightTag,
      cofactorTag,
    ),
    h('p', { class: 'explain', text: t('normals.legend') }),
    maxLine,
    detLine,
    stageWarning,
  );
  return {
    id: 'lanes',
    el,
    update(state, d) {
      const singular = d.kind === 'singular';
      rightTag.hidden = singular;
      cofactorTag.hidden = !singular;
      setText(
        maxLine,
        d.maxError
          ? t('normals.maxError', {
              angle: read.maxError(d),
              vertex: d.maxError.index + 1,
              count: d.mesh.positions.length,
            })
          : t('normals.maxErrorNone'),
      );
      const k = d.claims.drawnScaled
        ? ` · ${t('normals.drawnAt', { k: read.format.magnitude(d.layout.k, 'magnitude') })}`
        : '';
      setText(detLine, `det M = ${read.det(d)}${k}`);
      setText(
        stageWarning,
        singular
          ? t('normals.stageSingular')
          : d.kind === 'mirror'
            ? t(state.flip ? 'normals.stageMirror' : 'normals.stageMirrorUnfixed')
            : '',
      );
    },
  };
}

export function rendersCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const read = readings(ctx.format);
  const viewport = createViewport(t, 1.2);
  const renders = createRenders(viewport, t);
  const view: Card<State, Derived> = {
    id: 'view',
    el: viewport.el,
    update(state, d) {
      renders.update(state, d);
      viewport.describe(t('normals.describe', { mesh: t(MESH_NAME[state.mesh]), error: read.maxError(d) }));
    },
  };
  const lanes = lanesCard(ctx, read);
  return cardGroup('stage', h('div', { class: 'stage' }, viewport.el, lanes.el), [view, lanes]);
}
