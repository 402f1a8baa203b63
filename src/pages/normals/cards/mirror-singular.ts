/** det M < 0 (a mirror: the winding flips, and the toggle that fixes it) and a singular M (the cofactor matrix). */
import { h, setText } from '../../../ui/dom';
import { checkbox } from '../../../ui/widgets';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { readings, type Readings } from '../readings';
import type { Derived, State } from '../state';

const T = '^{\\mathsf T}';

function singularTex(d: Derived, read: Readings): string {
  const tex = read.texMatrix;
  return d.kind === 'singular'
    ? `\\begin{gathered}M = ${tex(d.M)}\\quad C = ${tex(d.C)}\\\\ M${T}C = \\det(M)\\,I = 0\\end{gathered}`
    : `\\begin{gathered}C = \\det(M)\\,(M^{-1})${T} = ${read.format.tex(d.det, 'detFull', 'scientific')}\\,N\\\\ C = ${tex(d.C)}\\end{gathered}`;
}

export function mirrorSingularCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const read = readings(format);
  const flip = checkbox(t('normals.flip'), (checked) => ctx.setState({ ...ctx.getState(), flip: checked }));
  const mirrorState = h('p', { class: 'normals-here' });
  const mirrorSeen = h('p', { class: 'warning' });
  const singularText = h('p', {});
  const singularFormula = formula();
  const el = cardSection(
    'card secondary',
    'normals-mirror-heading',
    t('normals.mirrorHeading'),
    mirrorState,
    h('p', { text: t('normals.mirrorText') }),
    h('div', {}, flip.el),
    mirrorSeen,
    h('h3', { text: t('normals.singularHeading') }),
    singularText,
    singularFormula.el,
  );
  return {
    id: 'mirror-singular',
    el,
    update(state, d) {
      flip.set(state.flip);
      const det = read.det(d);
      setText(
        mirrorState,
        d.kind === 'mirror'
          ? t('normals.mirrorNow', { det })
          : d.kind === 'singular'
            ? t('normals.mirrorSingular')
            : t('normals.mirrorNot', { det }),
      );
      setText(mirrorSeen, d.kind === 'mirror' ? t(state.flip ? 'normals.mirrorFixed' : 'normals.mirrorUnfixed') : '');
      setText(
        singularText,
        d.claims.flattened === 'plane'
          ? t('normals.singularNow', { plane: format.tuple(d.plane!, 'entryFull') })
          : d.claims.flattened === 'lineOrPoint'
            ? t('normals.singularRank1')
            : t('normals.singularNot'),
      );
      singularFormula.set(singularTex(d, read));
    },
  };
}
