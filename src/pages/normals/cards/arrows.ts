/** The arrows as numbers: at each, the angle and n′ · t′ by M and by N. */
import { h, setText } from '../../../ui/dom';
import { methodTag } from '../../../ui/palette';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { RIGHT_COLOUR, WRONG_COLOUR } from '../scene';
import { readings } from '../readings';
import type { Derived, State } from '../state';

function tableHead(ctx: PageContext<State>): HTMLElement {
  const { t } = ctx;
  return h(
    'thead',
    {},
    h(
      'tr',
      {},
      h('th', { scope: 'col', text: t('normals.vertex') }),
      h('th', { scope: 'col' }, methodTag(t('normals.angleByM'), WRONG_COLOUR)),
      h('th', { scope: 'col' }, methodTag(t('normals.angleByN'), RIGHT_COLOUR)),
      h('th', { scope: 'col', text: t('normals.dotByM') }),
      h('th', { scope: 'col', text: t('normals.dotByN') }),
    ),
  );
}

export function arrowsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const read = readings(ctx.format);
  const tableBody = h('tbody');
  const past90 = h('p', { class: 'explain' });
  const el = cardSection(
    'card secondary',
    'normals-table-heading',
    t('normals.tableHeading'),
    h('p', { class: 'explain', text: t('normals.tableIntro') }),
    h(
      'div',
      { class: 'normals-scroll' },
      h(
        'table',
        { class: 'normals-table' },
        h('caption', { text: t('normals.tableCaption') }),
        tableHead(ctx),
        tableBody,
      ),
    ),
    past90,
  );
  return {
    id: 'arrows',
    el,
    update(_state, d) {
      tableBody.replaceChildren(
        ...d.samples.map((s, i) =>
          h(
            'tr',
            {},
            h('th', { scope: 'row', text: `${i + 1} (${s.index + 1})` }),
            h('td', { text: read.below90(s.wrong.angleDeg, s.wrongDigits) }),
            h('td', { text: read.angle(s.right.angleDeg) }),
            h('td', { text: read.cosine(s.wrong.dot) }),
            h('td', { text: read.cosine(s.right.dot) }),
          ),
        ),
      );
      setText(past90, t(d.claims.wrongVsRight === 'under90' ? 'normals.neverPast90' : 'normals.exactly90'));
    },
  };
}
