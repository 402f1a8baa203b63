/** p in world coordinates, View p in view coordinates (in front of the camera, on its plane, or behind), and back. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, State } from '../state';
import { texTuple } from './tex';

const SIDE_TEXT = { front: 'camera.pFront', plane: 'camera.pPlane', behind: 'camera.pBehind' } as const;

export function pointCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const tuple = (values: readonly number[]) => format.tuple(values, 'entryFull');
  const worldNote = h('p', { class: 'value' });
  const pFormula = formula();
  const viewNote = h('p', {});
  const backNote = h('p', { class: 'value' });
  const el = cardSection(
    'card secondary',
    'camera-point-heading',
    t('camera.point'),
    worldNote,
    pFormula.el,
    viewNote,
    backNote,
  );
  return {
    id: 'point',
    el,
    update(state, d) {
      const [x, y, z] = d.pView;
      setText(worldNote, t('camera.pWorld', { p: tuple(state.p) }));
      pFormula.set(
        `\\begin{aligned}\\mathrm{View}\\,p &= \\mathrm{View}\\,${texTuple(format, [...state.p, 1])}^{\\mathsf T}` +
          `\\\\&= ${texTuple(format, [...d.pView, 1])}^{\\mathsf T}\\end{aligned}`,
      );
      setText(
        viewNote,
        t('camera.pView', {
          pv: tuple(d.pView),
          x: format.number(x, 'entryFull'),
          y: format.number(y, 'entryFull'),
          z: format.number(z, 'entryFull', 'scientific'), // z < 0 never reads −0.0000
          where: t(SIDE_TEXT[d.pSide]),
        }),
      );
      setText(backNote, t('camera.pBack', { p: tuple(d.pBack) }));
    },
  };
}
